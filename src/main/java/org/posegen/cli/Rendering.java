package org.posegen.cli;

import org.posegen.render.GlSupport;
import org.posegen.render.OffscreenRenderer;

/** Opens the offscreen renderer, or fails with one clear line when there is no OpenGL. */
final class Rendering {
    private Rendering() {
    }

    static OffscreenRenderer open() {
        if (!GlSupport.isAvailable()) {
            throw new Main.CliFailure("cannot render: no OpenGL available (" + GlSupport.unavailableReason()
                    + "); on a machine without a display run under xvfb-run");
        }
        return new OffscreenRenderer();
    }
}
