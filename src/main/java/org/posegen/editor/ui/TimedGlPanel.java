package org.posegen.editor.ui;

import java.awt.Graphics;
import java.awt.Graphics2D;
import java.util.function.Consumer;

import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.awt.GLJPanel;

/**
 * The view's GLJPanel, recording how long each paint (render, read back and blit) takes, and
 * painting a Java2D overlay over the GL picture (the cut tool's stroke while it is drawn). Event thread.
 */
final class TimedGlPanel extends GLJPanel {
    private final transient FrameTimes times;
    private final transient Consumer<Graphics2D> overlay;

    TimedGlPanel(GLCapabilities caps, FrameTimes times, Consumer<Graphics2D> overlay) {
        super(caps);
        this.times = times;
        this.overlay = overlay;
    }

    @Override
    protected void paintComponent(Graphics g) {
        long t0 = System.nanoTime();
        super.paintComponent(g);
        times.add(System.nanoTime() - t0);
        Graphics2D g2 = (Graphics2D) g.create();
        try {
            overlay.accept(g2);
        } finally {
            g2.dispose();
        }
    }
}
