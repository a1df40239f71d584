package org.posegen.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.UnsureJoint;

/**
 * A project's {@code "unsure"} list in JSON: the joints an automatic fit was unsure of and the user
 * has not moved yet, each {@code {"bone": NAME, "at": "end"|"start", "point": [x, y]}} (picture
 * pixels), so the editor marks them again when the project is reopened. Stateless.
 */
final class UnsureJoints {
    /** At most this many entries (a rig's bone ends; more is not a project this program wrote). */
    static final int MAX = 4096;
    private static final List<String> FIELDS = List.of("bone", "at", "point");
    /** Pixels within which a bone's start and its parent's end are one joint. */
    private static final double SAME_POINT = 1e-3;

    private UnsureJoints() {
    }

    /**
     * The list in {@code n} (null or JSON null: none), each naming a bone of {@code rig}.
     *
     * @throws InputException naming the file and the entry that is wrong
     */
    static List<UnsureJoint> parse(Path file, JsonNode n, SkeletonData rig) {
        if (n == null || n.isNull()) {
            return List.of();
        }
        if (!n.isArray()) {
            throw new InputException(file, "\"unsure\" must be a list of joints to check, got " + Json.brief(n));
        }
        if (n.size() > MAX) {
            throw new InputException(file, "\"unsure\" lists " + n.size() + " joints, more than " + MAX);
        }
        List<UnsureJoint> r = new ArrayList<>();
        for (int i = 0; i < n.size(); i++) {
            JsonNode e = n.get(i);
            String ctx = "unsure[" + i + "]: ";
            if (!e.isObject()) {
                throw new InputException(file, ctx + "must be an object with \"bone\", \"at\" and \"point\", got " + Json.brief(e));
            }
            Json.onlyFields(file, e, FIELDS, ctx);
            JsonNode bone = Json.field(file, e, "bone", ctx);
            if (!bone.isTextual() || rig.indexOf(bone.asText()) < 0) {
                throw new InputException(file, ctx + "\"bone\" must name a bone of the project's rig, got " + Json.brief(bone));
            }
            String at = Json.field(file, e, "at", ctx).asText();
            if (!at.equals("end") && !at.equals("start")) {
                throw new InputException(file, ctx + "\"at\" must be end or start, got " + Json.brief(e.get("at")));
            }
            double[] p = Json.point(file, Json.field(file, e, "point", ctx), ctx + "\"point\"");
            double max = SkeletonData.MAX_COORDINATE;
            if (!(Math.abs(p[0]) <= max) || !(Math.abs(p[1]) <= max)) {
                throw new InputException(file, ctx + "\"point\" must be finite numbers within " + (long) max
                        + " pixels of the picture's corner, as the rig's joints are, got " + Json.brief(e.get("point")));
            }
            UnsureJoint j = new UnsureJoint(bone.asText(), at.equals("start"), p[0], p[1]);
            long key = joint(rig, j);
            for (int k = 0; k < r.size(); k++) {
                if (joint(rig, r.get(k)) == key) {
                    UnsureJoint o = r.get(k);
                    String same = o.bone().equals(j.bone()) && o.start() == j.start() ? ""
                            : " as the " + (o.start() ? "start" : "end") + " of '" + o.bone() + "', the same joint";
                    throw new InputException(file, ctx + "the " + at + " of '" + j.bone() + "' is listed twice (also unsure[" + k
                            + "]" + same + ")");
                }
            }
            r.add(j);
        }
        return r;
    }

    /**
     * Which point of the rig {@code j} names, as a number equal for two names of one joint: the start
     * of a bone that begins where its parent ends is that parent's end (an elbow is the end of the upper
     * arm and the start of the forearm).
     */
    private static long joint(SkeletonData rig, UnsureJoint j) {
        int b = rig.indexOf(j.bone());
        if (j.start()) {
            BoneData d = rig.bone(b);
            if (d.parent() >= 0) {
                BoneData p = rig.bone(d.parent());
                if (Math.hypot(d.startX() - p.endX(), d.startY() - p.endY()) <= SAME_POINT) {
                    return 2L * d.parent() + 1;
                }
            }
            return 2L * b;
        }
        return 2L * b + 1;
    }

    /** The JSON list of {@code joints}. */
    static ArrayNode toJson(List<UnsureJoint> joints) {
        ArrayNode a = Json.mapper().createArrayNode();
        for (UnsureJoint j : joints) {
            ObjectNode o = a.addObject();
            o.put("bone", j.bone());
            o.put("at", j.start() ? "start" : "end");
            o.putArray("point").add(j.x()).add(j.y());
        }
        return a;
    }
}
