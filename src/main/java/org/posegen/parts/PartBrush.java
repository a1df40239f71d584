package org.posegen.parts;

/**
 * The part brush: a round dab gives every labelled pixel under it to one part, so a user moves
 * pixels from one part to another where the automatic map is wrong. Transparent pixels stay in no
 * part. Works on a label array in place (a stroke's dabs one after another); coordinates and radius
 * in picture pixels, a pixel counting as under the dab when its centre is.
 */
public final class PartBrush {
    private PartBrush() {
    }

    /**
     * Gives the labelled pixels within {@code radius} of (x, y) to {@code part}.
     *
     * @param labels the labels, row by row, changed in place
     * @return how many pixels changed part
     */
    public static int dab(short[] labels, int width, int height, double x, double y, double radius, int part) {
        if (!(radius > 0) || Double.isInfinite(radius)) {
            throw new IllegalArgumentException("brush radius must be positive, got " + radius);
        }
        int x0 = Math.max(0, (int) Math.floor(x - radius)), x1 = Math.min(width - 1, (int) Math.ceil(x + radius));
        int y0 = Math.max(0, (int) Math.floor(y - radius)), y1 = Math.min(height - 1, (int) Math.ceil(y + radius));
        double r2 = radius * radius;
        int changed = 0;
        for (int py = y0; py <= y1; py++) {
            double dy = py + 0.5 - y;
            for (int px = x0; px <= x1; px++) {
                double dx = px + 0.5 - x;
                int i = py * width + px;
                if (dx * dx + dy * dy <= r2 && labels[i] != PartMap.NONE && labels[i] != part) {
                    labels[i] = (short) part;
                    changed++;
                }
            }
        }
        return changed;
    }
}
