package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.posegen.mesh.AlphaMask;
import org.junit.jupiter.api.io.TempDir;

class PictureIOTest {
    @TempDir
    Path dir;

    @Test
    void pngKeepsItsAlpha() {
        BufferedImage img = new BufferedImage(7, 5, BufferedImage.TYPE_INT_ARGB);
        img.setRGB(3, 2, 0x80FF0000);
        Path f = dir.resolve("a.png");
        AtomicFiles.writePng(f, img);
        BufferedImage back = PictureIO.read(f);
        assertEquals(7, back.getWidth());
        assertEquals(0x80FF0000, back.getRGB(3, 2));
        assertEquals(0, back.getRGB(0, 0) >>> 24);
        byte[] mask = AlphaMask.of(back);
        assertEquals((byte) 0x80, mask[2 * 7 + 3]);
    }

    @Test
    void notAPictureIsRefused() throws IOException {
        Path f = dir.resolve("fake.png");
        Files.writeString(f, "this is text, not a PNG");
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().startsWith(f.toString()) && e.getMessage().contains("not a picture"), e.getMessage());
    }

    @Test
    void anAnimatedGifIsRefusedNamingItsFrameCountAndAStillGifIsRead() throws IOException {
        BufferedImage frame = new BufferedImage(8, 6, BufferedImage.TYPE_INT_ARGB);
        frame.setRGB(2, 3, 0xFFFF0000);
        Path animated = dir.resolve("walk.gif"), still = dir.resolve("still.gif");
        for (Path p : new Path[]{animated, still}) {
            try (var out = Files.newOutputStream(p); var gif = new org.posegen.frames.GifWriter(out, true)) {
                for (int i = 0; i < (p == animated ? 3 : 1); i++) {
                    gif.write(frame, 10);
                }
            }
        }
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(animated));
        assertTrue(e.getMessage().startsWith(animated.toString()), e.getMessage());
        assertTrue(e.getMessage().contains("holds 3 pictures (an animated GIF"), e.getMessage());
        BufferedImage img = PictureIO.read(still);
        assertEquals(8, img.getWidth());
        assertEquals(0xFFFF0000, img.getRGB(2, 3));
        assertEquals(0, img.getRGB(0, 0) >>> 24, "the GIF's transparent colour stays transparent");
    }

    /** Grey PNGs (8 and 16 bits, with and without alpha) keep their grey values: 38 stays 38, not brightened by a linear grey. */
    @Test
    void greyPicturesKeepTheirValues() throws IOException {
        java.awt.color.ColorSpace grey = java.awt.color.ColorSpace.getInstance(java.awt.color.ColorSpace.CS_GRAY);
        for (int bits : new int[]{8, 16}) {
            for (boolean alpha : new boolean[]{false, true}) {
                int type = bits == 8 ? java.awt.image.DataBuffer.TYPE_BYTE : java.awt.image.DataBuffer.TYPE_USHORT;
                var cm = new java.awt.image.ComponentColorModel(grey, alpha ? new int[]{bits, bits} : new int[]{bits}, alpha, false,
                        alpha ? java.awt.Transparency.TRANSLUCENT : java.awt.Transparency.OPAQUE, type);
                var raster = cm.createCompatibleWritableRaster(4, 3);
                int max = (1 << bits) - 1;
                raster.setSample(1, 1, 0, 38 * max / 255);
                if (alpha) {
                    for (int y = 0; y < 3; y++) {
                        for (int x = 0; x < 4; x++) {
                            raster.setSample(x, y, 1, x == 0 ? 0 : max);
                        }
                    }
                }
                Path f = dir.resolve("grey" + bits + (alpha ? "a" : "") + ".png");
                ImageIO.write(new BufferedImage(cm, raster, false, null), "png", f.toFile());
                BufferedImage img = PictureIO.read(f);
                String what = bits + " bits" + (alpha ? " with alpha" : "");
                assertEquals(0xFF262626, img.getRGB(1, 1), what);
                assertEquals(alpha ? 0 : 0xFF, img.getRGB(0, 0) >>> 24, what);
            }
        }
    }

    /** A CMYK JPEG (ImageMagick's) is refused for what it is instead of read with washed-out colours. */
    @Test
    void aCmykPictureIsRefusedNamingItsColours() {
        Path f = Path.of("src/test/resources/pictures/cmyk.jpg");
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().contains("is a CMYK picture"), e.getMessage());
    }

    @Test
    void truncatedPngIsRefused() throws IOException {
        BufferedImage img = new BufferedImage(64, 64, BufferedImage.TYPE_INT_ARGB);
        for (int i = 0; i < 64; i++) {
            img.setRGB(i, i, 0xFF123456 + i);
        }
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        ImageIO.write(img, "png", bo);
        byte[] all = bo.toByteArray();
        Path f = dir.resolve("cut.png");
        Files.write(f, Arrays.copyOf(all, all.length / 2));
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().contains("corrupt"), e.getMessage());
    }

    /** A 1x1 PNG whose header (with a right checksum) claims {@code w x h} pixels; no pixel data behind it. */
    private static byte[] pngClaiming(int w, int h) throws IOException {
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        ImageIO.write(new BufferedImage(1, 1, BufferedImage.TYPE_INT_ARGB), "png", bo);
        byte[] png = bo.toByteArray();
        java.nio.ByteBuffer.wrap(png, 16, 8).putInt(w).putInt(h);
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(png, 12, 17); // "IHDR" and its 13 bytes
        java.nio.ByteBuffer.wrap(png, 29, 4).putInt((int) crc.getValue());
        return png;
    }

    @Test
    void aPictureWithinTheSideLimitButOverThePixelLimitSaysHowManyMegapixelsItHas() throws IOException {
        Path f = Files.write(dir.resolve("wide.png"), pngClaiming(PictureIO.MAX_SIDE, PictureIO.MAX_SIDE));
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        long mp = (long) PictureIO.MAX_SIDE * PictureIO.MAX_SIDE >> 20;
        assertTrue(e.getMessage().contains(PictureIO.MAX_SIDE + "x" + PictureIO.MAX_SIDE + " pixels, " + mp + " megapixels (at most"),
                e.getMessage());
    }

    @Test
    void hugePictureIsRefusedFromItsHeader() throws IOException {
        // a valid PNG header claiming 20000 x 20000 pixels, with no pixel data behind it
        ByteArrayOutputStream bo = new ByteArrayOutputStream();
        ImageIO.write(new BufferedImage(1, 1, BufferedImage.TYPE_INT_ARGB), "png", bo);
        byte[] png = bo.toByteArray();
        // IHDR width/height live at bytes 16..23; the CRC is not checked before the size is read
        java.nio.ByteBuffer.wrap(png, 16, 8).putInt(20000).putInt(20000);
        Path f = dir.resolve("huge.png");
        Files.write(f, png);
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().contains("too large") || e.getMessage().contains("corrupt"), e.getMessage());
    }

    @Test
    void aLongThinStripIsRefusedForItsSideNotItsFewPixels() throws IOException {
        Path f = Files.write(dir.resolve("strip.png"), pngClaiming(2, 40000));
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().contains("2x40000 pixels, 40000 on its longer side (at most " + PictureIO.MAX_SIDE + " per side"),
                e.getMessage());
    }

    @Test
    void missingFolderForOutputIsNamedAndNothingIsWritten() {
        Path f = dir.resolve("no/such/dir/x.png");
        InputException e = assertThrows(InputException.class,
                () -> AtomicFiles.writePng(f, new BufferedImage(1, 1, BufferedImage.TYPE_INT_ARGB)));
        assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
        assertFalse(Files.exists(f));
    }

    @Test
    void failedWriteLeavesTheOldFileAndNoTemporary() throws IOException {
        Path f = dir.resolve("keep.txt");
        Files.writeString(f, "old");
        assertThrows(InputException.class, () -> AtomicFiles.write(f, out -> {
            out.write("half".getBytes());
            throw new IOException("disk full");
        }));
        assertEquals("old", Files.readString(f));
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "no temporary file left behind");
        }
    }
}
