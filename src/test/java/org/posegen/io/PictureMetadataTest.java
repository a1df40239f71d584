package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.CRC32;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** What a picture file says beside its pixels: the EXIF orientation, applied; PNG checksums, checked. */
class PictureMetadataTest {
    @TempDir
    Path dir;

    /** 40x20 stored: red left half, blue right half, a green block at the stored top-left corner. */
    private static BufferedImage stored() {
        BufferedImage img = new BufferedImage(40, 20, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 20; y++) {
            for (int x = 0; x < 40; x++) {
                img.setRGB(x, y, x < 8 && y < 8 ? 0x00FF00 : x < 20 ? 0xFF0000 : 0x0000FF);
            }
        }
        return img;
    }

    /** The TIFF structure of an EXIF block holding only the orientation (big-endian). */
    private static byte[] tiffWithOrientation(int orientation) {
        ByteBuffer b = ByteBuffer.allocate(26);
        b.put("MM".getBytes(StandardCharsets.US_ASCII)).putShort((short) 42).putInt(8); // header, IFD0 at 8
        b.putShort((short) 1); // one entry
        b.putShort((short) 0x0112).putShort((short) 3).putInt(1).putShort((short) orientation).putShort((short) 0);
        b.putInt(0); // no next IFD
        return b.array();
    }

    private static byte[] jpegWithOrientation(int orientation) throws IOException {
        ByteArrayOutputStream jpeg = new ByteArrayOutputStream();
        ImageIO.write(stored(), "jpg", jpeg);
        byte[] plain = jpeg.toByteArray();
        byte[] tiff = tiffWithOrientation(orientation);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(plain, 0, 2); // SOI
        int len = 2 + 6 + tiff.length;
        out.write(new byte[]{(byte) 0xFF, (byte) 0xE1, (byte) (len >> 8), (byte) len});
        out.write("Exif\0\0".getBytes(StandardCharsets.US_ASCII));
        out.write(tiff);
        out.write(plain, 2, plain.length - 2);
        return out.toByteArray();
    }

