package org.posegen.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.animation.Clip;
import org.posegen.animation.ClipException;
import org.posegen.animation.ClipKey;
import org.posegen.animation.Ease;
import org.posegen.animation.ResolvedClip;
import org.posegen.animation.Timeline;
import org.posegen.skeleton.IkTarget;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;

/**
 * Reads and writes clip files ({@code poses/clips/NAME.json}):
 * <pre>{"name": "walk", "fps": 24, "loop": true, "keys": [
 *   {"time": 0.0, "pose": "walk", "ease": "smooth"},
 *   {"time": 0.5, "angles": {"upper_leg_l": 250}, "ease": [0.42, 0, 0.58, 1]},
 *   {"time": 1.0, "pose": "walk", "mirror": true}]}</pre>
 * A key's {@code pose} is a stored pose's NAME (looked up like the command line's {@code --pose}) or
 * a pose file path relative to the clip's folder. Problems are reported as {@link InputException}s
 * naming the clip file, the key ({@code keys[2]}) and what is wrong.
 */
public final class ClipIO {
    private static final List<String> CLIP_FIELDS = List.of("name", "fps", "loop", "keys");
    private static final List<String> KEY_FIELDS = List.of("time", "pose", "angles", "targets", "mirror", "ease");
    /** Frame rate of a clip file that gives none. */
    public static final double DEFAULT_FPS = 24;

    private ClipIO() {
    }

    /** Reads a clip, looking its keys' pose names up in {@link Home#poseFolders()}. */
    public static Clip read(Path file) {
        return read(file, Home.poseFolders());
    }

    /** Reads a clip, looking its keys' pose names up in {@code poseFolders}. */
    public static Clip read(Path file, List<Path> poseFolders) {
        return parse(file, Json.read(file), poseFolders);
    }

    /** Validates a clip given as a JSON tree. */
    public static Clip parse(Path file, JsonNode root, List<Path> poseFolders) {
        Parsed t = fields(file, root, poseFolders);
        try {
            return new Clip(t.name(), t.fps(), t.loop(), t.keys());
        } catch (ClipException e) {
            throw new InputException(file, e.getMessage(), e);
        }
    }

    /**
     * Validates a clip as the editor holds it (a project's {@code "clip"}): as a clip file, but it
     * may have no keys and its first key need not be at time 0.
     */
    public static Timeline parseTimeline(Path file, JsonNode root, List<Path> poseFolders) {
        Parsed t = fields(file, root, poseFolders);
        try {
            return new Timeline(t.name(), t.fps(), t.loop(), t.keys());
        } catch (ClipException e) {
            throw new InputException(file, e.getMessage(), e);
        }
    }

    /** A clip's fields as read, each checked, before the keys are checked together. */
    private record Parsed(String name, double fps, boolean loop, List<ClipKey> keys) {
    }

    private static Parsed fields(Path file, JsonNode root, List<Path> poseFolders) {
        if (!root.isObject()) {
            throw new InputException(file, "a clip must be a JSON object with \"fps\", \"loop\" and \"keys\"");
        }
        Json.onlyFields(file, root, CLIP_FIELDS, "");
        JsonNode nameNode = root.get("name");
        if (nameNode != null && !nameNode.isNull() && !nameNode.isTextual()) {
            throw new InputException(file, "\"name\" must be a text, got " + brief(nameNode.toString()));
        }
        String name = nameNode == null || nameNode.isNull() ? RigIO.defaultName(file) : nameNode.asText();
        double fps = DEFAULT_FPS;
        JsonNode f = root.get("fps");
        if (f != null && !f.isNull()) {
            if (!f.isNumber()) {
                throw new InputException(file, "\"fps\" must be a number of frames per second, got " + f);
            }
            fps = f.asDouble();
        }
        boolean loop = false;
        JsonNode l = root.get("loop");
        if (l != null && !l.isNull()) {
            if (!l.isBoolean()) {
                throw new InputException(file, "\"loop\" must be true or false, got " + l);
            }
            loop = l.asBoolean();
        }
        JsonNode keysNode = Json.field(file, root, "keys", "");
        if (!keysNode.isArray()) {
            throw new InputException(file, "\"keys\" must be a list of keys");
        }
        if (keysNode.size() > Clip.MAX_KEYS) {
            throw new InputException(file, "has " + keysNode.size() + " keys; at most " + Clip.MAX_KEYS + " are accepted");
        }
        Map<String, Pose> poses = new HashMap<>();
        List<ClipKey> keys = new ArrayList<>();
        int i = 0;
        for (JsonNode k : keysNode) {
            keys.add(key(file, k, i++, poseFolders, poses));
        }
        return new Parsed(name, fps, loop, keys);
    }

