package org.posegen.io;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Base64;
import java.util.HashMap;
import java.util.Map;
import java.util.zip.DataFormatException;
import java.util.zip.Deflater;
import java.util.zip.Inflater;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.Weights;

/**
 * A weight map as a JSON object, for embedding (e.g. edited weights in a project file):
 * <pre>{"encoding": "sparse-f32-deflate-base64", "vertices": 4800, "grid": [80, 60],
 *  "bones": ["spine", "neck", ...], "data": "eJzt..."}</pre>
 * {@code data} is base64 of the deflated little-endian list, vertex by vertex, of an unsigned
 * 16-bit entry count followed by that many (unsigned 16-bit index into {@code bones}, 32-bit float
 * weight) pairs; only weights above 0 are stored, exactly, so a round trip gives the same floats.
 * {@code vertices} and {@code grid} (columns, rows) tie the map to the canvas it was made for;
 * bones are matched by name, so a rig whose bones were reordered still reads.
 */
public final class WeightsIO {
    /** The one encoding written and read. */
    public static final String ENCODING = "sparse-f32-deflate-base64";
    /** A vertex's stored weights may sum to 1 within this; they are renormalised when they are off by more than float rounding. */
    private static final double SUM_TOLERANCE = 1e-3;

    private WeightsIO() {
    }

    /** The weight map of {@code mesh}'s vertices and {@code rig}'s bones as a JSON object. */
    public static ObjectNode toJson(Weights weights, SkeletonData rig, CanvasMesh mesh) {
        int n = weights.vertexCount(), nb = weights.boneCount();
        if (n != mesh.vertexCount() || nb != rig.boneCount()) {
            throw new IllegalArgumentException("weights are " + n + "x" + nb + ", the canvas and rig "
                    + mesh.vertexCount() + "x" + rig.boneCount());
        }
        if (nb > 0xFFFF) {
            throw new IllegalArgumentException("at most 65535 bones can be stored, got " + nb);
        }
        float[] w = weights.values();
        int entries = 0;
        for (float x : w) {
            if (x > 0) {
                entries++;
            }
        }
        ByteBuffer raw = ByteBuffer.allocate(2 * n + 6 * entries).order(ByteOrder.LITTLE_ENDIAN);
        for (int v = 0; v < n; v++) {
            int o = v * nb;
            int count = 0;
            for (int b = 0; b < nb; b++) {
                if (w[o + b] > 0) {
                    count++;
                }
            }
            raw.putShort((short) count);
            for (int b = 0; b < nb; b++) {
                if (w[o + b] > 0) {
                    raw.putShort((short) b);
                    raw.putFloat(w[o + b]);
                }
            }
        }
        ObjectNode root = Json.MAPPER.createObjectNode();
        root.put("encoding", ENCODING);
        root.put("vertices", n);
        ArrayNode grid = root.putArray("grid");
        grid.add(mesh.columns());
        grid.add(mesh.rows());
        ArrayNode bones = root.putArray("bones");
        for (int b = 0; b < nb; b++) {
            bones.add(rig.bone(b).name());
        }
        root.put("data", Base64.getEncoder().encodeToString(deflate(raw.array())));
        return root;
    }

