package org.posegen.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;

/**
 * Files that belong together (an engine export's {@code X.gltf}, {@code X.bin} and {@code X.png})
 * written so that they are replaced as a set: every file first goes to a temporary file beside its
 * target ({@link AtomicFiles}); only when all are written is a commit record made (one rename) that
 * lists the moves, then each temporary file is renamed over its target and the record removed. A
 * failure or a cancel before the record leaves all the old files; a run killed after it is finished
 * at exit or by the next Posegen run writing into that folder ({@link TempFiles#sweep}), so the
 * folder ends with all the new files. Use from one thread:
 * <pre>
 * try (FileSet set = FileSet.begin(cancelled)) {
 *     set.write(png, pngBytes); set.write(json, jsonBytes); set.commit();
 * }
 * </pre>
 */
public final class FileSet implements AutoCloseable {
    /** The "format" of a commit record (JSON: the format and the moves as [temporary, target] pairs). */
    static final String HEADER = "posegen-file-set 1";

    private final BooleanSupplier cancelled;
    /** Temporary file to target, in the order written. */
    private final Map<Path, Path> moves = new LinkedHashMap<>();
    private final List<Path> targets = new ArrayList<>();
    private boolean committed;

    private FileSet(BooleanSupplier cancelled) {
        this.cancelled = cancelled;
    }

    /**
     * Starts a set.
     *
     * @param cancelled polled before each file and before the commit; true throws
     *                  {@link CancellationException} and the old files stay
     */
    public static FileSet begin(BooleanSupplier cancelled) {
        return new FileSet(cancelled == null ? () -> false : cancelled);
    }

    /** Writes one file of the set (to its temporary file: the target is untouched until {@link #commit}). */
    public void write(Path target, AtomicFiles.Content content) {
        checkCancelled();
        Path abs = AtomicFiles.checkedTarget(target).normalize();
        if (targets.contains(abs)) {
            throw new IllegalArgumentException(target + " is written twice in one set");
        }
        Path tmp = AtomicFiles.writeTemporary(target, abs, content);
        moves.put(tmp, abs);
        targets.add(abs);
    }

    /** Writes bytes as one file of the set. */
    public void write(Path target, byte[] bytes) {
        write(target, out -> out.write(bytes));
    }

    /** Puts all the files written in place of the old ones. */
    public void commit() {
        checkCancelled();
        if (moves.isEmpty()) {
            throw new IllegalStateException("an empty set");
        }
        Path last = targets.get(targets.size() - 1);
        Path record = TempFiles.reserve(last.getParent(), "set");
        com.fasterxml.jackson.databind.node.ObjectNode json = Json.mapper().createObjectNode();
        json.put("format", HEADER);
        com.fasterxml.jackson.databind.node.ArrayNode list = json.putArray("moves");
        for (Map.Entry<Path, Path> m : moves.entrySet()) {
            list.addArray().add(m.getKey().toString()).add(m.getValue().toString());
        }
        Path tmp = TempFiles.reserve(last.getParent(), "tmp");
        try {
            Files.write(tmp, Json.bytes(json), java.nio.file.StandardOpenOption.CREATE_NEW);
            AtomicFiles.moveIntoPlace(tmp, record); // the set is committed once the record exists
            committed = true;
            finish(record);
        } catch (IOException e) {
            throw new InputException(last, (committed ? "cannot move the files into place (" + IoReasons.of(e)
                    + "); the next export into this folder finishes it" : "cannot write (" + IoReasons.of(e) + ")"), e);
        } finally {
            TempFiles.delete(tmp);
            moves.keySet().forEach(TempFiles::release);
            TempFiles.release(record);
        }
    }

    /** Discards an uncommitted set: its temporary files are deleted and the old files stay as they were. */
    @Override
    public void close() {
        if (!committed) {
            moves.keySet().forEach(TempFiles::delete);
            moves.clear();
        }
    }

    private void checkCancelled() {
        if (cancelled.getAsBoolean()) {
            throw new CancellationException("cancelled");
        }
    }

    /** True if {@code p} is a set's commit record (not a frame sequence's folder). */
    static boolean isRecord(Path p) {
        return p.getFileName().toString().endsWith(".set") && Files.isRegularFile(p);
    }

    /**
     * Finishes a committed set: moves every temporary file that is still there over its target, then
     * removes the record. Only Posegen's own temporary files are moved, each onto a file in its own
     * folder (a planted record can do no more). Safe to repeat after an interruption at any point.
     */
    static void finish(Path record) throws IOException {
        com.fasterxml.jackson.databind.JsonNode root;
        try {
            root = Json.mapper().readTree(Files.readAllBytes(record));
        } catch (com.fasterxml.jackson.core.JacksonException e) {
            root = null;
        }
        if (root == null || !HEADER.equals(root.path("format").asText()) || !root.path("moves").isArray()) {
            Files.deleteIfExists(record); // not a record this code wrote, or cut short before the rename: nothing to finish
            return;
        }
        for (com.fasterxml.jackson.databind.JsonNode m : root.get("moves")) {
            Path tmp = Path.of(m.path(0).asText()), target = Path.of(m.path(1).asText());
            boolean ours = TempFiles.isTemporaryName(tmp.getFileName()) && tmp.getParent() != null
                    && tmp.getParent().equals(target.getParent()) && !tmp.equals(target);
            if (ours && Files.isRegularFile(tmp, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                AtomicFiles.moveIntoPlace(tmp, target);
            }
        }
        Files.deleteIfExists(record);
    }
}
