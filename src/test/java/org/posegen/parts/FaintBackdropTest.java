package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;

/**
 * A figure on a faint backdrop (alpha 30 on every pixel the figure leaves, as a haze or a picture
 * exported with a barely visible background): the backdrop is no piece of a limb. Before, every
 * faint pixel took the part of the nearest figure pixel, so the backdrop was cut into slabs that
 * flew off with the limbs; now what lies more than {@link PartMapper#FAINT_REACH} cells from the
 * figure stays with the body part, and the figure's own pixels get the parts they get without it.
 */
class FaintBackdropTest {
    @Test
    void aFaintBackdropStaysWithTheBodyAndTheFigureIsCutAsWithout() {
        HangingArmFigure f = HangingArmFigure.draw(0);
        BufferedImage plain = f.picture, hazy = new BufferedImage(plain.getWidth(), plain.getHeight(), BufferedImage.TYPE_INT_ARGB);
        int w = plain.getWidth(), h = plain.getHeight();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int c = plain.getRGB(x, y);
                hazy.setRGB(x, y, (c >>> 24) == 0 ? 0x1e808080 : c);
            }
        }
        PartMap without = Parts.map(RiggedCharacter.bind(plain, f.rig, BindSettings.defaults()));
        PartMap with = Parts.map(RiggedCharacter.bind(hazy, f.rig, BindSettings.defaults()));
        short[] a = without.labels(), b = with.labels();
        long figure = 0, same = 0, backdrop = 0, body = 0;
        for (int i = 0; i < a.length; i++) {
            if (a[i] != PartMap.NONE) {
                figure++;
                same += a[i] == b[i] ? 1 : 0;
            } else if (nearest(a, w, h, i) > 12) {
                backdrop++;
                body += b[i] == 0 ? 1 : 0;
            }
        }
        assertTrue(backdrop > 0.3 * a.length, "the backdrop is most of the picture: " + backdrop);
        assertEquals(backdrop, body, "backdrop pixels more than 12 px from the figure in the body part");
        assertTrue(same >= 0.995 * figure, same + " of the figure's " + figure + " pixels in the same part as without the backdrop");
    }

    /** The distance, in pixels along a row or column, to the nearest figure pixel, up to 13. */
    private static int nearest(short[] l, int w, int h, int i) {
        int x = i % w, y = i / w;
        for (int d = 1; d <= 12; d++) {
            for (int k = -d; k <= d; k++) {
                int[][] p = {{x + k, y - d}, {x + k, y + d}, {x - d, y + k}, {x + d, y + k}};
                for (int[] q : p) {
                    if (q[0] >= 0 && q[1] >= 0 && q[0] < w && q[1] < h && l[q[1] * w + q[0]] != PartMap.NONE) {
                        return d;
                    }
                }
            }
        }
        return 13;
    }
}
