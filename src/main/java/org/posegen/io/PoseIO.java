package org.posegen.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.skeleton.Pose;

/**
 * Reads and writes pose files: {@code {"name": "wave", "angles": {"upper_arm_r": 40.0}}}, absolute
 * screen angles in degrees (0 right, 90 up, 180 left, 270 down).
 */
public final class PoseIO {
    private PoseIO() {
    }

    /** Reads a pose file. @throws InputException naming the file and the bad entry */
    public static Pose read(Path file) {
        return parse(file, Json.read(file));
    }

    /** Validates a pose given as a JSON tree. */
    public static Pose parse(Path file, JsonNode root) {
        if (!root.isObject()) {
            throw new InputException(file, "a pose must be a JSON object with \"name\" and \"angles\"");
        }
        Json.onlyFields(file, root, List.of("name", "angles"), "");
        JsonNode nameNode = root.get("name");
        String name = nameNode == null || nameNode.isNull() ? RigIO.defaultName(file) : nameNode.asText();
        JsonNode angles = Json.field(file, root, "angles", "");
        if (!angles.isObject()) {
            throw new InputException(file, "\"angles\" must be an object of bone name to degrees");
        }
        Map<String, Double> m = new LinkedHashMap<>();
        for (Iterator<Map.Entry<String, JsonNode>> it = angles.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            if (!e.getValue().isNumber() || !Double.isFinite(e.getValue().asDouble())) {
                throw new InputException(file, "bone '" + e.getKey() + "': angle must be a number of degrees, got " + e.getValue());
            }
            m.put(e.getKey(), e.getValue().asDouble());
        }
        return new Pose(name, m);
    }

    public static ObjectNode toJson(Pose pose) {
        ObjectNode root = Json.MAPPER.createObjectNode();
        root.put("name", pose.name());
        ObjectNode a = root.putObject("angles");
        pose.anglesDegrees().forEach(a::put);
        return root;
    }

    /** Writes a pose file atomically. */
    public static void write(Path file, Pose pose) {
        AtomicFiles.write(file, Json.bytes(toJson(pose)));
    }

    /**
     * Resolves a pose argument: an existing file path, or a NAME looked up as {@code NAME.json} in
     * the given folders in turn.
     */
    public static Path locate(String nameOrPath, List<Path> folders) {
        Path p = Path.of(nameOrPath);
        if (Files.isRegularFile(p)) {
            return p;
        }
        if (Files.isDirectory(p)) {
            throw new InputException(p, "is a folder, not a pose file");
        }
        if (!nameOrPath.contains("/") && !nameOrPath.endsWith(".json")) {
            for (Path dir : folders) {
                Path f = dir.resolve(nameOrPath + ".json");
                if (Files.isRegularFile(f)) {
                    return f;
                }
            }
        }
        throw new InputException(p, "no such pose file, and no stored pose of that name in " + folders);
    }

    /** The pose files of a folder, sorted by name; an absent folder has none. */
    public static List<Path> list(Path folder) {
        List<Path> r = new ArrayList<>();
        if (!Files.isDirectory(folder)) {
            return r;
        }
        try (Stream<Path> s = Files.list(folder)) {
            s.filter(f -> f.getFileName().toString().endsWith(".json") && Files.isRegularFile(f)).sorted().forEach(r::add);
        } catch (IOException e) {
            throw new InputException(folder, "cannot list the folder (" + e.getMessage() + ")", e);
        }
        return r;
    }
}
