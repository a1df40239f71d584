package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.posegen.scene.RiggedCharacter;

/**
 * Where a hanging arm covered the torso's side, the torso's texture ends in the torso's own outline
 * ({@link HiddenOutline}): measured against the torso drawn alone, which has its whole outline.
 */
class HiddenOutlineTest {
    private static int[] argb(BufferedImage p) {
        return p.getRGB(0, 0, p.getWidth(), p.getHeight(), null, 0, p.getWidth());
    }

    private static int lum(int c) {
        return (299 * ((c >> 16) & 0xFF) + 587 * ((c >> 8) & 0xFF) + 114 * (c & 0xFF)) / 1000;
    }

    /**
     * Over the rows the right arm covers the torso's side in: the share whose torso texture, going out
     * from the torso's middle, ends in the outline's colour (the last opaque pixel dark), as the torso
     * drawn alone ends in its outline; and the share of the filled pixels deeper than the outline that
     * are dark (a line drawn where there is cloth).
     */
    static double[] outlineShares(HangingArmFigure f, PartMap map, PartLayers layers) {
        int torso = map.groups().partOf(f.rig.indexOf("spine"));
        int w = f.width, rows = 0, ending = 0, deep = 0, deepDark = 0;
        for (int y = 0; y < f.height; y++) {
            int last = -1;
            boolean underArm = false;
            for (int x = w / 2; x < w; x++) {
                if ((layers.pixel(torso, x, y) >>> 24) >= 128) {
                    last = x;
                    underArm |= layers.isHidden(torso, x, y) && f.armR[y * w + x];
                }
            }
            if (last < 0 || !underArm || !layers.isHidden(torso, last, y)) {
                continue;
            }
            rows++;
            ending += lum(layers.pixel(torso, last, y)) < 90 ? 1 : 0;
            for (int x = w / 2; x < last - 8; x++) {
                if (layers.isHidden(torso, x, y) && lum(f.torsoAlone.getRGB(x, y)) >= 60) {
                    deep++;
                    deepDark += lum(layers.pixel(torso, x, y)) < 90 ? 1 : 0;
                }
            }
        }
        assertTrue(rows > 40 && deep > 100, "rows ending under the arm " + rows + ", filled cloth pixels " + deep);
        return new double[]{(double) ending / rows, (double) deepDark / deep};
    }

    @Test
    void theTorsosSideUnderAHangingArmEndsInItsOutline() {
        for (int variant = 0; variant < 4; variant++) {
            HangingArmFigure f = HangingArmFigure.draw(variant);
            RiggedCharacter c = PartMapTest.figure(f);
            PartMap map = Parts.map(c);
            double[] s = outlineShares(f, map, PartLayers.compute(map, argb(c.picture())));
            System.out.printf("variant %d: rows ending in the outline %.3f, cloth drawn dark %.3f%n", variant, s[0], s[1]);
            assertTrue(s[0] >= 0.9, "variant " + variant + ": only " + s[0] + " of the rows under the arm end in the outline");
            assertTrue(s[1] <= 0.05, "variant " + variant + ": " + s[1] + " of the hidden cloth drawn dark");
        }
    }
}
