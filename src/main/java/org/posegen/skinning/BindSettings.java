package org.posegen.skinning;

import org.posegen.mesh.CanvasBuilder;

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

    /**
     * The Gaussian sigma these settings give for a character meshed as {@code mesh}, in pixels:
     * {@link #sigma} or, when NaN, the character's default ({@link SkinningService#defaultSigma}).
     */
    public double effectiveSigma(org.posegen.mesh.CanvasMesh mesh) {
        return Double.isNaN(sigma) ? SkinningService.defaultSigma(mesh) : sigma;
    }

    /** The canvas these settings mesh {@code argb} into ({@link CanvasBuilder#forPicture}). */
    public org.posegen.mesh.CanvasMesh canvasFor(java.awt.image.BufferedImage argb) {
        return CanvasBuilder.forPicture(argb, null, cell, trim);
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
