package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Where file dialogs start: the kind's last folder, else the project's folder, else home; never the picture's. */
class RecentFoldersTest {
    @TempDir
    Path dir;

    @Test
    void homeUntilSavedThenTheProjectsFolderThenTheLastUsed() throws Exception {
        Path home = Files.createDirectory(dir.resolve("home"));
        Path projects = Files.createDirectory(dir.resolve("projects"));
        Path out = Files.createDirectory(dir.resolve("out"));
        RecentFolders f = new RecentFolders(home);
        for (RecentFolders.Kind k : RecentFolders.Kind.values()) {
            assertEquals(home, f.folderFor(k, null), k + ": nothing used, not saved");
            assertNull(f.last(k));
        }
        Path project = projects.resolve("hero.posegen");
        assertEquals(projects, f.folderFor(RecentFolders.Kind.EXPORT, project), "saved: next to the project");

        f.used(RecentFolders.Kind.EXPORT, out.resolve("hero_posed.png")); // a file (it need not exist)
        assertEquals(out, f.folderFor(RecentFolders.Kind.EXPORT, project), "the last export folder wins");
        assertEquals(projects, f.folderFor(RecentFolders.Kind.RIG, project), "each kind on its own");
        assertEquals(home, f.folderFor(RecentFolders.Kind.RIG, null));

        f.used(RecentFolders.Kind.RIG, out); // an existing folder is the folder itself
        assertEquals(out, f.last(RecentFolders.Kind.RIG));

        Path frames = out.resolve("frames"); // not created yet
        f.usedFolder(RecentFolders.Kind.EXPORT, frames);
        assertEquals(frames, f.folderFor(RecentFolders.Kind.EXPORT, project), "an animation's frames folder");
    }
}
