package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.BitSet;

import org.junit.jupiter.api.Test;
import org.posegen.scene.RiggedCharacter;

/** What the torso shows where a raised arm uncovers it: the patch fill in use against the nearest-pixel fill. */
class HiddenFillTest {
    private static int[] argb(BufferedImage p) {
        return p.getRGB(0, 0, p.getWidth(), p.getHeight(), null, 0, p.getWidth());
    }

    /** Mean largest-channel difference from the torso drawn alone over the torso pixels the right arm hid. */
    private static double uncoveredError(HangingArmFigure f, PartMap map, PartLayers layers) {
        int torso = map.groups().partOf(f.rig.indexOf("spine"));
        double sum = 0;
        int n = 0;
        for (int i = 0; i < f.torso.length; i++) {
            int x = i % f.width, y = i / f.width;
            if (layers.isHidden(torso, x, y) && f.torso[i] && f.armR[i]) {
                sum += ArmRaise.maxChannelDiff(layers.pixel(torso, x, y), f.torsoAlone.getRGB(x, y));
                n++;
            }
        }
        assertTrue(n > 500, "torso pixels under the arm filled: " + n);
        return sum / n;
    }

    /** The uncovered torso's error with the patch fill in use and with the nearest fill, on figure {@code variant}. */
    private static double[] errors(int variant) {
        HangingArmFigure f = HangingArmFigure.draw(variant);
        RiggedCharacter c = PartMapTest.figure(f);
        PartMap map = Parts.map(c);
        int[] argb = argb(c.picture());
        return new double[]{uncoveredError(f, map, PartLayers.compute(map, argb)),
            uncoveredError(f, map, PartLayers.compute(map, argb, PatchFillTest.NEAREST))};
    }

    @Test
    void aCheckedShirtContinuesUnderTheArm() {
        double[] e = errors(3);
        assertTrue(e[0] < 0.3 * e[1], "uncovered torso off by " + e[0] + " (nearest fill: " + e[1] + ")");
    }

    @Test
    void stripesUnderTheArmKeepTheirEdgesBetterThanTheNearestFill() {
        double[] e = errors(2);
        assertTrue(e[0] < 0.8 * e[1], "uncovered torso off by " + e[0] + " (nearest fill: " + e[1] + ")");
    }

    @Test
    void theDoctorsTorsoUnderHerHandShowsNoDarkStreaks() {
        RiggedCharacter c = RealDrawings.character(RealDrawings.CASES[0]);
        PartMap map = Parts.map(c);
        int[] argb = argb(c.picture());
        int torso = map.groups().partOf(c.rig().indexOf("spine"));
        double patch = darkShare(map, argb, PartLayers.compute(map, argb), torso);
        double nearest = darkShare(map, argb, PartLayers.compute(map, argb, PatchFillTest.NEAREST), torso);
        assertTrue(nearest > 0.1, "the nearest fill copies the lines: " + nearest);
        assertTrue(patch < 0.05 && patch < nearest / 4, "filled pixels darker than the coat's colours: " + patch
                + " (nearest fill: " + nearest + ")");
    }

    /** Line pixels for {@link #darkShare}: within this many pixels (chessboard) of a drawn line's colour step. */
    private static final int LINE_REACH = 4;

    /**
     * The share of part p's filled pixels darker than its darkest colour band: the part's own opaque
     * pixels farther than {@link #LINE_REACH} from a colour step of {@link PartMapper#INK_EDGE} (so not
     * a line, however thick it is drawn) binned by luminance into 16 bands; the darkest band holding at
     * least 1 % of them is the darkest colour the part is painted in, and a filled pixel below it is a
     * line or shadow copied into the fill.
     */
    static double darkShare(PartMap map, int[] argb, PartLayers layers, int p) {
        int w = map.width(), h = map.height();
        short[] label = map.labels();
        int[] bands = new int[16];
        int n = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = y * w + x;
                if (label[i] == p && (argb[i] >>> 24) >= 128 && !nearLine(argb, w, h, x, y)) {
                    bands[luminance(argb[i]) / 16]++;
                    n++;
                }
            }
        }
        int band = 0;
        while (band < 15 && bands[band] < 0.01 * n) {
            band++;
        }
        BitSet hidden = layers.hidden(p); // indexed over the part's texture box, as its texture
        int dark = 0, counted = 0;
        for (int i = hidden.nextSetBit(0); i >= 0; i = hidden.nextSetBit(i + 1)) {
            if (!atTheEnd(map, layers, p, i)) {
                dark += luminance(layers.texture(p)[i]) < 16 * band ? 1 : 0;
                counted++;
            }
        }
        return (double) dark / counted;
    }

    /**
     * Whether texture pixel i of part p lies within {@link #LINE_REACH} of where the part's texture
     * ends (a pixel neither its own nor hidden): there {@link HiddenOutline} draws the part's outline on
     * purpose, which is not a line copied into the fill.
     */
    private static boolean atTheEnd(PartMap map, PartLayers layers, int p, int i) {
        int bw = layers.boxWidth(p), bh = layers.boxHeight(p), bx = i % bw, by = i / bw;
        for (int y = by - LINE_REACH; y <= by + LINE_REACH; y++) {
            for (int x = bx - LINE_REACH; x <= bx + LINE_REACH; x++) {
                if (x < 0 || y < 0 || x >= bw || y >= bh) {
                    return true;
                }
                int px = layers.boxX(p) + x, py = layers.boxY(p) + y;
                if (map.labels()[py * map.width() + px] != p && !layers.hidden(p).get(y * bw + x)) {
                    return true;
                }
            }
        }
        return false;
    }

    private static boolean nearLine(int[] argb, int w, int h, int x, int y) {
        int c = argb[y * w + x];
        for (int yy = Math.max(0, y - LINE_REACH); yy <= Math.min(h - 1, y + LINE_REACH); yy++) {
            for (int xx = Math.max(0, x - LINE_REACH); xx <= Math.min(w - 1, x + LINE_REACH); xx++) {
                if (PartMapper.colourStep(c, argb[yy * w + xx]) >= PartMapper.INK_EDGE) {
                    return true;
                }
            }
        }
        return false;
    }

    private static int luminance(int c) {
        return (299 * ((c >> 16) & 0xFF) + 587 * ((c >> 8) & 0xFF) + 114 * (c & 0xFF)) / 1000;
    }
}
