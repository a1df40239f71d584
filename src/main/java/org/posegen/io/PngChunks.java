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
 * Checks a PNG file's chunk checksums, which Java's PNG reader does not: a critical chunk (IHDR,
 * PLTE, IDAT, IEND: its type starts with a capital) whose CRC is wrong means the file was damaged
 * after it was written, and is refused as libpng refuses it. Ancillary chunks (text, colour profile)
 * with a wrong CRC are skipped by the reader anyway. Stops at IEND or at the file's end (a file cut
 * short is left to the reader's own error). Stateless.
 */
final class PngChunks {
    private static final byte[] SIGNATURE = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

    private PngChunks() {
    }

    /**
     * @throws InputException naming the first critical chunk whose CRC is wrong, or a chunk length
     *                        that cannot be
     * @throws IOException    when the file cannot be read
     */
    static void checkCrcs(Path file) throws IOException {
        try (DataInputStream in = new DataInputStream(new BufferedInputStream(Files.newInputStream(file), 1 << 16))) {
            byte[] sig = new byte[SIGNATURE.length];
            in.readFully(sig);
            if (!java.util.Arrays.equals(sig, SIGNATURE)) {
                return; // not a PNG: the reader says what it is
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
                crc.reset();
                crc.update(type);
                for (long left = length; left > 0; ) {
                    int n = in.read(buf, 0, (int) Math.min(buf.length, left));
                    if (n < 0) {
                        return;
                    }
                    crc.update(buf, 0, n);
                    left -= n;
                }
                long stored = in.readInt() & 0xFFFFFFFFL;
                boolean critical = (type[0] & 0x20) == 0;
                if (critical && stored != crc.getValue()) {
                    throw new InputException(file, "is a damaged PNG: the checksum (CRC) of its " + name + " chunk at byte "
                            + offset + " is wrong, so its pixels cannot be trusted (was the file changed or copied badly?)");
                }
                if (name.equals("IEND")) {
                    return;
                }
                offset += 12 + length;
            }
        } catch (EOFException e) {
            // cut short: PictureIO's reader says so, or reads what is there
        }
    }
}
