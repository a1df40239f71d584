package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.posegen.io.PictureIO;

/** Pictures the fit must refuse with its own message, found by a hostile tester: never a rig in the air, never an internal error. */
class FitRefusalTest {
    /** The default character cut to its opaque box. */
    private static BufferedImage character() {
        BufferedImage p = PictureIO.read(Path.of("assets/character.png"));
        int x0 = p.getWidth(), y0 = p.getHeight(), x1 = -1, y1 = -1;
        for (int y = 0; y < p.getHeight(); y++) {
            for (int x = 0; x < p.getWidth(); x++) {
                if (p.getRGB(x, y) >>> 24 != 0) {
                    x0 = Math.min(x0, x);
                    y0 = Math.min(y0, y);
                    x1 = Math.max(x1, x);
                    y1 = Math.max(y1, y);
                }
            }
        }
        return p.getSubimage(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }

    /** Two characters side by side whose hands overlap: the pelvis would land in the air between them. */
    @Test
    void twoCharactersHoldingHandsAreNoBiped() {
        BufferedImage one = character();
        int overlap = 60, w = 2 * one.getWidth() - overlap;
        BufferedImage two = new BufferedImage(w + 20, one.getHeight() + 20, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = two.createGraphics();
        g.drawImage(one, 10, 10, null);
        g.drawImage(one, 10 + one.getWidth() - overlap, 10, null);
        g.dispose();
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(two));
        assertTrue(e.getMessage().startsWith("no recognisable biped"), e.getMessage());
    }

    /** The default character resized to 640x8 by ImageMagick (the picture that ended in a null pointer). */
    @Test
    void theSquashedPictureThatEndedInANullPointerIsRefused() {
        BufferedImage p = PictureIO.read(Path.of("src/test/resources/fit/refused/squashed-640x8.png"));
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(p));
        assertTrue(e.getMessage().startsWith("no recognisable biped"), e.getMessage());
    }

    /** The character squashed to a few pixels' height: refused as no biped or a valid rig (heights 4-40 px once ended in a null pointer). */
    @Test
    void aSquashedCharacterIsRefusedOrFittedNeverAnInternalError() {
        BufferedImage one = character();
        for (int h : new int[]{3, 4, 6, 8, 12, 20, 40}) {
            BufferedImage p = new BufferedImage(640, h + 4, BufferedImage.TYPE_INT_ARGB);
            Graphics2D g = p.createGraphics();
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
            g.drawImage(one, 0, 2, 640, h, null);
            g.dispose();
            try {
                FitResult r = BipedFit.fit(p); // a fit, if any, is a valid skeleton
                assertNull(Crossings.find(r.rig()), "height " + h);
                for (int b = 0; b < r.rig().boneCount(); b++) {
                    assertTrue(r.rig().bone(b).length() > 0, "height " + h + ": bone " + r.rig().bone(b).name());
                }
            } catch (FitException e) {
                assertTrue(e.getMessage().startsWith("no recognisable biped"), h + ": " + e.getMessage());
            }
        }
    }
}