    private static ClipKey key(Path file, JsonNode k, int index, List<Path> poseFolders, Map<String, Pose> poses) {
        String ctx = "keys[" + index + "]: ";
        if (!k.isObject()) {
            throw new InputException(file, ctx + "a key must be a JSON object with \"time\" and \"pose\" and/or \"angles\"");
        }
        Json.onlyFields(file, k, KEY_FIELDS, ctx);
        JsonNode t = Json.field(file, k, "time", ctx);
        if (!t.isNumber() || !Double.isFinite(t.asDouble())) {
            throw new InputException(file, ctx + "\"time\" must be a number of seconds, got " + t);
        }
        JsonNode pn = k.get("pose");
        JsonNode an = k.get("angles");
        JsonNode tn = k.get("targets");
        if (absent(pn) && absent(an) && absent(tn)) {
            throw new InputException(file, ctx + "a key needs \"pose\", \"angles\" or \"targets\"");
        }
        String poseName = null;
        Pose named = null;
        if (!absent(pn)) {
            if (!pn.isTextual() || pn.asText().isBlank()) {
                throw new InputException(file, ctx + "\"pose\" must be the name of a stored pose, got " + brief(pn.toString()));
            }
            if (pn.asText().chars().anyMatch(Character::isISOControl)) {
                throw new InputException(file, ctx + "\"pose\" " + brief(pn.toString()) + " holds control characters, "
                        + "which no pose name or file name may hold");
            }
            poseName = pn.asText();
            named = poses.get(poseName);
            if (named == null) {
                named = loadPose(file, ctx, poseName, poseFolders);
                poses.put(poseName, named);
            }
        }
        boolean mirror = false;
        JsonNode m = k.get("mirror");
        if (!absent(m)) {
            if (!m.isBoolean()) {
                throw new InputException(file, ctx + "\"mirror\" must be true or false, got " + m);
            }
            mirror = m.asBoolean();
        }
        Map<String, Double> angles = PoseIO.angles(file, an, ctx);
        List<IkTarget> targets = PoseIO.targets(file, tn, ctx);
        return ClipKey.of(t.asDouble(), poseName, named, angles, targets, mirror, ease(file, k.get("ease"), ctx));
    }

    private static boolean absent(JsonNode n) {
        return n == null || n.isNull();
    }

    /** A key's ease: a name or a Bezier [x1, y1, x2, y2]; absent is linear. */
    static Ease ease(Path file, JsonNode e, String ctx) {
        if (absent(e)) {
            return Ease.LINEAR;
        }
        try {
            if (e.isTextual()) {
                return Ease.named(e.asText());
            }
            if (e.isArray() && e.size() == 4) {
                double[] c = new double[4];
                for (int i = 0; i < 4; i++) {
                    if (!e.get(i).isNumber()) {
                        throw new IllegalArgumentException("a Bezier ease must be four numbers [x1, y1, x2, y2], got " + e);
                    }
                    c[i] = e.get(i).asDouble();
                }
                return Ease.bezier(c[0], c[1], c[2], c[3]);
            }
        } catch (IllegalArgumentException ex) {
            throw new InputException(file, ctx + "bad \"ease\": " + ex.getMessage(), ex);
        }
        throw new InputException(file, ctx + "bad \"ease\": expected linear, step, smooth, in, out, in-out or a Bezier "
                + "[x1, y1, x2, y2], got " + e);
    }

