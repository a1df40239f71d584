package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.posegen.frames.FrameView;
import org.posegen.io.Json;
import org.posegen.render.OffscreenRenderer;
import org.posegen.testutil.GlTestSupport;

/**
 * Exports from the editor: the timeline's clip as frames, a GIF and a sprite sheet through the
 * command line's writers, and "fit" proposed exactly when the character leaves the picture.
 */
class AnimationExportTest extends PoseDocumentTestBase {
    private int bone(String n) {
        return model.rig().indexOf(n);
    }

    /** Key 0 at rest, key 1 at 0.5 s with the whole body turned a quarter (lying: the head past the picture's right edge). */
    private ClipOperations lyingDownClip() {
        ClipOperations clips = new ClipOperations(model);
        clips.setFps(8);
        clips.addKey(0);
        model.posing().rotateBone(bone("spine"), Math.toRadians(-90), false);
        clips.addKey(0.5);
        model.posing().resetPose();
        return clips;
    }

    private AnimationExport.Settings settings(AnimationExport.Format f, Path out, FrameView.Bounds b) {
        return new AnimationExport.Settings(f, out, "lie", b, 8, ExportOptions.plain());
    }

    @Test
    void fitIsProposedExactlyWhenTheCharacterLeavesThePicture() {
        assertFalse(Exports.leavesPicture(model), "the test biped at rest lies inside its picture");
        model.posing().rotateBone(bone("spine"), Math.toRadians(-90), false);
        assertTrue(Exports.leavesPicture(model), "lying down, the head is past the right edge");
        FrameView fit = Exports.view(model, FrameView.Bounds.FIT);
        assertTrue(fit.x() + fit.width() > model.picture().getWidth(), fit.toString());
        model.posing().resetPose();

        lyingDownClip();
        AnimationExport e = AnimationExport.clip(model, settings(AnimationExport.Format.FRAMES, dir.resolve("f"),
                FrameView.Bounds.PICTURE));
        assertTrue(e.leavesPicture(), "a frame of the clip leaves the picture");
        new ClipOperations(model).deleteKey(1);
        assertFalse(AnimationExport.clip(model, settings(AnimationExport.Format.FRAMES, dir.resolve("f"),
                FrameView.Bounds.PICTURE)).leavesPicture());
        new ClipOperations(model).newClip(null);
        assertThrows(IllegalStateException.class, () -> AnimationExport.clip(model,
                settings(AnimationExport.Format.GIF, dir.resolve("x.gif"), FrameView.Bounds.PICTURE)));
    }

    @Test
    void theClipIsWrittenAsFramesAGifAndASpriteSheet() throws Exception {
        GlTestSupport.assumeGl();
        lyingDownClip();
        int n = model.document().timeline().toClip().frameCount();
        assertEquals(5, n, "0.5 s at 8 fps, once");
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            Path folder = dir.resolve("frames");
            AnimationExport frames = AnimationExport.clip(model, settings(AnimationExport.Format.FRAMES, folder, FrameView.Bounds.FIT));
            assertEquals(n, frames.run(r, k -> { }, () -> false));
            try (Stream<Path> s = Files.list(folder)) {
                assertEquals(n, s.filter(p -> p.getFileName().toString().matches("lie_000\\d\\.png")).count());
            }
            BufferedImage last = ImageIO.read(folder.resolve("lie_0005.png").toFile());
            assertTrue(last.getWidth() > model.picture().getWidth(), "fit grows the frame around the lying character");
            assertTrue(opaqueBorderFree(last), "nothing is cut off: no opaque pixel on the border");
            assertTrue(frames.wouldOverwrite());

            Path gif = dir.resolve("lie.gif");
            AnimationExport g = AnimationExport.clip(model, settings(AnimationExport.Format.GIF, gif, FrameView.Bounds.PICTURE));
            assertFalse(g.wouldOverwrite());
            g.run(r, k -> { }, () -> false);
            ImageReader reader = ImageIO.getImageReadersByFormatName("gif").next();
            try (ImageInputStream in = ImageIO.createImageInputStream(new File(gif.toString()))) {
                reader.setInput(in);
                assertEquals(n, reader.getNumImages(true));
                assertEquals(model.picture().getWidth(), reader.getWidth(0), "picture bounds: the picture's size");
            } finally {
                reader.dispose();
            }

            Path sheet = dir.resolve("lie.png");
            AnimationExport.clip(model, settings(AnimationExport.Format.SHEET, sheet, FrameView.Bounds.PICTURE)).run(r, k -> { }, () -> false);
            JsonNode atlas = Json.read(dir.resolve("lie.json"));
            assertEquals(n, atlas.get("frames").size());
            assertTrue(Files.size(sheet) > 0);

            // cancelled after the second frame: the GIF that was there stays as it was
            long before = Files.size(gif);
            int[] seen = {0};
            int done = AnimationExport.clip(model, settings(AnimationExport.Format.GIF, gif, FrameView.Bounds.FIT))
                    .run(r, k -> seen[0] = k, () -> seen[0] >= 2);
            assertEquals(2, done);
            assertEquals(before, Files.size(gif));
        }
    }

    private static boolean opaqueBorderFree(BufferedImage img) {
        int w = img.getWidth(), h = img.getHeight();
        for (int x = 0; x < w; x++) {
            if ((img.getRGB(x, 0) >>> 24) != 0 || (img.getRGB(x, h - 1) >>> 24) != 0) {
                return false;
            }
        }
        for (int y = 0; y < h; y++) {
            if ((img.getRGB(0, y) >>> 24) != 0 || (img.getRGB(w - 1, y) >>> 24) != 0) {
                return false;
            }
        }
        return true;
    }
}
