package org.posegen.skeleton;

import java.util.ArrayList;
import java.util.List;

/**
 * The bones of a rig that lie mostly off a picture's opaque area: a sign that the rig was made for
 * another picture, or that a bone was dragged out of the character (its parts and weights would come
 * out empty or wrong). A bone counts as over the picture when at least {@value #OVER} of
 * {@value #SAMPLES} points evenly spaced from its start to its end are within {@link #radius} pixels
 * of an opaque pixel. Stateless; positions in picture pixels.
 */
public final class BonesOffPicture {
    static final int SAMPLES = 9;
    /** Samples over the opaque area that make a bone count as over the picture: more than half. */
    static final int OVER = SAMPLES / 2 + 1;

    private BonesOffPicture() {
    }

    /** How near an opaque pixel a sample must be: 1 % of the picture's diagonal, at least 2 px. */
    static int radius(int w, int h) {
        return (int) Math.max(2, Math.round(0.01 * Math.hypot(w, h)));
    }

    /** The names of {@code rig}'s bones mostly off the opaque area of {@code alpha} ({@code w} x {@code h}, row by row), in rig order. */
    public static List<String> of(SkeletonData rig, byte[] alpha, int w, int h) {
        if (alpha.length != w * h) {
            throw new IllegalArgumentException("alpha has " + alpha.length + " pixels, not " + w + "x" + h);
        }
        int r = radius(w, h);
        List<String> off = new ArrayList<>();
        for (int b = 0; b < rig.boneCount(); b++) {
            BoneData d = rig.bone(b);
            int over = 0;
            for (int s = 0; s < SAMPLES && over < OVER; s++) {
                double t = s / (SAMPLES - 1.0);
                over += opaqueNear(alpha, w, h, d.startX() + t * (d.endX() - d.startX()), d.startY() + t * (d.endY() - d.startY()), r) ? 1 : 0;
            }
            if (over < OVER) {
                off.add(d.name());
            }
        }
        return off;
    }

    private static boolean opaqueNear(byte[] alpha, int w, int h, double x, double y, int r) {
        if (!Double.isFinite(x) || !Double.isFinite(y)) {
            return false;
        }
        int cx = (int) Math.floor(x), cy = (int) Math.floor(y);
        if (cx < -r || cy < -r || cx >= w + r || cy >= h + r) {
            return false;
        }
        for (int py = Math.max(0, cy - r); py <= Math.min(h - 1, cy + r); py++) {
            for (int px = Math.max(0, cx - r); px <= Math.min(w - 1, cx + r); px++) {
                if (alpha[py * w + px] != 0 && (px - cx) * (px - cx) + (py - cy) * (py - cy) <= r * r) {
                    return true;
                }
            }
        }
        return false;
    }

    /** One line naming the bones mostly off the picture (at most five by name), or null when there are none. */
    public static String note(List<String> off, int boneCount, String rigName, String pictureName) {
        if (off.isEmpty()) {
            return null;
        }
        String names = String.join(", ", off.subList(0, Math.min(5, off.size()))) + (off.size() > 5 ? ", ..." : "");
        return rigName + ": " + off.size() + " of " + boneCount + " bones (" + names + ") lie mostly outside " + pictureName
                + "'s opaque area: is the rig made for another picture? (without --rig, the biped is fitted to the picture)";
    }
}
