package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.posegen.editor.RecentFolders.Kind;
import org.posegen.editor.RecentFolders.Purpose;

/**
 * Where file dialogs start: the kind's last folder, else the project's folder, else the picture's,
 * else home; a save dialog never in the installation's assets or poses.
 */
class RecentFoldersTest {
    @TempDir
    Path dir;

    @Test
    void lastUsedThenProjectThenPictureThenHome() throws Exception {
        Path home = Files.createDirectory(dir.resolve("home"));
        Path projects = Files.createDirectory(dir.resolve("projects"));
        Path pictures = Files.createDirectory(dir.resolve("pictures"));
        Path out = Files.createDirectory(dir.resolve("out"));
        RecentFolders f = new RecentFolders(home, List.of(dir.resolve("posegen/assets")));
        Path project = projects.resolve("hero.posegen");
        Path picture = pictures.resolve("hero.png");
        for (Kind k : Kind.values()) {
            for (Purpose p : Purpose.values()) {
                assertEquals(home, f.folderFor(k, p, null, null), k + " " + p + ": nothing known");
                assertEquals(pictures, f.folderFor(k, p, null, picture), k + " " + p + ": the picture's folder");
                assertEquals(projects, f.folderFor(k, p, project, picture), k + " " + p + ": the project's before the picture's");
            }
            assertNull(f.last(k));
        }

        f.used(Kind.EXPORT, out.resolve("hero_posed.png")); // a file (it need not exist)
        assertEquals(out, f.folderFor(Kind.EXPORT, Purpose.SAVE, project, picture), "the last export folder wins");
        assertEquals(projects, f.folderFor(Kind.RIG, Purpose.SAVE, project, picture), "each kind on its own");

        f.used(Kind.RIG, out); // an existing folder is the folder itself
        assertEquals(out, f.last(Kind.RIG));

        Path frames = out.resolve("frames"); // not created yet
        f.usedFolder(Kind.EXPORT, frames);
        assertEquals(frames, f.folderFor(Kind.EXPORT, Purpose.SAVE, project, picture), "an animation's frames folder");
    }

    @Test
    void savingNeverStartsInTheInstallationsFolders() throws Exception {
        Path home = Files.createDirectory(dir.resolve("home"));
        Path assets = Files.createDirectories(dir.resolve("posegen/assets"));
        Path poses = Files.createDirectories(dir.resolve("posegen/poses/clips"));
        Path mine = Files.createDirectory(dir.resolve("mine"));
        RecentFolders f = new RecentFolders(home, List.of(assets, poses.getParent()));
        Path defaultPicture = assets.resolve("character.png");

        assertEquals(assets, f.folderFor(Kind.PICTURE, Purpose.OPEN, null, defaultPicture), "opening may start there");
        assertEquals(home, f.folderFor(Kind.EXPORT, Purpose.SAVE, null, defaultPicture), "saving the default character: home");
        assertEquals(home, f.folderFor(Kind.PROJECT, Purpose.SAVE, poses.resolve("x.posegen"), defaultPicture),
                "a project inside the installation: home, also below a protected folder");

        f.used(Kind.PROJECT, assets.resolve("demo.posegen")); // opened from the assets
        assertEquals(assets, f.folderFor(Kind.PROJECT, Purpose.OPEN, null, null));
        assertEquals(mine, f.folderFor(Kind.PROJECT, Purpose.SAVE, null, mine.resolve("hero.png")),
                "the next candidate outside the installation");
        assertEquals(mine, f.folderFor(Kind.RIG, Purpose.SAVE, assets.resolve("../assets/x.posegen"), mine.resolve("hero.png")),
                "a path spelled with .. is still inside");

        assertTrue(f.installed(assets.resolve("sub")));
        assertFalse(f.installed(dir.resolve("posegen")), "the installation's root itself is the user's to use");
        assertFalse(f.installed(dir.resolve("posegen/assets-mine")), "a sibling whose name starts the same");
    }

    @Test
    void anInstallationReachedThroughALinkIsStillProtected() throws Exception {
        Path real = Files.createDirectories(dir.resolve("opt/posegen/assets"));
        Path link = Files.createSymbolicLink(dir.resolve("link"), dir.resolve("opt/posegen"));
        RecentFolders f = new RecentFolders(dir, List.of(link.resolve("assets")));
        assertTrue(f.installed(real), "the real folder behind the link");
        assertEquals(dir.toAbsolutePath(), f.folderFor(Kind.EXPORT, Purpose.SAVE, null, real.resolve("character.png")));
    }
}
