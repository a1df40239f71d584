package org.posegen.editor;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;

/**
 * Where file dialogs start, by kind of file: the folder last used for that kind in this session,
 * else the project's folder, else the picture's folder, else the user's home folder. A dialog that
 * saves never starts in one of the installation's own folders (its {@code assets/} and
 * {@code poses/}, which hold the default character and may be read-only or shared): a candidate
 * there is passed over. Not thread-safe; the editor uses it on the event thread.
 */
public final class RecentFolders {
    /** Kinds of files that remember their folder separately. */
    public enum Kind {
        /** Pictures imported. */
        PICTURE,
        /** Projects opened and saved. */
        PROJECT,
        /** Rigs loaded and saved. */
        RIG,
        /** PNG, animation and engine exports (they share one folder). */
        EXPORT,
        /** Clips opened and saved. */
        CLIP
    }

    /** What the dialog does: saving skips the installation's folders. */
    public enum Purpose { OPEN, SAVE }

    private final Path home;
    private final List<Path> installation;
    private final Map<Kind, Path> last = new EnumMap<>(Kind.class);

    /**
     * @param home         the fallback folder (the user's home)
     * @param installation folders no save dialog starts in (with everything below them)
     */
    public RecentFolders(Path home, List<Path> installation) {
        this.home = home.toAbsolutePath().normalize();
        this.installation = new ArrayList<>();
        for (Path p : installation) {
            this.installation.add(real(p));
        }
    }

    /** With the user's home folder as the fallback and Posegen's assets and stored poses protected. */
    public static RecentFolders forUser() {
        Path dir = org.posegen.io.Home.dir();
        return new RecentFolders(Path.of(System.getProperty("user.home")), List.of(dir.resolve("assets"), dir.resolve("poses")));
    }

    /**
     * Remembers where a file of this kind was read or written: its folder, or {@code fileOrFolder}
     * itself when it is a folder (an animation's frames folder, which need not exist yet, is passed
     * to {@link #usedFolder}).
     */
    public void used(Kind kind, Path fileOrFolder) {
        if (fileOrFolder == null) {
            return;
        }
        Path p = fileOrFolder.toAbsolutePath();
        Path dir = Files.isDirectory(p) ? p : p.getParent();
        if (dir != null) {
            last.put(kind, dir);
        }
    }

    /** Remembers a folder that was used as such (written into, e.g. frames of an animation). */
    public void usedFolder(Kind kind, Path folder) {
        if (folder != null) {
            last.put(kind, folder.toAbsolutePath());
        }
    }

    /** The folder last used for this kind in this session, or null. */
    public Path last(Kind kind) {
        return last.get(kind);
    }

    /**
     * Where a dialog for this kind starts: the folder last used for it, else the project's folder,
     * else the picture's folder, else the home folder; for {@link Purpose#SAVE} the first of these
     * that is not in the installation's folders.
     *
     * @param projectFile the project file, or null (not saved yet)
     * @param picture     the document's picture file, or null
     */
    public Path folderFor(Kind kind, Purpose purpose, Path projectFile, Path picture) {
        Path[] candidates = {last.get(kind), parent(projectFile), parent(picture)};
        for (Path c : candidates) {
            if (c != null && (purpose == Purpose.OPEN || !installed(c))) {
                return c;
            }
        }
        return home;
    }

    /** True if {@code folder} is one of the installation's folders or inside one. */
    public boolean installed(Path folder) {
        Path p = real(folder);
        for (Path i : installation) {
            if (p.startsWith(i)) {
                return true;
            }
        }
        return false;
    }

    /** The folder with links resolved where it exists (an installation reached through a link is still protected). */
    private static Path real(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        try {
            return abs.toRealPath();
        } catch (java.io.IOException e) {
            return abs;
        }
    }

    private static Path parent(Path file) {
        return file == null ? null : file.toAbsolutePath().normalize().getParent();
    }

    /** The fallback folder. */
    public Path home() {
        return home;
    }
}
