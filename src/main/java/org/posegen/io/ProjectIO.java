package org.posegen.io;

import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.animation.Timeline;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.UnsureJoint;
import org.posegen.skinning.BindLimits;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/**
 * The project file, {@code NAME.posegen}: JSON holding the picture's path relative to the project
 * file's folder, the rig (in the rig file format), the skinning settings and the current pose (in
 * the pose file format, absolute angles in degrees) and the clip on the timeline (in the clip file
 * format, every key's pose inline; it may have no keys).
 * <pre>{
 *   "posegen": 1,
 *   "picture": "hero.png",
 *   "rig": {"name": "biped", "bones": [...]},
 *   "skinning": {"method": "gaussian", "sigma": 25.0, "cell": 8, "trim": true},
 *   "pose": {"name": "current", "angles": {"spine": 90.0, ...}},
 *   "weights": {"encoding": "sparse-f32-deflate-base64", ...}
 * }</pre>
 * {@code sigma} is null when the rig's default is used; {@code skinning.blend} ({@code linear} or
 * {@code rigid}) is written only when rigid; {@code weights} only when they were painted by hand; {@code clip} only when the timeline has keys or
 * another rate or loop than a new clip's (projects without it open with a new, empty clip); {@code parts} only when the body
 * parts are on ({@code "mode": "auto"}), with the part map in use ({@link PartMapIO}). A project
 * without {@code parts} (every project before them) has them off.
 */
public final class ProjectIO {
    /** The file name extension, without the dot. */
    public static final String EXTENSION = "posegen";
    /** The format version this code writes and reads. */
    public static final int VERSION = 1;
    private static final List<String> FIELDS = List.of("posegen", "picture", "rig", "skinning", "pose", "weights", "clip", "parts", "unsure");
    private static final List<String> SKINNING_FIELDS = List.of("method", "sigma", "cell", "trim", "blend");

    /**
     * A project's content; {@code picture} is absolute (resolved against the project's folder);
     * {@code weights} is a painted weight map in the {@code WeightsIO} form, or null when the
     * weights follow from the skinning settings; {@code clip} is the timeline, or null for a new empty one; {@code parts}
     * whether the body parts are on, and {@code partMap} the part map in the {@code PartMapIO} form (null: the automatic one);
     * {@code unsure} the joints an automatic fit was unsure of that the user has not moved yet (empty: none).
     */
    public record Project(Path picture, SkeletonData rig, BindSettings settings, Pose pose, JsonNode weights, Timeline clip,
                          boolean parts, JsonNode partMap, List<UnsureJoint> unsure) {
        public Project {
            unsure = List.copyOf(unsure);
        }

        public Project(Path picture, SkeletonData rig, BindSettings settings, Pose pose, JsonNode weights, Timeline clip,
                       boolean parts, JsonNode partMap) {
            this(picture, rig, settings, pose, weights, clip, parts, partMap, List.of());
        }

        public Project(Path picture, SkeletonData rig, BindSettings settings, Pose pose, JsonNode weights, Timeline clip) {
            this(picture, rig, settings, pose, weights, clip, false, null);
        }

        public Project(Path picture, SkeletonData rig, BindSettings settings, Pose pose, JsonNode weights) {
            this(picture, rig, settings, pose, weights, null);
        }

        public Project(Path picture, SkeletonData rig, BindSettings settings, Pose pose) {
            this(picture, rig, settings, pose, null, null);
        }
    }

    private ProjectIO() {
    }

    /**
     * Reads and validates a project file; the picture itself is not read.
     *
     * @throws InputException naming the file and what is wrong
     */
    public static Project read(Path file) {
        JsonNode root = Json.read(file, "project");
        if (!root.isObject()) {
            throw new InputException(file, "a project must be a JSON object with \"posegen\", \"picture\", \"rig\", \"skinning\" and \"pose\"");
        }
        Json.onlyFields(file, root, FIELDS, "");
        JsonNode version = Json.field(file, root, "posegen", "");
        if (!version.isInt() || version.asInt() != VERSION) {
            throw new InputException(file, "\"posegen\" must be the format version " + VERSION + ", got " + version);
        }
        JsonNode pic = Json.field(file, root, "picture", "");
        if (!pic.isTextual() || pic.asText().isBlank()) {
            throw new InputException(file, "\"picture\" must be the picture's path, got " + pic);
        }
        Path folder = file.toAbsolutePath().getParent();
        Path picture = folder.resolve(pic.asText()).normalize();
        SkeletonData rig = RigIO.parse(file, Json.field(file, root, "rig", ""));
        BindSettings settings = skinning(file, Json.field(file, root, "skinning", ""));
        JsonNode poseNode = Json.field(file, root, "pose", "");
        Pose pose = PoseIO.parse(file, poseNode);
        for (String bone : pose.anglesDegrees().keySet()) {
            if (rig.indexOf(bone) < 0) {
                throw new InputException(file, "the pose names bone '" + bone + "', which the project's rig does not have");
            }
        }
        JsonNode weights = root.get("weights");
        if (weights != null && weights.isNull()) {
            weights = null;
        }
        if (weights != null && !weights.isObject()) {
            throw new InputException(file, "\"weights\" must be a painted weight map object, got " + weights.getNodeType());
        }
        JsonNode clipNode = root.get("clip");
        Timeline clip = clipNode == null || clipNode.isNull() ? null : ClipIO.parseTimeline(file, clipNode, Home.poseFolders());
        JsonNode parts = root.get("parts");
        boolean partsOn = false;
        JsonNode map = null;
        if (parts != null && !parts.isNull()) {
            if (!parts.isObject()) {
                throw new InputException(file, "\"parts\" must be an object with \"mode\" (auto or none), got " + Json.brief(parts));
            }
            Json.onlyFields(file, parts, List.of("mode", "map"), "parts: ");
            String mode = Json.field(file, parts, "mode", "parts: ").asText();
            if (!mode.equals("auto") && !mode.equals("none")) {
                throw new InputException(file, "parts: \"mode\" must be auto or none, got " + Json.brief(parts.get("mode")));
            }
            partsOn = mode.equals("auto");
            map = parts.get("map");
            if (map != null && map.isNull()) {
                map = null;
            }
            if (map != null && !map.isObject()) {
                throw new InputException(file, "parts: \"map\" must be a part map object, got " + map.getNodeType());
            }
        }
        return new Project(picture, rig, settings, pose, weights, clip, partsOn, map, UnsureJoints.parse(file, root.get("unsure"), rig));
    }

