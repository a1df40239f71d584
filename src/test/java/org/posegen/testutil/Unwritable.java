package org.posegen.testutil;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;

/**
 * A folder the tests cannot write into: a read-only folder made under {@code dir} for an ordinary
 * user; for root, whom permissions do not stop, {@code /sys} (sysfs: no one creates files there).
 */
public final class Unwritable {
    private Unwritable() {
    }

    /** True when the tests run as root. */
    public static boolean root() {
        return "root".equals(System.getProperty("user.name"));
    }

    /** The folder; {@link #restore} makes a made one writable again (so the test's folder can be deleted). */
    public static Path folder(Path dir) throws IOException {
        if (root()) {
            return Path.of("/sys");
        }
        Path ro = Files.createDirectories(dir.resolve("read-only"));
        Files.setPosixFilePermissions(ro, PosixFilePermissions.fromString("r-xr-xr-x"));
        return ro;
    }

    public static void restore(Path folder) throws IOException {
        if (!folder.equals(Path.of("/sys"))) {
            Files.setPosixFilePermissions(folder, PosixFilePermissions.fromString("rwxr-xr-x"));
        }
    }
}