    private static Pose loadPose(Path clipFile, String ctx, String poseName, List<Path> poseFolders) {
        try {
            return loadPoseFile(clipFile, ctx, poseName, poseFolders);
        } catch (java.nio.file.InvalidPathException e) {
            throw new InputException(clipFile, ctx + "pose '" + brief(poseName) + "' is not a usable file name ("
                    + e.getReason() + ")", e);
        }
    }

    /** Shortens what a message quotes from the file (a name may be thousands of characters long). */
    private static String brief(String s) {
        return s.length() <= 80 ? s : s.substring(0, 60) + "... (" + s.length() + " characters)";
    }

    private static Pose loadPoseFile(Path clipFile, String ctx, String poseName, List<Path> poseFolders) {
        Path poseFile = poseFileOf(clipFile, poseName, poseFolders);
        if (poseName.contains("/") || poseName.endsWith(".json")) {
            if (!Files.isRegularFile(poseFile)) {
                String why = !Files.exists(poseFile) ? "no pose file " + brief(poseFile.toString())
                        : brief(poseFile.toString()) + " is " + (Files.isDirectory(poseFile) ? "a folder" : InputFiles.special(poseFile))
                        + ", not a pose file";
                throw new InputException(clipFile, ctx + "unknown pose '" + brief(poseName) + "': " + why);
            }
        } else if (poseFile == null) {
            throw new InputException(clipFile, ctx + "unknown pose '" + brief(poseName) + "': no stored pose of that name in "
                    + poseFolders);
        }
        try {
            return PoseIO.read(poseFile);
        } catch (InputException e) {
            throw new InputException(clipFile, ctx + "pose '" + brief(poseName) + "': " + e.getMessage(), e);
        }
    }

    /**
     * The file a key's {@code "pose"} names: a path (with a / or ending in .json) relative to the
     * clip's folder, else NAME.json in the first of {@code poseFolders} that has it (null if none has).
     */
    private static Path poseFileOf(Path clipFile, String poseName, List<Path> poseFolders) {
        if (poseName.contains("/") || poseName.endsWith(".json")) {
            Path dir = clipFile.toAbsolutePath().getParent();
            return dir == null ? Path.of(poseName) : dir.resolve(poseName);
        }
        for (Path dir : poseFolders) {
            Path p = dir.resolve(poseName + ".json");
            if (Files.isRegularFile(p)) {
                return p;
            }
        }
        return null;
    }

    /**
     * The pose files a clip file's keys read ({@code "pose"} names looked up as {@link #read} does),
     * so a command can refuse to write over them; names that lead to no file are left out (reading
     * the clip reports them).
     *
     * @throws InputException when the clip file is not readable JSON
     */
    public static List<Path> poseFiles(Path clipFile, List<Path> poseFolders) {
        List<Path> files = new java.util.ArrayList<>();
        JsonNode keys = Json.read(clipFile).get("keys");
        if (keys == null || !keys.isArray()) {
            return files;
        }
        for (JsonNode k : keys) {
            JsonNode pn = k == null ? null : k.get("pose");
            if (pn != null && pn.isTextual()) {
                try {
                    Path f = poseFileOf(clipFile, pn.asText(), poseFolders);
                    if (f != null && Files.exists(f)) {
                        files.add(f);
                    }
                } catch (java.nio.file.InvalidPathException e) {
                    // not a file name: reading the clip says so
                }
            }
        }
        return files;
    }

    /**
     * Puts a clip read from {@code file} on a rig.
     *
     * @param partial apply keys naming bones the rig lacks to the bones it has, instead of refusing them
     * @throws InputException naming the file and the key when a key does not fit the rig
     */
    public static ResolvedClip resolve(Path file, Clip clip, SkeletonData rig, boolean partial) {
        try {
            return ResolvedClip.of(clip, rig, partial);
        } catch (ClipException e) {
            throw new InputException(file, e.getMessage(), e);
        }
    }