    /** Writes a project file atomically; the picture path is stored relative to the file's folder. */
    public static void write(Path file, Project project) {
        AtomicFiles.write(file, Json.bytes(toJson(file, project)));
    }

    /** The JSON tree of a project saved as {@code file}. */
    public static ObjectNode toJson(Path file, Project p) {
        ObjectNode root = Json.mapper().createObjectNode();
        root.put("posegen", VERSION);
        Path folder = file.toAbsolutePath().getParent();
        Path pic = p.picture().toAbsolutePath().normalize();
        String rel;
        try {
            rel = folder.relativize(pic).toString();
        } catch (IllegalArgumentException e) { // another drive or file system: keep it absolute
            rel = pic.toString();
        }
        root.put("picture", rel.replace(java.io.File.separatorChar, '/'));
        root.set("rig", RigIO.toJson(p.rig()));
        ObjectNode s = root.putObject("skinning");
        s.put("method", p.settings().method().id());
        if (Double.isNaN(p.settings().sigma())) {
            s.putNull("sigma");
        } else {
            s.put("sigma", p.settings().sigma());
        }
        s.put("cell", p.settings().cell());
        s.put("trim", p.settings().trim());
        if (p.settings().blend() != BlendMode.LINEAR) {
            s.put("blend", p.settings().blend().id());
        }
        root.set("pose", PoseIO.toJson(p.pose()));
        if (p.weights() != null) {
            root.set("weights", p.weights());
        }
        Timeline c = p.clip();
        if (c != null && (c.keyCount() > 0 || c.loop() || c.fps() != Timeline.DEFAULT_FPS || !c.name().equals(Timeline.DEFAULT_NAME))) {
            root.set("clip", ClipIO.toJson(c));
        }
        if (p.parts()) {
            ObjectNode parts = root.putObject("parts");
            parts.put("mode", "auto");
            if (p.partMap() != null) {
                parts.set("map", p.partMap());
            }
        }
        if (!p.unsure().isEmpty()) {
            root.set("unsure", UnsureJoints.toJson(p.unsure()));
        }
        return root;
    }

    private static BindSettings skinning(Path file, JsonNode n) {
        if (!n.isObject()) {
            throw new InputException(file, "\"skinning\" must be an object with \"method\" and \"sigma\"");
        }
        Json.onlyFields(file, n, SKINNING_FIELDS, "skinning: ");
        JsonNode m = Json.field(file, n, "method", "skinning: ");
        SkinningMethod method;
        try {
            method = SkinningMethod.parse(m.asText());
        } catch (IllegalArgumentException e) {
            throw new InputException(file, "skinning: " + e.getMessage());
        }
        double sigma = Double.NaN;
        JsonNode sn = n.get("sigma");
        if (sn != null && !sn.isNull()) {
            String problem = sn.isNumber() ? BindLimits.sigmaProblem(sn.asDouble()) : "must be a number of pixels or null, got "
                    + Json.brief(sn);
            if (problem != null) {
                throw new InputException(file, "skinning: \"sigma\" " + problem);
            }
            sigma = sn.asDouble();
        }
        double cell = CanvasBuilder.DEFAULT_CELL;
        JsonNode cn = n.get("cell");
        if (cn != null && !cn.isNull()) {
            String problem = cn.isNumber() ? BindLimits.cellProblem(cn.asDouble()) : "must be a number of pixels, got "
                    + Json.brief(cn);
            if (problem != null) {
                throw new InputException(file, "skinning: \"cell\" " + problem);
            }
            cell = cn.asDouble();
        }
        boolean trim = true;
        JsonNode tn = n.get("trim");
        if (tn != null && !tn.isNull()) {
            if (!tn.isBoolean()) {
                throw new InputException(file, "skinning: \"trim\" must be true or false, got " + tn);
            }
            trim = tn.asBoolean();
        }
        BlendMode blend = BlendMode.LINEAR;
        JsonNode bn = n.get("blend");
        if (bn != null && !bn.isNull()) {
            try {
                blend = BlendMode.parse(bn.asText());
            } catch (IllegalArgumentException e) {
                throw new InputException(file, "skinning: " + e.getMessage());
            }
        }
        return new BindSettings(method, sigma, cell, trim, blend);
    }
}
