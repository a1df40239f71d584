package org.posegen.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Set;

/**
 * The one check every output goes through BEFORE any work is done: the name ends in what is
 * written, it is not (the same file as) any input, its folder exists and is writable, and an
 * existing file there is a regular file the user may replace. Every command calls
 * {@link #file} or {@link #folder} first; {@link AtomicFiles} repeats the file-level part when it
 * writes, so the editor's saves get it too.
 */
public final class OutputTarget {
    private OutputTarget() {
    }

    /**
     * Checks an output file and returns it.
     *
     * @param extension what the name must end with, case-insensitive (".png", ".csv", ".gif", ".rig.json", ...);
     *                  null for any name
     * @param inputs    the files the command reads (nulls ignored); the output may not be any of them
     * @throws InputException naming the output and the problem
     */
    public static Path file(Path out, String extension, Path... inputs) {
        Names.requireUsable(out, "output");
        String name = out.getFileName() == null ? "" : out.getFileName().toString();
        if (extension != null && !name.toLowerCase(Locale.ROOT).endsWith(extension.toLowerCase(Locale.ROOT))) {
            throw new InputException(out, "the output name must end in " + extension + " (" + describe(extension)
                    + " is written)");
        }
        if (extension != null && name.length() == extension.length()) {
            throw new InputException(out, "the output name is only the extension " + extension);
        }
        notAnInput(out, inputs);
        if (Files.isDirectory(out)) {
            throw new InputException(out, "is a folder; give a file name" + (extension == null ? "" : " ending in " + extension));
        }
        requireFolder(out.toAbsolutePath().getParent(), out);
        requireReplaceable(out);
        return out;
    }

    /**
     * Checks an output folder (created when missing) and returns it; stale temporary files of
     * killed runs in it are removed.
     */
    public static Path folder(Path dir, Path... inputs) {
        Names.requireUsable(dir, "output folder");
        notAnInput(dir, inputs);
        Path abs = dir.toAbsolutePath();
        if (!Files.exists(abs)) {
            Path parent = abs.getParent();
            for (Path p = parent; p != null; p = p.getParent()) {
                if (Files.exists(p) && !Files.isDirectory(p)) {
                    throw new InputException(dir, "cannot create the folder: " + p + " is a file, not a folder");
                }
            }
            try {
                Files.createDirectories(abs);
            } catch (IOException e) {
                throw new InputException(dir, "cannot create the folder (" + IoReasons.of(e) + ")", e);
            }
        }
        if (!Files.isDirectory(abs)) {
            throw new InputException(dir, "is not a folder (" + InputFiles.special(abs).replace("not a regular file", "a file")
                    + ")");
        }
        if (!Files.isWritable(abs)) {
            throw new InputException(dir, "the folder is not writable (permission denied)");
        }
        TempFiles.sweep(abs);
        return dir;
    }

    /**
     * Checks a folder for a frame sequence {@code PREFIX_NNNN.EXT} as {@link #folder} does, and also
     * refuses when an input lies in that folder under a name the run would write or replace (any
     * {@code PREFIX_<digits>.EXT}, the frames a new run removes; links and hard links included).
     */
    public static Path frames(Path dir, String prefix, String extension, Path... inputs) {
        Path abs = dir.toAbsolutePath().normalize();
        java.util.regex.Pattern frame = FrameSequence.framePattern(prefix, extension);
        for (Path in : inputs) {
            if (in == null) {
                continue;
            }
            Path inAbs = in.toAbsolutePath().normalize();
            if (inAbs.getParent() != null && inAbs.getParent().equals(abs) && frame.matcher(inAbs.getFileName().toString()).matches()) {
                throw frameClash(dir, in, prefix, extension);
            }
        }
        if (Files.isDirectory(abs)) {
            try (java.nio.file.DirectoryStream<Path> ds = Files.newDirectoryStream(abs)) {
                for (Path p : ds) {
                    if (frame.matcher(p.getFileName().toString()).matches()) {
                        for (Path in : inputs) {
                            if (in != null && Files.exists(in) && Files.isSameFile(p, in)) {
                                throw frameClash(dir, in, prefix, extension);
                            }
                        }
                    }
                }
            } catch (IOException e) {
                throw new InputException(dir, "cannot read the folder (" + IoReasons.of(e) + ")", e);
            }
        }
        return folder(dir, inputs);
    }

