package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.Window;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.BiConsumer;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.function.IntConsumer;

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
 * The modal progress dialog of an export: runs the job on a worker thread, shows its progress
 * ("Frame k of N" and a bar, or a bar that only shows that work goes on), and stops the job at its
 * next step (between frames, between files) when Cancel is pressed.
 * Components are named ({@code export.progress}, {@code export.progressBar}, {@code export.cancel})
 * for the GUI tests. Build and {@link #run} it on the event thread.
 */
final class ExportProgressDialog {
    private final JDialog dialog;
    private final JProgressBar bar;
    private final JLabel label;
    private final AtomicBoolean cancelled = new AtomicBoolean();
    private final int frames;

    /** Work run behind the dialog: tells its progress (steps done) and polls the cancel flag. */
    interface Task<R> {
        R run(IntConsumer progress, BooleanSupplier cancelled) throws Exception;
    }

    ExportProgressDialog(Window owner, int frames) {
        this(owner, "Exporting animation", "Frame 0 of " + frames, frames);
    }

    /** @param steps the number of progress steps, or 0 for a bar that only shows that work goes on */
    ExportProgressDialog(Window owner, String title, String text, int steps) {
        this.frames = steps;
        dialog = new JDialog(owner, title, java.awt.Dialog.ModalityType.APPLICATION_MODAL);
        dialog.setName("export.progress");
        bar = new JProgressBar(0, Math.max(1, steps));
        bar.setIndeterminate(steps == 0);
        bar.setStringPainted(steps > 0);
        bar.setName("export.progressBar");
        label = new JLabel(text);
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
        run((progress, cancel) -> job.run(renderer, progress, cancel), k -> label.setText("Frame " + k + " of " + frames),
                (n, cancel) -> status.accept(cancel ? "Export cancelled after " + n + " of " + frames + " frames"
                        : "Wrote " + n + " frames to " + folder), failed);
    }

    /**
     * Runs a task behind the dialog; returns when it is done (the dialog is modal). A task that
     * stops for the cancel by throwing {@link java.util.concurrent.CancellationException} ends as
     * cancelled with a null result.
     *
     * @param shown  told each step as it is done, on the event thread, while not cancelled
     * @param done   told the result and whether Cancel was pressed
     * @param failed told the error when the task failed
     */
    <R> void run(Task<R> task, IntConsumer shown, BiConsumer<R, Boolean> done, Consumer<Throwable> failed) {
        SwingWorker<R, Integer> worker = new SwingWorker<>() {
            @Override
            protected R doInBackground() throws Exception {
                return task.run(k -> publish(k), cancelled::get);
            }

            @Override
            protected void process(List<Integer> chunks) {
                int k = chunks.get(chunks.size() - 1);
                bar.setValue(k);
                if (!cancelled.get()) {
                    shown.accept(k);
                }
            }

            @Override
            protected void done() {
                dialog.dispose();
                try {
                    done.accept(get(), cancelled.get());
                } catch (ExecutionException e) {
                    if (e.getCause() instanceof java.util.concurrent.CancellationException) {
                        done.accept(null, true);
                    } else {
                        failed.accept(e.getCause());
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        worker.execute();
        dialog.setVisible(true); // modal: returns when done() disposes it
    }
}
