package org.posegen.io;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.attribute.BasicFileAttributes;
import java.time.Instant;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Posegen's temporary files and folders: hidden, of fixed length ({@code .posegen-PPPPPPPP-NNNN.tmp},
 * 26 bytes, whatever the target's name), in the target's own folder so the final move is a rename.
 * The name carries the writing process's id: a run deletes its own on exit or Ctrl+C (a shutdown
 * hook), and any later run writing into the same folder removes those of processes that are gone
 * (killed with -9, power cut), so none survives the next run.
 */
public final class TempFiles {
    private static final Pattern NAME = Pattern.compile("\\.posegen-([0-9a-f]{8})-([0-9a-f]{4})\\.(tmp|frames|commit|set)");
    private static final long PID = ProcessHandle.current().pid();
    private static final AtomicInteger SEQ = new AtomicInteger();
    private static final Set<Path> LIVE = ConcurrentHashMap.newKeySet();
    private static volatile boolean hooked;

    private TempFiles() {
    }

    /**
     * A fresh temporary name in {@code dir} (not created), registered for deletion at exit; {@code kind}
     * is "tmp", "frames" or "set" (a {@link FileSet}'s commit record).
     */
    static Path reserve(Path dir, String kind) {
        hook();
        sweep(dir);
        Path p = dir.resolve(String.format(Locale.ROOT, ".posegen-%08x-%04x.%s", PID & 0xFFFFFFFFL,
                SEQ.getAndIncrement() & 0xFFFF, kind));
        LIVE.add(p);
        return p;
    }

    /** True if {@code name} is one of Posegen's temporary file names ({@code .posegen-PPPPPPPP-NNNN.tmp}). */
    static boolean isTemporaryName(Path name) {
        Matcher m = name == null ? null : NAME.matcher(name.toString());
        return m != null && m.matches() && m.group(3).equals("tmp");
    }

    /** Forgets a temporary path that was moved into place or deleted. */
    static void release(Path p) {
        LIVE.remove(p);
    }

    /** Registers a path renamed from a reserved one (e.g. a frames folder being committed). */
    static void track(Path p) {
        LIVE.add(p);
    }

    /** Deletes a temporary file or folder, quietly. */
    static void delete(Path p) {
        try {
            if (Files.isDirectory(p, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                deleteTree(p);
            } else {
                Files.deleteIfExists(p);
            }
        } catch (IOException ignored) {
            // hidden and harmless; the next run's sweep removes it
        }
        LIVE.remove(p);
    }

    /**
     * Removes the temporary files and folders in {@code dir} left by processes that no longer run
     * (an interrupted commit of a frame sequence is finished first, see {@link FrameSequence}).
     * Returns how many were removed.
     */
    public static int sweep(Path dir) {
        int removed = 0;
        if (dir == null || !Files.isDirectory(dir)) {
            return 0;
        }
        java.util.List<Path> stale = new java.util.ArrayList<>();
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, ".posegen-*")) {
            for (Path p : ds) {
                Matcher m = NAME.matcher(p.getFileName().toString());
                if (m.matches() && !LIVE.contains(p) && !alive(Long.parseLong(m.group(1), 16), p)) {
                    stale.add(p);
                }
            }
        } catch (IOException ignored) {
            // an unreadable folder: the write that follows reports it
        }
        // committed runs first: their temporary files are the new content, to be moved, not deleted
        stale.sort(java.util.Comparator.comparing(p -> !isCommitted(p)));
        for (Path p : stale) {
            if (finishCommitted(p)) {
                delete(p);
                removed++;
            }
        }
        return removed;
    }

    /** A committed frame sequence's folder or a committed file set's record. */
    private static boolean isCommitted(Path p) {
        String n = p.getFileName().toString();
        return n.endsWith(".commit") || FileSet.isRecord(p);
    }

    /**
     * Finishes the moves of a committed frame sequence or file set (nothing to do for other
     * temporary files); false when it could not, and the record stays for a later run.
     */
    private static boolean finishCommitted(Path p) {
        try {
            if (p.getFileName().toString().endsWith(".commit")) {
                FrameSequence.finishCommit(p);
            } else if (FileSet.isRecord(p)) {
                FileSet.finish(p);
            }
            return true;
        } catch (IOException | RuntimeException e) {
            return false; // what could be moved was; the rest waits for the next run
        }
    }

    /** True when the process that made {@code p} may still run: its id is alive and started before the file was made. */
    private static boolean alive(long pid, Path p) {
        if (pid == (PID & 0xFFFFFFFFL)) {
            return false; // ours would be in LIVE; this one is a previous process with our recycled id
        }
        Optional<ProcessHandle> h = ProcessHandle.of(pid);
        if (h.isEmpty() || !h.get().isAlive()) {
            return false;
        }
        Optional<Instant> started = h.get().info().startInstant();
        try {
            Instant made = Files.getLastModifiedTime(p).toInstant();
            return started.isEmpty() || !started.get().isAfter(made.plusSeconds(1));
        } catch (IOException e) {
            return true;
        }
    }

    private static void hook() {
        if (hooked) {
            return;
        }
        synchronized (TempFiles.class) {
            if (!hooked) {
                Runtime.getRuntime().addShutdownHook(new Thread(() -> {
                    Path[] live = LIVE.toArray(new Path[0]);
                    java.util.List<Path> unfinished = new java.util.ArrayList<>();
                    for (Path p : live) {
                        if (isCommitted(p) && !finishCommitted(p)) { // a complete run being moved into place: finish it
                            unfinished.add(p);
                        }
                    }
                    for (Path p : live) { // an unfinished set's content waits in .tmp files for the next run
                        if (!unfinished.contains(p) && (unfinished.isEmpty() || !p.toString().endsWith(".tmp"))) {
                            delete(p);
                        }
                    }
                }, "posegen-temp-cleanup"));
                hooked = true;
            }
        }
    }

    static void deleteTree(Path root) throws IOException {
        Files.walkFileTree(root, new SimpleFileVisitor<>() {
            @Override
            public FileVisitResult visitFile(Path file, BasicFileAttributes attrs) throws IOException {
                Files.deleteIfExists(file);
                return FileVisitResult.CONTINUE;
            }

            @Override
            public FileVisitResult postVisitDirectory(Path d, IOException exc) throws IOException {
                Files.deleteIfExists(d);
                return FileVisitResult.CONTINUE;
            }
        });
    }
}