    private static InputException frameClash(Path dir, Path in, String prefix, String extension) {
        return new InputException(in, "is also an input and lies in the output folder " + dir + " under a name of the frames"
                + " this run writes or replaces (" + prefix + "_*." + extension + "); give another folder or --prefix");
    }

    /**
     * Refuses an output that is, or resolves to the same file as, one of the inputs; an input that
     * does not exist is reported as missing rather than as a collision.
     */
    public static void notAnInput(Path out, Path... inputs) {
        Path outAbs = out.toAbsolutePath().normalize();
        for (Path in : inputs) {
            if (in == null) {
                continue;
            }
            boolean same = in.toAbsolutePath().normalize().equals(outAbs);
            if (!same && Files.exists(out) && Files.exists(in)) {
                try {
                    same = Files.isSameFile(out, in);
                } catch (IOException ignored) {
                    // cannot tell: the write itself reports any real problem
                }
            }
            if (same && !Files.exists(in, LinkOption.NOFOLLOW_LINKS)) {
                throw new InputException(in, "no such file"); // the missing input is the problem
            }
            if (same) {
                throw new InputException(out, "is also an input (" + in + "); refusing to write over it, "
                        + "give another output name");
            }
        }
    }

    /** Checks that {@code dir}, the folder {@code out} is written into, exists and is writable. */
    static void requireFolder(Path dir, Path out) {
        if (dir == null) {
            throw new InputException(out, "cannot write: no folder to write into");
        }
        if (!Files.isDirectory(dir)) {
            for (Path p = dir; p != null; p = p.getParent()) {
                if (Files.exists(p)) {
                    if (!Files.isDirectory(p)) {
                        throw new InputException(out, "cannot write: " + p + " is a file, not a folder");
                    }
                    break;
                }
            }
            throw new InputException(out, "cannot write: folder " + dir + " does not exist");
        }
        if (!Files.isWritable(dir)) {
            throw new InputException(out, "cannot write: the folder " + dir + " is not writable (permission denied)");
        }
    }

    /**
     * Refuses to replace an existing path that is not a regular file (a pipe, a device, a folder)
     * or that is write-protected: not writable by this user, or with no write permission for anyone.
     */
    static void requireReplaceable(Path out) {
        if (!Files.exists(out, LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        if (Files.isDirectory(out)) {
            throw new InputException(out, "cannot write: it is a folder");
        }
        if (!Files.exists(out)) {
            return; // a dangling link: AtomicFiles reports it
        }
        if (!Files.isRegularFile(out)) {
            throw new InputException(out, "cannot write: it is " + InputFiles.special(out) + ", not a regular file");
        }
        boolean writable = Files.isWritable(out);
        if (writable) {
            try {
                Set<PosixFilePermission> perms = Files.getPosixFilePermissions(out);
                writable = perms.contains(PosixFilePermission.OWNER_WRITE) || perms.contains(PosixFilePermission.GROUP_WRITE)
                        || perms.contains(PosixFilePermission.OTHERS_WRITE);
            } catch (UnsupportedOperationException | IOException ignored) {
                // no POSIX permissions: isWritable decides
            }
        }
        if (!writable) {
            throw new InputException(out, "cannot write: the file is write-protected; refusing to replace it "
                    + "(make it writable or choose another name)");
        }
    }

    /** What an extension's file holds, for messages. */
    private static String describe(String extension) {
        return switch (extension.toLowerCase(Locale.ROOT)) {
            case ".png" -> "a PNG picture";
            case ".csv" -> "CSV text";
            case ".gif" -> "a GIF animation";
            case ".json", ".rig.json" -> "JSON";
            case ".posegen" -> "a Posegen project";
            case ".gltf" -> "glTF JSON";
            case ".glb" -> "binary glTF";
            default -> "a " + extension.substring(extension.lastIndexOf('.') + 1).toUpperCase(Locale.ROOT) + " file";
        };
    }

    /** The list of inputs with nulls dropped, for callers that build it incrementally. */
    public static Path[] inputs(Path... maybe) {
        List<Path> r = new ArrayList<>(Arrays.asList(maybe));
        r.removeIf(Objects::isNull);
        return r.toArray(new Path[0]);
    }
}
