package org.posegen.editor;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.posegen.io.InputException;
import org.posegen.io.PoseIO;

/**
 * The stored poses the editor offers: those shipped in {@code poses/}, then the user's own
 * ({@code ~/.posegen/poses}). Files are listed, not read; a pose is read (and checked) when used.
 */
public final class PoseLibrary {
    /** One pose file. */
    public record Entry(String name, Path file, boolean user) {
        /** The label for a button: the name, marked when it is the user's own. */
        public String label() {
            return name;
        }
    }

    private PoseLibrary() {
    }

    /** The pose files of the shipped folder and the user's folder, each sorted by name; unreadable folders are skipped. */
    public static List<Entry> list(Path shipped, Path user) {
        List<Entry> r = new ArrayList<>();
        add(r, shipped, false);
        if (user != null && !user.toAbsolutePath().normalize().equals(shipped.toAbsolutePath().normalize())) {
            add(r, user, true);
        }
        return r;
    }

    private static void add(List<Entry> r, Path folder, boolean user) {
        List<Path> files;
        try {
            files = PoseIO.list(folder);
        } catch (InputException e) {
            return; // an unlistable folder offers no poses
        }
        for (Path f : files) {
            String n = f.getFileName().toString().replaceFirst("\\.json$", "");
            r.add(new Entry(n, f, user));
        }
    }
}
