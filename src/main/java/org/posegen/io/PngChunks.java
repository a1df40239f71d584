package org.posegen.io;

import java.io.BufferedInputStream;
import java.io.DataInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.CRC32;

/**
 * One pass over a PNG file's chunks, before its pixels are decoded: checks the checksums Java's PNG
 * reader does not, and picks up the EXIF block. A chunk that makes the pixels (IHDR, PLTE, IDAT, IEND
 * and every other critical chunk, whose type starts with a capital, and tRNS, the transparency) whose
 * CRC is wrong means the file was damaged after it was written, and is refused as libpng refuses it.
 * Other ancillary chunks (text, colour profile) are skipped unread, so a huge one costs no time. The
 * {@code eXIf} chunk is read when it is at most {@value #MAX_EXIF} bytes and its CRC is right (as
 * libpng keeps it); the first one counts. Stops at IEND or at the file's end (a file cut short is left
 * to the reader's own error). Stateless.
 */
final class PngChunks {
    /** The largest eXIf chunk read (EXIF in a JPEG is limited to 64 KB; this allows a thumbnail). */
    static final int MAX_EXIF = 1 << 20;
    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

    private PngChunks() {
    }

    /**
     * Checks the chunks of {@code file} and returns its EXIF block (the eXIf chunk's data, a TIFF
     * structure), or null when it has none usable or is not a PNG.
     *
     * @throws InputException naming the first chunk that makes the pixels whose CRC is wrong, or a
     *                        chunk length that cannot be
     * @throws IOException    when the file cannot be read
     */
    static byte[] check(Path file) throws IOException {
        byte[] exif = null;
        try (DataInputStream in = new DataInputStream(new BufferedInputStream(Files.newInputStream(file), 1 << 16))) {
            byte[] sig = new byte[SIGNATURE.length];
            in.readFully(sig);
            if (!java.util.Arrays.equals(sig, SIGNATURE)) {
                return null; // not a PNG: the reader says what it is
            }
            byte[] buf = new byte[1 << 16];
            CRC32 crc = new CRC32();
            for (long offset = SIGNATURE.length; ; ) {
                long length = in.readInt() & 0xFFFFFFFFL;
                byte[] type = new byte[4];
                in.readFully(type);
                String name = new String(type, StandardCharsets.ISO_8859_1);
                if (length > Integer.MAX_VALUE) {
                    throw new InputException(file, "is a damaged PNG: its " + name + " chunk at byte " + offset
                            + " claims " + length + " bytes, more than a PNG chunk can hold");
                }
                boolean pixels = (type[0] & 0x20) == 0 || name.equals("tRNS");
                boolean wantExif = exif == null && name.equals("eXIf") && length <= MAX_EXIF;
                if (!pixels && !wantExif) {
                    in.skipNBytes(length + 4); // the data and the CRC
                } else {
                    byte[] data = wantExif ? new byte[(int) length] : null;
                    crc.reset();
                    crc.update(type);
                    for (long done = 0; done < length; ) {
                        int n = (int) Math.min(buf.length, length - done);
                        in.readFully(buf, 0, n);
                        crc.update(buf, 0, n);
                        if (data != null) {
                            System.arraycopy(buf, 0, data, (int) done, n);
                        }
                        done += n;
                    }
                    boolean right = (in.readInt() & 0xFFFFFFFFL) == crc.getValue();
                    if (pixels && !right) {
                        throw new InputException(file, "is a damaged PNG: the checksum (CRC) of its " + name + " chunk at byte "
                                + offset + " is wrong, so its pixels cannot be trusted (was the file changed or copied badly?)");
                    }
                    if (data != null && right) {
                        exif = data;
                    }
                }
                if (name.equals("IEND")) {
                    return exif;
                }
                offset += 12 + length;
            }
        } catch (EOFException e) {
            return exif; // cut short: PictureIO's reader says so, or reads what is there
        }
    }
}