    private static byte[] png(BufferedImage img) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }

    /** {@code png} with a chunk inserted after IHDR (which ends at byte 33). */
    private static byte[] withChunk(byte[] png, String type, byte[] data) {
        ByteBuffer b = ByteBuffer.allocate(png.length + 12 + data.length);
        b.put(png, 0, 33);
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(data);
        b.putInt(data.length).put(t).put(data).putInt((int) crc.getValue());
        b.put(png, 33, png.length - 33);
        return b.array();
    }

    /** The colour class of a pixel: 'g'reen, 'r'ed or 'b'lue (the JPEG's colours are near, not exact). */
    private static char colour(BufferedImage img, int x, int y) {
        int c = img.getRGB(x, y), r = c >> 16 & 255, g = c >> 8 & 255, bl = c & 255;
        return g > 128 && r < 128 ? 'g' : r > 128 ? 'r' : bl > 128 ? 'b' : '?';
    }

    @Test
    void aJpegStoredSidewaysIsReadUprightAsViewersShowIt() throws IOException {
        // orientation 6: shown turned a quarter clockwise: 20 wide, 40 high, the stored left (red) on top,
        // the stored top-left corner (green) at the top right
        Path f = dir.resolve("sideways.jpg");
        Files.write(f, jpegWithOrientation(6));
        BufferedImage img = PictureIO.read(f);
        assertEquals(20, img.getWidth());
        assertEquals(40, img.getHeight());
        assertEquals('g', colour(img, 17, 2));
        assertEquals('r', colour(img, 2, 2));
        assertEquals('r', colour(img, 10, 15));
        assertEquals('b', colour(img, 10, 30));
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3, 4, 5, 6, 7, 8})
    void everyOrientationPutsTheStoredCornerWhereTheStandardSays(int orientation) throws IOException {
        Path f = dir.resolve("o" + orientation + ".png");
        Files.write(f, withChunk(png(stored()), "eXIf", tiffWithOrientation(orientation)));
        BufferedImage img = PictureIO.read(f);
        boolean swapped = orientation >= 5;
        assertEquals(swapped ? 20 : 40, img.getWidth());
        assertEquals(swapped ? 40 : 20, img.getHeight());
        int w = img.getWidth() - 1, h = img.getHeight() - 1;
        // where the stored top-left (green) corner is shown, by EXIF's definition of each value
        int[][] corner = {null, {0, 0}, {w, 0}, {w, h}, {0, h}, {0, 0}, {w, 0}, {w, h}, {0, h}};
        assertEquals('g', colour(img, corner[orientation][0], corner[orientation][1]), "orientation " + orientation);
        // the stored top row (green, then red, then blue) runs along the shown top row or the shown column
        int[] far = swapped ? new int[]{corner[orientation][0], h - corner[orientation][1]}
                : new int[]{w - corner[orientation][0], corner[orientation][1]};
        assertEquals('b', colour(img, far[0], far[1]), "orientation " + orientation);
    }

    @Test
    void aPngWithAWrongChecksumOnItsPixelsIsRefusedNamingTheChunk() throws IOException {
        byte[] png = png(stored());
        int idat = indexOf(png, "IDAT");
        int length = ByteBuffer.wrap(png, idat - 4, 4).getInt();
        png[idat + 4 + length] ^= 0x55; // the CRC's first byte
        Path f = dir.resolve("damaged.png");
        Files.write(f, png);
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(f));
        assertTrue(e.getMessage().startsWith(f.toString()) && e.getMessage().contains("checksum (CRC) of its IDAT chunk at byte "
                + (idat - 4)), e.getMessage());
    }

    @Test
    void aWrongChecksumOnATextChunkIsIgnoredAsOtherReadersDo() throws IOException {
        byte[] png = withChunk(png(stored()), "tEXt", "Comment\0hello".getBytes(StandardCharsets.ISO_8859_1));
        png[33 + 12 + 13 - 1] ^= 0x55; // the tEXt chunk's CRC
        Path f = dir.resolve("text.png");
        Files.write(f, png);
        BufferedImage img = PictureIO.read(f);
        assertEquals(0xFF00FF00, img.getRGB(0, 0));
        assertEquals(0xFF0000FF, img.getRGB(39, 19));
    }

    @Test
    void aWrongChecksumOnTheTransparencyIsRefusedAndOnTheExifBlockIgnored() throws IOException {
        byte[] trns = withChunk(png(stored()), "tRNS", new byte[]{0, 0, 0, 0, 0, 0}); // an RGB PNG's transparent colour
        trns[33 + 8 + 6] ^= 0x55;
        Path bad = dir.resolve("trns.png");
        Files.write(bad, trns);
        InputException e = assertThrows(InputException.class, () -> PictureIO.read(bad));
        assertTrue(e.getMessage().contains("checksum (CRC) of its tRNS chunk at byte 33"), e.getMessage());
        // an eXIf block that fails its checksum is not believed (as libpng drops it): the picture stays as stored
        byte[] exif = withChunk(png(stored()), "eXIf", tiffWithOrientation(6));
        exif[33 + 8 + 26] ^= 0x55;
        Path f = dir.resolve("exifcrc.png");
        Files.write(f, exif);
        BufferedImage img = PictureIO.read(f);
        assertEquals(40, img.getWidth());
        assertEquals(0xFF00FF00, img.getRGB(0, 0));
    }

    @Test
    void aHugeTextChunkIsSkippedUnread() throws IOException {
        // 37 x 23 pixels after a 256 MB text chunk (a sparse file): read as if the chunk were not there
        byte[] plain = png(stored());
        Path f = dir.resolve("bigtext.png");
        long length = 256L << 20;
        try (var ch = java.nio.channels.FileChannel.open(f, java.nio.file.StandardOpenOption.CREATE_NEW,
                java.nio.file.StandardOpenOption.WRITE)) {
            ch.write(ByteBuffer.wrap(plain, 0, 33));
            ch.write(ByteBuffer.allocate(8).putInt((int) length).put("tEXt".getBytes(StandardCharsets.US_ASCII)).flip());
            ch.position(33 + 8 + length);
            ch.write(ByteBuffer.allocate(4).putInt(0x12345678).flip()); // not its CRC: not read anyway
            ch.write(ByteBuffer.wrap(plain, 33, plain.length - 33));
        }
        BufferedImage img = PictureIO.read(f);
        assertEquals(40, img.getWidth());
        assertEquals(0xFF0000FF, img.getRGB(39, 19));
    }

    private static int indexOf(byte[] data, String s) {
        byte[] t = s.getBytes(StandardCharsets.US_ASCII);
        outer:
        for (int i = 0; i + t.length <= data.length; i++) {
            for (int k = 0; k < t.length; k++) {
                if (data[i + k] != t[k]) {
                    continue outer;
                }
            }
            return i;
        }
        throw new AssertionError(s + " not found");
    }
}
