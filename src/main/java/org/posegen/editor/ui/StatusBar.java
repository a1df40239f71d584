package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.util.Locale;

import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JSeparator;
import javax.swing.SwingConstants;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.UIManager;

import org.posegen.editor.Change;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.editor.tools.WeightBrushTool;

/**
 * The status bar: the active tool's hint (or the last message, or the model's notice, see {@link
 * EditorSession#takeNotice()}), the selected bone and its angle, with the weight brush its weight
 * under the mouse (with the part tools the body part there), the binding or body-part cutting
 * indicator, the zoom and the frame time.
 */
final class StatusBar extends JPanel {
    private final EditorSession model;
    private final SceneView view;
    private final JLabel hint = new JLabel(" ");
    private final JLabel bone = new JLabel();
    private final JLabel weight = new JLabel();
    private final JSeparator weightSeparator = separator();
    private final JLabel binding = new JLabel();
    private final JProgressBar busy = new JProgressBar();
    private final JLabel zoom = new JLabel();
    private final JLabel frame = new JLabel();
    private String message;
    private long messageUntil;
    /** How many messages were shown, to tell whether a command showed one after a notice was queued. */
    private int messageCount;

    StatusBar(EditorSession model, SceneView view) {
        super(new BorderLayout());
        this.model = model;
        this.view = view;
        setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        hint.setName("status.hint");
        bone.setName("status.bone");
        binding.setName("status.binding");
        weight.setName("status.weight");
        frame.setName("status.frame");
        busy.setIndeterminate(true);
        busy.setPreferredSize(new Dimension(70, 10));
        busy.setVisible(false);
        add(hint, BorderLayout.CENTER);
        JPanel right = new JPanel(new FlowLayout(FlowLayout.RIGHT, 8, 0));
        right.setOpaque(false);
        right.add(bone);
        right.add(weightSeparator);
        right.add(weight);
        right.add(separator());
        right.add(busy);
        right.add(binding);
        right.add(separator());
        right.add(zoom);
        right.add(separator());
        right.add(frame);
        add(right, BorderLayout.EAST);
        model.addListener(c -> {
            if (c.contains(Change.SELECTION) || c.contains(Change.POSE) || c.contains(Change.RIG) || c.contains(Change.BINDING) || c.contains(Change.MODE)
                    || c.contains(Change.PARTS)) {
                refresh();
            }
            if (c.contains(Change.DOCUMENT)) {
                String n = model.takeNotice();
                if (n != null) {
                    // After the command that made the change has shown its own message: the notice comes first.
                    int seen = messageCount;
                    SwingUtilities.invokeLater(() -> showNotice(n, seen));
                }
            }
            if (c.contains(Change.WEIGHTS)) {
                refresh(); // the weight under the mouse
            }
        });
        view.addViewListener(this::refresh);
        Timer t = new Timer(500, e -> refreshFrameTime());
        t.start();
        refresh();
    }

    /** Shows a message in place of the hint for a few seconds. */
    void showMessage(String m) {
        showMessage(m, 6000);
    }

    private void showMessage(String m, long millis) {
        message = m;
        messageUntil = System.currentTimeMillis() + millis;
        messageCount++;
        refresh();
    }

    /** Shows a notice of the model, with the message a command showed meanwhile after it. */
    private void showNotice(String n, int seenMessages) {
        boolean other = messageCount > seenMessages && message != null && !message.startsWith(n);
        showMessage(other ? n + " — " + message : n, 10_000);
    }

    /** The text shown in place of the hint now (for tests). */
    String hintText() {
        return hint.getText();
    }

    /** The weight shown for the brush, or "" (for tests). */
    String weightText() {
        return weight.isVisible() ? weight.getText() : "";
    }

    void refresh() {
        if (message != null && System.currentTimeMillis() > messageUntil) {
            message = null;
        }
        hint.setText(message != null ? message : view.tool().hint(view));
        int b = model.selectedBone();
        if (b >= 0) {
            double a = Math.toDegrees(model.display().angle(b));
            bone.setText(String.format(Locale.ROOT, "%s  %.1f°%s", model.rig().bone(b).name(), a,
                    model.mode() == Mode.FIT ? " (rest)" : ""));
        } else {
            bone.setText("No bone selected");
        }
        refreshWeight(b);
        boolean cutting = model.parts().cutting();
        boolean working = model.binding().isBinding() || cutting;
        busy.setVisible(working);
        binding.setToolTipText(null);
        if (model.binding().isBinding()) {
            binding.setText("Binding…");
        } else if (cutting) {
            binding.setText("Cutting body parts…");
        } else if (model.parts().failure() != null) {
            binding.setText("Body parts failed");
            binding.setToolTipText(model.parts().failure());
        } else if (model.binding().failure() != null) {
            binding.setText("Binding failed");
            binding.setToolTipText(model.binding().failure());
        } else if (model.isBound()) {
            long ms = model.binding().lastMillis();
            binding.setText(ms > 0 ? "Bound (" + ms + " ms)" : ms == 0 ? "Bound (<1 ms)" : "Bound");
            binding.setToolTipText(model.settings().method().id() + " skinning, " + model.mesh().triangleCount() + " triangles");
        } else {
            binding.setText(model.mode() == Mode.FIT ? "Fitting" : "Not bound");
        }
        zoom.setText(Math.round(view.camera().scale() * 100) + " %");
        refreshFrameTime();
    }

    /** With the weight brush the selected bone's weight under the mouse; with another tool its note there (the part tools: the part). */
    private void refreshWeight(int b) {
        boolean show = view.tool() instanceof WeightBrushTool && b >= 0 && view.pointerInside();
        String note = view.pointerInside() ? view.tool().pointerNote(view, view.pointerPictureX(), view.pointerPictureY()) : null;
        if (show) {
            double w = model.binding().weightAt(view.pointerPictureX(), view.pointerPictureY(), b);
            weight.setText(Double.isNaN(w) ? (model.isBound() ? "Weight here: – (no picture)" : "Weight here: – (not bound)")
                    : String.format(Locale.ROOT, "Weight here: %.2f", w));
        } else if (note != null) {
            weight.setText(note);
        }
        weight.setVisible(show || note != null);
        weightSeparator.setVisible(show || note != null);
    }

    private void refreshFrameTime() {
        // The first frames include creating the GL context and uploading the picture: leave them out.
        double ms = view.frameTimes().total() > 4 ? view.frameTimes().medianMillis((int) Math.min(30, view.frameTimes().total() - 3)) : Double.NaN;
        frame.setText(Double.isNaN(ms) ? "– ms/frame" : String.format(Locale.ROOT, "%.1f ms/frame", ms));
        if (message != null && System.currentTimeMillis() > messageUntil) {
            message = null;
            hint.setText(view.tool().hint(view));
        }
    }

    private static JSeparator separator() {
        JSeparator s = new JSeparator(SwingConstants.VERTICAL);
        s.setPreferredSize(new Dimension(1, 14));
        return s;
    }
}
