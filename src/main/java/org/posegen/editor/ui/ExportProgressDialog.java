package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Window;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingWorker;

import org.posegen.editor.AnimationExport;
import org.posegen.render.OffscreenRenderer;

/**
 * The modal progress dialog of an animation export: runs the job on a worker thread, shows
 * "Frame k of N" and a progress bar, and stops the job between frames when Cancel is pressed.
 * Components are named ({@code export.progress}, {@code export.progressBar}, {@code export.cancel})
 * for the GUI tests. Build and {@link #run} it on the event thread.
 */
final class ExportProgressDialog {
    private final JDialog dialog;
    private final JProgressBar bar;
    private final JLabel label;
    private final AtomicBoolean cancelled = new AtomicBoolean();
    private final int frames;

    ExportProgressDialog(Window owner, int frames) {
        this.frames = frames;
        dialog = new JDialog(owner, "Exporting animation", java.awt.Dialog.ModalityType.APPLICATION_MODAL);
        dialog.setName("export.progress");
        bar = new JProgressBar(0, frames);
        bar.setStringPainted(true);
        bar.setName("export.progressBar");
        label = new JLabel("Frame 0 of " + frames);
        JButton cancel = new JButton("Cancel");
        cancel.setName("export.cancel");
        cancel.addActionListener(e -> {
            cancelled.set(true);
            cancel.setEnabled(false);
            label.setText("Stopping…");
        });
        JPanel p = new JPanel(new BorderLayout(8, 8));
        p.setBorder(BorderFactory.createEmptyBorder(14, 14, 14, 14));
        p.add(label, BorderLayout.NORTH);
        p.add(bar, BorderLayout.CENTER);
        JPanel south = new JPanel(new FlowLayout(FlowLayout.RIGHT, 0, 0));
        south.add(cancel);
        p.add(south, BorderLayout.SOUTH);
        dialog.setContentPane(p);
        dialog.setDefaultCloseOperation(JDialog.DO_NOTHING_ON_CLOSE);
        dialog.pack();
        dialog.setSize(Math.max(360, dialog.getWidth()), dialog.getHeight());
        dialog.setLocationRelativeTo(owner);
    }

    /**
     * Runs the export behind the dialog; returns when it is done (the dialog is modal).
     *
     * @param status told the outcome ("Wrote N frames to ...", or where it was cancelled)
     * @param failed told the error when the export failed
     */
    void run(AnimationExport job, OffscreenRenderer renderer, Path folder, Consumer<String> status, Consumer<Throwable> failed) {
        SwingWorker<Integer, Integer> worker = new SwingWorker<>() {
            @Override
            protected Integer doInBackground() {
                return job.run(renderer, k -> publish(k), cancelled::get);
            }

            @Override
            protected void process(List<Integer> chunks) {
                int k = chunks.get(chunks.size() - 1);
                bar.setValue(k);
                if (!cancelled.get()) {
                    label.setText("Frame " + k + " of " + frames);
                }
            }

            @Override
            protected void done() {
                dialog.dispose();
                try {
                    int n = get();
                    status.accept(cancelled.get() ? "Export cancelled after " + n + " of " + frames + " frames"
                            : "Wrote " + n + " frames to " + folder);
                } catch (ExecutionException e) {
                    failed.accept(e.getCause());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        worker.execute();
        dialog.setVisible(true); // modal: returns when done() disposes it
    }
}
