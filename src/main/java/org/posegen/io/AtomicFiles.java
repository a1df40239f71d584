package org.posegen.io;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.nio.file.attribute.UserPrincipal;
import java.util.Set;

import javax.imageio.ImageIO;

/**
 * Writes files safely: to a short hidden temporary file in the target's folder ({@link TempFiles}),
 * then renamed into place, so a failure or a kill never leaves a half-written or lost file, and
 * the temporary file is removed on exit or by the next run. The target is checked first
 * ({@link OutputTarget}): no pipes, devices, folders or write-protected files are replaced.
 */
public final class AtomicFiles {
    static {
        ImageIO.setUseCache(false); // no imageio*.tmp cache files in /tmp that a kill would leave behind
    }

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
     * through (the file it points to is replaced, the link kept); an existing file keeps its permissions
     * (and its owner, where the user may set it).
     */
    public static void write(Path target, Content content) {
        Path abs = checkedTarget(target);
        Path tmp = writeTemporary(target, abs, content);
        try {
            moveIntoPlace(tmp, abs);
            TempFiles.release(tmp);
        } catch (IOException e) {
            throw new InputException(target, "cannot write (" + IoReasons.of(e) + ")", e);
        } finally {
            if (Files.exists(tmp, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                TempFiles.delete(tmp);
            }
            TempFiles.release(tmp);
        }
    }

    /**
     * The file a write of {@code target} replaces, checked: a symbolic link's own target, not a pipe,
     * device, folder or write-protected file, in a writable folder.
     */
    static Path checkedTarget(Path target) {
        Names.requireUsable(target, "output");
        Path abs = target.toAbsolutePath();
        if (Files.isSymbolicLink(abs)) {
            try {
                abs = abs.toRealPath();
            } catch (IOException e) {
                throw new InputException(target, "cannot write: the link points nowhere (" + IoReasons.of(e) + ")", e);
            }
        }
        OutputTarget.requireReplaceable(abs);
        OutputTarget.requireFolder(abs.getParent(), target);
        return abs;
    }

    /**
     * Writes {@code content} to a fresh temporary file beside {@code abs} with the permissions
     * {@code abs} has (or a new file's) and returns it; nothing is left when it fails.
     */
    static Path writeTemporary(Path target, Path abs, Content content) {
        Path tmp = TempFiles.reserve(abs.getParent(), "tmp");
        boolean done = false;
        try {
            try (OutputStream out = Files.newOutputStream(tmp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE)) {
                content.writeTo(out);
            }
            copyOwnerAndPermissions(tmp, abs);
            done = true;
            return tmp;
        } catch (IOException e) {
            throw new InputException(target, "cannot write (" + IoReasons.of(e) + ")", e);
        } finally {
            if (!done) {
                TempFiles.delete(tmp);
            }
        }
    }

    /** Renames a temporary file over its target (atomically where the file system can). */
    static void moveIntoPlace(Path tmp, Path abs) throws IOException {
        try {
            Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
        }
    }

    /** Gives the temporary file the target's permissions and owner, or those of a new file. */
    private static void copyOwnerAndPermissions(Path tmp, Path target) throws IOException {
        if (!Files.getFileStore(tmp).supportsFileAttributeView("posix")) {
            return;
        }
        boolean exists = Files.exists(target);
        Files.setPosixFilePermissions(tmp, exists ? Files.getPosixFilePermissions(target) : NEW_FILE);
        if (exists) {
            try {
                UserPrincipal owner = Files.getOwner(target);
                if (!owner.equals(Files.getOwner(tmp))) {
                    Files.setOwner(tmp, owner); // only root may; others write files they own anyway
                }
            } catch (IOException | UnsupportedOperationException ignored) {
                // keep our own ownership
            }
        }
    }

    /** Writes bytes atomically. */
    public static void write(Path target, byte[] bytes) {
        write(target, out -> out.write(bytes));
    }

    /** Writes a PNG (alpha kept) atomically. */
    public static void writePng(Path target, BufferedImage image) {
        write(target, out -> writePngTo(image, out));
    }

    /** Encodes a PNG to a stream. */
    static void writePngTo(BufferedImage image, OutputStream out) throws IOException {
        if (!ImageIO.write(image, "png", out)) {
            throw new IOException("no PNG writer available");
        }
    }

    /**
     * Checks up front that a folder exists (creating it if asked) and is writable.
     *
     * @deprecated use {@link OutputTarget#folder}, which also refuses inputs and sweeps stale temporary files
     */
    @Deprecated
    public static void requireWritableFolder(Path dir, boolean create) {
        if (!create && !Files.exists(dir)) {
            throw new InputException(dir, "is not a folder (it does not exist)");
        }
        OutputTarget.folder(dir);
    }
}
