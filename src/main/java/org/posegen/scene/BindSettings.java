package org.posegen.scene;

import org.posegen.mesh.CanvasBuilder;
import org.posegen.skinning.SkinningMethod;

/**
 * How a picture is meshed and bound to its rig.
 *
 * @param method skinning variant
 * @param sigma  Gaussian sigma in pixels, or NaN for the rig's default
 * @param cell   size of one canvas square in pixels
 * @param trim   drop canvas squares over fully transparent picture parts
 */
public record BindSettings(SkinningMethod method, double sigma, double cell, boolean trim) {

    public static BindSettings defaults() {
        return new BindSettings(SkinningMethod.GAUSSIAN, Double.NaN, CanvasBuilder.DEFAULT_CELL, true);
    }

    public BindSettings withMethod(SkinningMethod m) {
        return new BindSettings(m, sigma, cell, trim);
    }

    public BindSettings withSigma(double s) {
        return new BindSettings(method, s, cell, trim);
    }
}
