package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.posegen.io.PictureIO;
import org.posegen.picture.FlatBackground;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.BipedFit;

/** A JPEG (no transparency) imported: the notice, then its flat background removed as one edit, with the biped fitted. */
class BackgroundRemovalTest extends PoseDocumentTestBase {

    @Test
    void aJpegGetsANoticeAndItsBackgroundRemovedAsOneEditWithTheBipedFitted() throws Exception {
        Path jpeg = org.posegen.testutil.TestPictures.kidOnWhiteJpeg(dir.resolve("kid.jpg"));
        model.loader().importPicture(jpeg);
        String notice = model.takeNotice();
        assertTrue(notice.startsWith("The picture has no transparent background"), notice);
        assertTrue(BackgroundRemoval.needed(model.picture()));
        BufferedImage withBackground = model.picture();

        FlatBackground.Result preview = FlatBackground.remove(model.picture(), FlatBackground.DEFAULT_TOLERANCE);
        assertTrue(preview.isFlat());
        AutoFit.Outcome fit = BackgroundRemoval.apply(model, preview);
        assertTrue(fit.fitted(), fit.notice());
        assertEquals("Undo Remove background", model.undoName());
        Path saved = dir.resolve("kid-transparent.png");
        assertEquals(saved.toAbsolutePath(), model.document().picturePath());
        assertTrue(Files.isRegularFile(saved));
        BufferedImage written = PictureIO.read(saved);
        assertEquals(0, written.getRGB(2, 2) >>> 24, "the corner is transparent in the saved file");
        assertEquals(0, model.picture().getRGB(2, 2) >>> 24);
        double[] want = Biped.joints(BipedFit.fit(preview.picture()).rig()), got = Biped.joints(model.rig());
        for (int i = 0; i < want.length; i++) {
            assertEquals(want[i], got[i], 1e-6);
        }

        model.undo();
        assertEquals(jpeg.toAbsolutePath(), model.document().picturePath());
        assertEquals(withBackground.getRGB(2, 2), model.picture().getRGB(2, 2));
        assertEquals("Undo Import picture kid.jpg", model.undoName());
        model.redo();
        assertFalse(BackgroundRemoval.needed(model.picture()));
    }

    @Test
    void theSavedPictureIsBesideTheOriginalAndNeverTheOriginal() {
        assertEquals(Path.of("/p/kid-transparent.png"), BackgroundRemoval.fileFor(Path.of("/p/kid.jpg")));
        assertEquals(Path.of("/p/a-transparent-transparent.png"), BackgroundRemoval.fileFor(Path.of("/p/a-transparent.png")));
        assertEquals(Path.of("/p/photo-transparent.png"), BackgroundRemoval.fileFor(Path.of("/p/photo")));
    }
}
