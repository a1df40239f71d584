package org.posegen.io;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A numbered sequence of frames ({@code PREFIX_0001.png ..}) written so that the folder always holds
 * exactly one complete run: the frames go into a hidden temporary folder inside the output folder;
 * only when all are written is that folder marked committed (one rename), the previous run's
 * {@code PREFIX_*} frames that the new run does not replace removed, and the new frames renamed into
 * place. A run that fails or is interrupted before the mark leaves the previous run untouched; one
 * killed during the moves is finished by the next Posegen run writing there ({@link TempFiles#sweep}).
 * <pre>
 * FrameSequence seq = FrameSequence.begin(OutputTarget.folder(out, inputs), "frame", frames, "png");
 * try { for (k...) seq.writePng(k, image); seq.commit(); } finally { seq.close(); }
 * </pre>
 */
public final class FrameSequence implements AutoCloseable {
    private static final String MANIFEST = "sequence.txt";

    private final Path folder;
    private final String prefix;
    private final int count;
    private final int digits;
    private final String extension;
    private Path tmp;
    private boolean committed;

    private FrameSequence(Path folder, String prefix, int count, String extension, Path tmp) {
        this.folder = folder;
        this.prefix = prefix;
        this.count = count;
        this.digits = digits(count);
        this.extension = extension;
        this.tmp = tmp;
    }

    /** Starts a sequence of {@code count} frames in {@code folder} (checked with {@link OutputTarget#folder} first). */
    public static FrameSequence begin(Path folder, String prefix, int count, String extension) {
        if (count < 1) {
            throw new IllegalArgumentException("a sequence needs at least one frame");
        }
        Path abs = folder.toAbsolutePath();
        Path tmp = TempFiles.reserve(abs, "frames");
        try {
            Files.createDirectory(tmp);
            Files.writeString(tmp.resolve(MANIFEST), prefix + "\n" + count + "\n" + extension + "\n", StandardCharsets.UTF_8);
        } catch (IOException e) {
            TempFiles.delete(tmp);
            throw new InputException(folder, "cannot write the frames (" + IoReasons.of(e) + ")", e);
        }
        return new FrameSequence(abs, prefix, count, extension, tmp);
    }

    /** The digits of a frame number: at least 4, more for longer sequences. */
    public static int digits(int count) {
        return Math.max(4, String.valueOf(count).length());
    }

    /** The file name of frame {@code k} (1-based). */
    public String name(int k) {
        return name(prefix, k, digits, extension);
    }

    private static String name(String prefix, int k, int digits, String extension) {
        return String.format(Locale.ROOT, "%s_%0" + digits + "d.%s", prefix, k, extension);
    }

    /** Where frame {@code k} will be once committed (for messages). */
    public Path target(int k) {
        return folder.resolve(name(k));
    }

    /** Writes frame {@code k} (1-based) with {@code content}. */
    public void write(int k, AtomicFiles.Content content) {
        if (k < 1 || k > count) {
            throw new IllegalArgumentException("frame " + k + " of " + count);
        }
        try (OutputStream out = Files.newOutputStream(tmp.resolve(name(k)))) {
            content.writeTo(out);
        } catch (IOException e) {
            throw new InputException(target(k), "cannot write (" + IoReasons.of(e) + ")", e);
        }
    }

    /** Writes frame {@code k} as a PNG. */
    public void writePng(int k, BufferedImage image) {
        write(k, out -> AtomicFiles.writePngTo(image, out));
    }

    /** Puts the complete sequence in place of the previous one. */
    public void commit() {
        for (int k = 1; k <= count; k++) {
            if (!Files.isRegularFile(tmp.resolve(name(k)))) {
                throw new IllegalStateException("frame " + k + " was not written");
            }
        }
        Path mark = Path.of(tmp.toString().replaceAll("\\.frames$", ".commit"));
        try {
            TempFiles.track(mark);
            Files.move(tmp, mark, StandardCopyOption.ATOMIC_MOVE);
            TempFiles.release(tmp);
            tmp = mark;
            finishCommit(mark);
            committed = true;
        } catch (IOException | RuntimeException e) {
            throw new InputException(folder, "cannot move the frames into place (" + (e instanceof IOException io
                    ? IoReasons.of(io) : e.getMessage()) + ")", e);
        } finally {
            TempFiles.release(mark);
        }
    }

    /** Discards an uncommitted sequence, leaving the previous run as it was. */
    @Override
    public void close() {
        if (!committed && tmp != null && !tmp.getFileName().toString().endsWith(".commit")) {
            TempFiles.delete(tmp);
        }
    }

    /**
     * Finishes a committed sequence's move into its folder: removes the folder's frames of the same
     * prefix that the new run does not have, moves the new ones in, and removes the mark. Safe to
     * repeat after an interruption at any point.
     */
    static void finishCommit(Path mark) {
        Path folder = mark.toAbsolutePath().getParent();
        List<String> manifest;
        try {
            manifest = Files.readAllLines(mark.resolve(MANIFEST), StandardCharsets.UTF_8);
        } catch (IOException e) {
            TempFiles.delete(mark); // nothing left to move, or unreadable: nothing we can finish
            return;
        }
        if (manifest.size() < 3) {
            TempFiles.delete(mark);
            return;
        }
        String prefix = manifest.get(0);
        int count = Integer.parseInt(manifest.get(1).trim());
        String ext = manifest.get(2);
        int digits = digits(count);
        Pattern frame = framePattern(prefix, ext);
        try {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(folder)) {
                for (Path p : ds) {
                    Matcher m = frame.matcher(p.getFileName().toString());
                    if (m.matches() && !isNewName(p.getFileName().toString(), m.group(1), prefix, count, digits, ext)) {
                        Files.deleteIfExists(p);
                    }
                }
            }
            for (int k = 1; k <= count; k++) {
                Path src = mark.resolve(name(prefix, k, digits, ext));
                if (Files.exists(src)) {
                    AtomicFiles.moveIntoPlace(src, folder.resolve(src.getFileName()));
                }
            }
            TempFiles.deleteTree(mark);
            TempFiles.release(mark);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    /** Any frame of this prefix and extension, {@code PREFIX_<digits>.EXT}, the number as group 1: what a run replaces. */
    static Pattern framePattern(String prefix, String extension) {
        return Pattern.compile(Pattern.quote(prefix) + "_(\\d+)\\." + Pattern.quote(extension));
    }

    private static boolean isNewName(String name, String number, String prefix, int count, int digits, String ext) {
        if (number.length() > 9) {
            return false;
        }
        int k = Integer.parseInt(number);
        return k >= 1 && k <= count && name.equals(name(prefix, k, digits, ext));
    }
}