    /**
     * Puts the clips of one export on a rig: each as {@link #resolve} does; their names must differ
     * (each becomes an animation). A null file is the editor's own clip (errors then name no file).
     *
     * @throws InputException naming the file of a clip that does not fit or repeats a name
     */
    public static List<ResolvedClip> resolveAll(List<Path> files, List<Clip> clips, SkeletonData rig) {
        List<ResolvedClip> r = new java.util.ArrayList<>();
        java.util.Set<String> names = new java.util.HashSet<>();
        for (int i = 0; i < clips.size(); i++) {
            Path f = files.get(i);
            ResolvedClip rc = f == null ? ResolvedClip.of(clips.get(i), rig, false) : resolve(f, clips.get(i), rig, false);
            if (!names.add(rc.clip().name())) {
                String problem = "a clip named '" + rc.clip().name() + "' is already exported; animations need different names";
                throw f == null ? new IllegalArgumentException("the clip being edited: " + problem) : new InputException(f, problem);
            }
            r.add(rc);
        }
        return r;
    }

    /** Resolves a clip argument: an existing file, or a NAME looked up as NAME.json in {@link Home#clipFolders()}. */
    public static Path locate(String nameOrPath) {
        return locate(nameOrPath, Home.clipFolders());
    }

    /** Resolves a clip argument: an existing file, or a NAME looked up as NAME.json in {@code folders} in turn. */
    public static Path locate(String nameOrPath, List<Path> folders) {
        return InputFiles.locateStored(nameOrPath, folders, "clip");
    }

    /** The clip as a JSON tree (keys keep their pose names and their own angles and targets). */
    public static ObjectNode toJson(Clip clip) {
        return toJson(clip.name(), clip.fps(), clip.loop(), clip.keys());
    }

    /**
     * A timeline as a JSON tree in the clip file format, each key self-contained (its whole pose as
     * inline angles and targets, no stored pose names), as a project holds it.
     */
    public static ObjectNode toJson(Timeline t) {
        List<ClipKey> inline = new ArrayList<>();
        for (ClipKey k : t.keys()) {
            inline.add(ClipKey.of(k.time(), null, null, k.pose().anglesDegrees(), k.pose().targets(), k.mirror(), k.ease()));
        }
        return toJson(t.name(), t.fps(), t.loop(), inline);
    }

    private static ObjectNode toJson(String name, double fps, boolean loop, List<ClipKey> clipKeys) {
        ObjectNode root = Json.MAPPER.createObjectNode();
        root.put("name", name);
        root.put("fps", fps);
        root.put("loop", loop);
        ArrayNode keys = root.putArray("keys");
        for (ClipKey k : clipKeys) {
            ObjectNode o = keys.addObject();
            o.put("time", k.time());
            if (k.poseName() != null) {
                o.put("pose", k.poseName());
            }
            if (!k.angles().isEmpty() || k.poseName() == null && k.targets().isEmpty()) {
                ObjectNode a = o.putObject("angles");
                k.angles().forEach(a::put);
            }
            ObjectNode pose = PoseIO.toJson(new Pose("", Map.of(), k.targets()));
            if (pose.has("targets")) {
                o.set("targets", pose.get("targets"));
            }
            if (k.mirror()) {
                o.put("mirror", true);
            }
            double[] c = k.ease().controlPoints();
            if (c != null) {
                o.putArray("ease").add(c[0]).add(c[1]).add(c[2]).add(c[3]);
            } else if (k.ease() != Ease.LINEAR) {
                o.put("ease", k.ease().label());
            }
        }
        return root;
    }

    /** Writes a clip file atomically. */
    public static void write(Path file, Clip clip) {
        AtomicFiles.write(file, Json.bytes(toJson(clip)));
    }
}
