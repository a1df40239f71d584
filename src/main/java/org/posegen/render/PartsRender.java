package org.posegen.render;

import java.awt.AlphaComposite;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;

import org.posegen.parts.PartedCharacter;

/**
 * Renders a {@link PartedCharacter}: each part's mesh with its own texture and triangle order,
 * composited from back to front; the bone overlay (when the style shows it) is drawn once, over
 * the front part, the wireframe over every part.
 */
public final class PartsRender {
    private PartsRender() {
    }

    /**
     * The posed parts at their current positions as a new TYPE_INT_ARGB picture (straight alpha).
     *
     * @param style what to draw besides the picture, or null for the picture only
     */
    public static BufferedImage render(OffscreenRenderer r, PartedCharacter pc, RenderStyle style, double scale) {
        return render(r, pc, style, scale, 0, 0, pc.map().width(), pc.map().height());
    }

    /**
     * Like {@link #render(OffscreenRenderer, PartedCharacter, RenderStyle, double)}, of the view from
     * ({@code viewX}, {@code viewY}) of {@code viewWidth} x {@code viewHeight} picture pixels, which may
     * reach beyond the picture (see {@link OffscreenRenderer#render(org.posegen.mesh.CanvasMesh,
     * float[], BufferedImage, RenderStyle, double, double, double, double, double, BufferedImage)}).
     */
    public static BufferedImage render(OffscreenRenderer r, PartedCharacter pc, RenderStyle style, double scale,
                                       double viewX, double viewY, double viewWidth, double viewHeight) {
        int[] order = pc.drawOrder();
        int last = -1;
        for (int p : order) {
            if (pc.mesh(p).triangleCount() > 0) {
                last = p;
            }
        }
        RenderStyle base = style == null ? new RenderStyle() : style;
        RenderStyle under = base.copy().showBones(false);
        BufferedImage out = null;
        Graphics2D g = null;
        for (int p : order) {
            if (pc.mesh(p).triangleCount() == 0) {
                continue;
            }
            r.setTriangleOrder(pc.triangleOrder(p));
            BufferedImage img = r.render(pc.mesh(p), pc.positions(p), pc.texture(p), pc.textureX(p), pc.textureY(p),
                    p == last ? base : under, scale, viewX, viewY, viewWidth, viewHeight, null);
            if (out == null) {
                out = img;
                g = out.createGraphics();
                g.setComposite(AlphaComposite.SrcOver);
            } else {
                g.drawImage(img, 0, 0, null);
            }
        }
        if (g != null) {
            g.dispose();
        }
        if (out == null) {
            int w = (int) Math.round(viewWidth * scale), h = (int) Math.round(viewHeight * scale);
            out = new BufferedImage(Math.max(1, w), Math.max(1, h), BufferedImage.TYPE_INT_ARGB);
        }
        return out;
    }
}
