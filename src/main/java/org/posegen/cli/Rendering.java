package org.posegen.cli;

import org.posegen.render.GlSupport;
import org.posegen.render.OffscreenRenderer;

/** Opens the offscreen renderer, or fails with one clear line when there is no OpenGL. */
final class Rendering {
    private Rendering() {
    }

    static OffscreenRenderer open() {
        if (!GlSupport.isAvailable()) {
            String why = GlSupport.unavailableReason();
            boolean noDisplay = why.startsWith("no X display");
            throw new Main.CliFailure("cannot render: " + (noDisplay ? "no OpenGL available (" + why
                    + "); on a machine without a display run under xvfb-run" : why));
        }
        return new OffscreenRenderer();
    }
}
