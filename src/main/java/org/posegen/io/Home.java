package org.posegen.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Where Posegen's own files are: the installation folder holding {@code assets/} and {@code poses/}
 * (system property {@code posegen.home}, which the launcher sets, else the working folder), and the
 * user's own pose folder ({@code ~/.posegen/poses}, or the property {@code posegen.userPoses}).
 */
public final class Home {
    private Home() {
    }

    public static Path dir() {
        String p = System.getProperty("posegen.home");
        return p != null && !p.isBlank() ? Path.of(p) : Path.of("").toAbsolutePath();
    }

    /** The default character picture. */
    public static Path defaultPicture() {
        return dir().resolve("assets/character.png");
    }

    /** The default character's fitted rig. */
    public static Path defaultRig() {
        return dir().resolve("assets/character.rig.json");
    }

    /** The stored poses shipped with Posegen. */
    public static Path storedPoses() {
        return dir().resolve("poses");
    }

    /** The user's own pose folder (it may not exist yet). */
    public static Path userPoses() {
        String p = System.getProperty("posegen.userPoses");
        return p != null && !p.isBlank() ? Path.of(p) : Path.of(System.getProperty("user.home"), ".posegen", "poses");
    }

    /** Folders a pose NAME is looked up in, in order: the working folder's poses/, the shipped ones, the user's. */
    public static List<Path> poseFolders() {
        return lookupFolders(Path.of("poses"), storedPoses(), userPoses());
    }

    /** The user's own clip folder ({@code ~/.posegen/clips}, or the property {@code posegen.userClips}; it may not exist). */
    public static Path userClips() {
        String p = System.getProperty("posegen.userClips");
        return p != null && !p.isBlank() ? Path.of(p) : Path.of(System.getProperty("user.home"), ".posegen", "clips");
    }

    /** Folders a clip NAME is looked up in, in order: the working folder's poses/clips, the shipped ones, the user's. */
    public static List<Path> clipFolders() {
        return lookupFolders(Path.of("poses", "clips"), storedPoses().resolve("clips"), userClips());
    }

    /** The working folder's {@code local} when it exists, the shipped folder (once), the user's folder. */
    private static List<Path> lookupFolders(Path local, Path shipped, Path user) {
        List<Path> r = new ArrayList<>();
        Path here = local.toAbsolutePath();
        if (Files.isDirectory(here)) {
            r.add(here);
        }
        if (!r.contains(shipped.toAbsolutePath())) {
            r.add(shipped.toAbsolutePath());
        }
        r.add(user);
        return r;
    }
}
