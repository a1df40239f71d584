package org.posegen.io;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

import javax.imageio.ImageIO;

/**
 * Writes files safely: to a temporary file in the target's folder, then moved into place, so a
 * failure never leaves a half-written or lost file.
 */
public final class AtomicFiles {
    private AtomicFiles() {
    }

    /** Something that writes a file's content to a stream. */
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Permissions of a new file: read for everyone, write for the owner (what a plain create gives under umask 022). */
    private static final Set<PosixFilePermission> NEW_FILE = PosixFilePermissions.fromString("rw-r--r--");

    /**
     * Writes {@code content} to {@code target} atomically. A target that is a symbolic link is written
     * through (the file it points to is replaced, the link kept); an existing file keeps its permissions.
     */
    public static void write(Path target, Content content) {
        Path abs = target.toAbsolutePath();
        if (Files.isSymbolicLink(abs)) {
            try {
                abs = abs.toRealPath();
            } catch (IOException e) {
                throw new InputException(target, "cannot write: the link points nowhere (" + e.getMessage() + ")", e);
            }
        }
        if (Files.exists(abs) && !Files.isRegularFile(abs) && !Files.isDirectory(abs)) {
            throw new InputException(target, "cannot write: not a regular file");
        }
        Path dir = abs.getParent();
        if (Files.isDirectory(abs)) {
            throw new InputException(target, "cannot write: it is a folder");
        }
        if (dir == null || !Files.isDirectory(dir)) {
            throw new InputException(target, "cannot write: folder " + dir + " does not exist");
        }
        Path tmp = null;
        try {
            tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
            try (OutputStream out = Files.newOutputStream(tmp)) {
                content.writeTo(out);
            }
            setPermissions(tmp, abs);
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            tmp = null;
        } catch (AccessDeniedException e) {
            throw new InputException(target, "cannot write: permission denied", e);
        } catch (IOException e) {
            String why = e.getMessage() == null || (tmp != null && e.getMessage().contains(tmp.getFileName().toString()))
                    ? e.getClass().getSimpleName() : e.getMessage();
            throw new InputException(target, "cannot write (" + why + ")", e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the temporary file is hidden and harmless
                }
            }
        }
    }

    /** Gives the temporary file the target's permissions, or those of a new file. */
    private static void setPermissions(Path tmp, Path target) throws IOException {
        if (!Files.getFileStore(tmp).supportsFileAttributeView("posix")) {
            return;
        }
        Files.setPosixFilePermissions(tmp, Files.exists(target) ? Files.getPosixFilePermissions(target) : NEW_FILE);
    }

    /** Writes bytes atomically. */
    public static void write(Path target, byte[] bytes) {
        write(target, out -> out.write(bytes));
    }

    /** Writes a PNG (alpha kept) atomically. */
    public static void writePng(Path target, BufferedImage image) {
        write(target, out -> {
            if (!ImageIO.write(image, "png", out)) {
                throw new IOException("no PNG writer available");
            }
        });
    }

    /** Checks up front that a folder exists (creating it if asked) and is writable. */
    public static void requireWritableFolder(Path dir, boolean create) {
        try {
            if (create && !Files.exists(dir)) {
                Files.createDirectories(dir);
            }
        } catch (IOException e) {
            throw new InputException(dir, "cannot create the folder (" + e.getMessage() + ")", e);
        }
        if (!Files.isDirectory(dir)) {
            throw new InputException(dir, "is not a folder");
        }
        if (!Files.isWritable(dir)) {
            throw new InputException(dir, "the folder is not writable");
        }
    }
}
