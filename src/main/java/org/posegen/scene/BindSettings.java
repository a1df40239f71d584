package org.posegen.scene;

import org.posegen.mesh.CanvasBuilder;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/**
 * How a picture is meshed, bound to its rig and deformed.
 *
 * @param method skinning variant
 * @param sigma  Gaussian sigma in pixels, or NaN for the rig's default
 * @param cell   size of one canvas square in pixels
 * @param trim   drop canvas squares over fully transparent picture parts
 * @param blend  how the deformer blends the bones' motions (null or the four-value constructor: linear)
 */
public record BindSettings(SkinningMethod method, double sigma, double cell, boolean trim, BlendMode blend) {

    /** A null blend mode means linear. */
    public BindSettings {
        if (blend == null) {
            blend = BlendMode.LINEAR;
        }
    }

    /** Settings with linear blending. */
    public BindSettings(SkinningMethod method, double sigma, double cell, boolean trim) {
        this(method, sigma, cell, trim, BlendMode.LINEAR);
    }

    public static BindSettings defaults() {
        return new BindSettings(SkinningMethod.GAUSSIAN, Double.NaN, CanvasBuilder.DEFAULT_CELL, true);
    }

    public BindSettings withMethod(SkinningMethod m) {
        return new BindSettings(m, sigma, cell, trim, blend);
    }

    public BindSettings withSigma(double s) {
        return new BindSettings(method, s, cell, trim, blend);
    }

    /** These settings with another blend mode. */
    public BindSettings withBlend(BlendMode b) {
        return new BindSettings(method, sigma, cell, trim, b);
    }
}
