package org.posegen.editor.ui;

import java.awt.Graphics;

import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.awt.GLJPanel;

/** The view's GLJPanel, recording how long each paint (render, read back and blit) takes. Event thread. */
final class TimedGlPanel extends GLJPanel {
    private final transient FrameTimes times;

    TimedGlPanel(GLCapabilities caps, FrameTimes times) {
        super(caps);
        this.times = times;
    }

    @Override
    protected void paintComponent(Graphics g) {
        long t0 = System.nanoTime();
        super.paintComponent(g);
        times.add(System.nanoTime() - t0);
    }
}
