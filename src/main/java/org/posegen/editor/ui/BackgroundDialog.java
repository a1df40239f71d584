package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.Locale;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import javax.swing.SwingUtilities;

import org.posegen.picture.FlatBackground;

/**
 * File ▸ Remove Background…: a preview of the picture with its flat background removed, over a
 * checkerboard (what becomes transparent shows the squares), a tolerance slider and how much is
 * removed. The preview works on a copy at most {@link #PREVIEW} pixels on a side, so dragging the
 * slider stays quick on any picture; the picture itself is processed once, when accepted. On the
 * event thread.
 */
final class BackgroundDialog {
    /** Longest side of the preview, in pixels. */
    static final int PREVIEW = 420;

    private BackgroundDialog() {
    }

    /** Shows the dialog; the removal at the chosen tolerance, or null when cancelled. */
    static FlatBackground.Result ask(Component parent, BufferedImage picture, String name) {
        BufferedImage small = scaled(picture);
        JDialog d = new JDialog(SwingUtilities.getWindowAncestor(parent), "Remove background of " + name,
                JDialog.ModalityType.APPLICATION_MODAL);
        d.setName("removeBackground");
        JSlider tolerance = new JSlider(0, 128, FlatBackground.DEFAULT_TOLERANCE);
        tolerance.setName("tolerance");
        tolerance.setMajorTickSpacing(32);
        tolerance.setPaintTicks(true);
        tolerance.setPaintLabels(true);
        JLabel info = new JLabel();
        Preview preview = new Preview();
        Runnable update = () -> {
            FlatBackground.Result r = FlatBackground.remove(small, tolerance.getValue());
            preview.image = r.picture();
            preview.repaint();
            double share = 100.0 * r.removed() / ((double) small.getWidth() * small.getHeight());
            info.setText(String.format(Locale.ROOT, "<html>Tolerance %d: %.0f%% of the picture becomes transparent "
                    + "(background #%06X).%s</html>", tolerance.getValue(), share, r.background(), r.isFlat() ? ""
                    : "<br>The border is not one flat colour: little may be removed, or the wrong part."));
        };
        tolerance.addChangeListener(e -> update.run());
        update.run();
        boolean[] accepted = {false};
        JButton ok = new JButton("Remove Background");
        ok.setName("removeBackground.ok");
        ok.addActionListener(e -> {
            accepted[0] = true;
            d.dispose();
        });
        JButton cancel = new JButton("Cancel");
        cancel.addActionListener(e -> d.dispose());
        JPanel south = new JPanel(new BorderLayout(8, 8));
        south.add(tolerance, BorderLayout.NORTH);
        south.add(info, BorderLayout.CENTER);
        JPanel buttons = new JPanel();
        buttons.add(ok);
        buttons.add(cancel);
        south.add(buttons, BorderLayout.SOUTH);
        JPanel content = new JPanel(new BorderLayout(8, 8));
        content.setBorder(BorderFactory.createEmptyBorder(10, 10, 10, 10));
        content.add(preview, BorderLayout.CENTER);
        content.add(south, BorderLayout.SOUTH);
        preview.setPreferredSize(new Dimension(small.getWidth(), small.getHeight()));
        d.setContentPane(content);
        d.getRootPane().setDefaultButton(ok);
        d.pack();
        d.setLocationRelativeTo(parent);
        d.setVisible(true);
        return accepted[0] ? FlatBackground.remove(picture, tolerance.getValue()) : null;
    }

    private static BufferedImage scaled(BufferedImage p) {
        double f = Math.min(1, (double) PREVIEW / Math.max(p.getWidth(), p.getHeight()));
        int w = Math.max(1, (int) Math.round(p.getWidth() * f)), h = Math.max(1, (int) Math.round(p.getHeight() * f));
        BufferedImage s = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = s.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(p, 0, 0, w, h, null);
        g.dispose();
        return s;
    }

    /** The preview over a checkerboard. */
    private static final class Preview extends JComponent {
        BufferedImage image;

        @Override
        protected void paintComponent(Graphics g) {
            for (int y = 0; y < getHeight(); y += 10) {
                for (int x = 0; x < getWidth(); x += 10) {
                    g.setColor((x / 10 + y / 10) % 2 == 0 ? new Color(200, 200, 200) : new Color(150, 150, 150));
                    g.fillRect(x, y, 10, 10);
                }
            }
            if (image != null) {
                g.drawImage(image, 0, 0, null);
            }
        }
    }
}
