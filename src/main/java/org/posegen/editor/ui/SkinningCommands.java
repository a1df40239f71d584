package org.posegen.editor.ui;

import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/**
 * The Skinning menu's commands: bind with a method and sigma, and choose the blending. The
 * toolbar's controls for them are {@link SkinningControls}. Runs on the event thread.
 */
final class SkinningCommands {
    private final Commands c;

    SkinningCommands(Commands c) {
        this.c = c;
    }

    private EditorSession model() {
        return c.model();
    }

    /**
     * Auto skinning: binds with the given method and sigma (NaN: the rig's default) and goes to
     * posing.
     */
    void autoSkinning(SkinningMethod method, double sigma) {
        BindSettings s = model().settings().withMethod(method).withSigma(sigma);
        model().rigOperations().setSkinning(s);
        if (c.view().tool() == c.moveTool) {
            c.setTool(c.lastRotateTool()); // fitting is done: pose
        } else {
            model().setMode(Mode.POSE); // keep the tool in use (the brush, the camera, a rotate tool)
        }
        c.status("Auto skinning (" + s.method().id() + "): "
                + (c.view().tool() == c.brushTool ? "paint on, or click a pose button" : "now click a pose button, or drag a bone to pose it"));
    }

    void setBlend(BlendMode mode) {
        model().rigOperations().setBlendMode(mode);
        c.status(mode == BlendMode.RIGID
                ? "Rigid blending: bent joints turn instead of collapsing"
                : "Linear blending (the thesis's linear blend skinning)");
    }
}