    /**
     * Reads a weight map written by {@link #toJson} for {@code mesh}'s vertices and {@code rig}'s
     * bones (columns in the rig's bone order).
     *
     * @param file named in error messages (the file the object was embedded in)
     * @throws InputException when the object is malformed, or made for another canvas or rig
     */
    public static Weights fromJson(Path file, JsonNode node, SkeletonData rig, CanvasMesh mesh) {
        String ctx = "weights: ";
        if (node == null || !node.isObject()) {
            throw new InputException(file, ctx + "must be a JSON object");
        }
        JsonNode enc = Json.field(file, node, "encoding", ctx);
        if (!ENCODING.equals(enc.asText())) {
            throw new InputException(file, ctx + "unknown encoding \"" + enc.asText() + "\" (known: " + ENCODING + ")");
        }
        int n = mesh.vertexCount(), nb = rig.boneCount();
        JsonNode vn = Json.field(file, node, "vertices", ctx);
        if (!vn.isIntegralNumber() || vn.asLong() != n) {
            throw new InputException(file, ctx + "made for " + vn + " vertices, the canvas has " + n
                    + " (was the picture or the cell size changed?)");
        }
        JsonNode grid = Json.field(file, node, "grid", ctx);
        if (!grid.isArray() || grid.size() != 2 || grid.get(0).asInt() != mesh.columns() || grid.get(1).asInt() != mesh.rows()) {
            throw new InputException(file, ctx + "made for a canvas grid of " + grid + ", this one is ["
                    + mesh.columns() + ", " + mesh.rows() + "]");
        }
        JsonNode bones = Json.field(file, node, "bones", ctx);
        if (!bones.isArray()) {
            throw new InputException(file, ctx + "\"bones\" must be a list of bone names");
        }
        int stored = bones.size();
        int[] column = new int[stored];
        Map<String, Integer> seen = new HashMap<>();
        for (int i = 0; i < stored; i++) {
            String name = bones.get(i).asText();
            int b = rig.indexOf(name);
            if (b < 0) {
                throw new InputException(file, ctx + "painted for bone '" + name + "', which the rig does not have");
            }
            if (seen.put(name, i) != null) {
                throw new InputException(file, ctx + "bone '" + name + "' is listed twice");
            }
            column[i] = b;
        }
        if (stored != nb) {
            for (int b = 0; b < nb; b++) {
                if (!seen.containsKey(rig.bone(b).name())) {
                    throw new InputException(file, ctx + "have no column for the rig's bone '" + rig.bone(b).name() + "'");
                }
            }
        }
        try {
            Weights.checkSize(n, nb);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, ctx + e.getMessage(), e);
        }
        byte[] packed;
        try {
            packed = Base64.getDecoder().decode(Json.field(file, node, "data", ctx).asText());
        } catch (IllegalArgumentException e) {
            throw new InputException(file, ctx + "\"data\" is not base64 (" + e.getMessage() + ")", e);
        }
        ByteBuffer raw = ByteBuffer.wrap(inflate(file, ctx, packed, 2L * n + 6L * n * nb)).order(ByteOrder.LITTLE_ENDIAN);
        float[] w = Weights.allocate(n, nb);
        Weights weights = new Weights(n, nb, w);
        try {
            for (int v = 0; v < n; v++) {
                int count = raw.getShort() & 0xFFFF;
                if (count == 0 || count > stored) {
                    throw new InputException(file, ctx + "vertex " + v + " has " + count + " weights, needs 1 to " + stored);
                }
                double sum = 0;
                for (int k = 0; k < count; k++) {
                    int i = raw.getShort() & 0xFFFF;
                    float x = raw.getFloat();
                    if (i >= stored) {
                        throw new InputException(file, ctx + "vertex " + v + " refers to bone number " + i
                                + " of " + stored);
                    }
                    if (!(x > 0 && x <= 1)) {
                        throw new InputException(file, ctx + "vertex " + v + " has weight " + x + ", outside (0, 1]");
                    }
                    if (w[v * nb + column[i]] != 0) {
                        throw new InputException(file, ctx + "vertex " + v + " lists bone number " + i + " twice");
                    }
                    w[v * nb + column[i]] = x;
                    sum += x;
                }
                if (Math.abs(sum - 1) > SUM_TOLERANCE) {
                    throw new InputException(file, ctx + "vertex " + v + "'s weights sum to " + sum + ", not 1");
                }
                if (Math.abs(sum - 1) > 1e-6) {
                    weights.normalizeVertex(v, column[0]);
                }
            }
        } catch (java.nio.BufferUnderflowException e) {
            throw new InputException(file, ctx + "\"data\" ends early", e);
        }
        if (raw.hasRemaining()) {
            throw new InputException(file, ctx + "\"data\" has " + raw.remaining() + " bytes too many");
        }
        return weights;
    }

    /** Deflates (best speed); shared with {@link PartMapIO}. */
    static byte[] deflate(byte[] raw) {
        Deflater d = new Deflater(Deflater.BEST_SPEED);
        try {
            d.setInput(raw);
            d.finish();
            ByteArrayOutputStream out = new ByteArrayOutputStream(Math.max(64, raw.length / 2));
            byte[] buf = new byte[1 << 16];
            while (!d.finished()) {
                out.write(buf, 0, d.deflate(buf));
            }
            return out.toByteArray();
        } finally {
            d.end();
        }
    }

    /**
     * Inflates, refusing more than {@code maxBytes} (a damaged or hostile stream cannot blow up
     * memory); messages start with {@code ctx}. Shared with {@link PartMapIO}.
     */
    static byte[] inflate(Path file, String ctx, byte[] packed, long maxBytes) {
        Inflater inf = new Inflater();
        try {
            inf.setInput(packed);
            ByteArrayOutputStream out = new ByteArrayOutputStream(Math.max(64, packed.length * 3));
            byte[] buf = new byte[1 << 16];
            while (!inf.finished()) {
                int got = inf.inflate(buf);
                if (got == 0 && (inf.needsInput() || inf.needsDictionary())) {
                    throw new InputException(file, ctx + "\"data\" is truncated");
                }
                if (out.size() + got > maxBytes) {
                    throw new InputException(file, ctx + "\"data\" unpacks to more than the " + maxBytes
                            + " bytes it can need");
                }
                out.write(buf, 0, got);
            }
            return out.toByteArray();
        } catch (DataFormatException e) {
            throw new InputException(file, ctx + "\"data\" is not a deflate stream (" + e.getMessage() + ")", e);
        } finally {
            inf.end();
        }
    }
}
