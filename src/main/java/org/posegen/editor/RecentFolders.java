package org.posegen.editor;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;

/**
 * Where file dialogs start, by kind of file: the folder last used for that kind in this session,
 * else the project's folder once the document has been saved, else the user's home folder. Never
 * the picture's own folder by default, which may be read-only or shared (Posegen's assets).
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
        /** PNG and animation exports (they share one folder). */
        EXPORT,
        /** Clips opened and saved. */
        CLIP
    }

    private final Path home;
    private final Map<Kind, Path> last = new EnumMap<>(Kind.class);

    /** @param home the fallback folder (the user's home) */
    public RecentFolders(Path home) {
        this.home = home.toAbsolutePath();
    }

    /** With the user's home folder as the fallback. */
    public static RecentFolders forUser() {
        return new RecentFolders(Path.of(System.getProperty("user.home")));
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
     * Where a dialog for this kind starts: the folder last used for it, else the project's folder
     * ({@code projectFile} may be null: not saved yet), else the home folder.
     */
    public Path folderFor(Kind kind, Path projectFile) {
        Path p = last.get(kind);
        if (p != null) {
            return p;
        }
        if (projectFile != null && projectFile.toAbsolutePath().getParent() != null) {
            return projectFile.toAbsolutePath().getParent();
        }
        return home;
    }

    /** The fallback folder. */
    public Path home() {
        return home;
    }
}
