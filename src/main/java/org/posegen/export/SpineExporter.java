package org.posegen.export;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.math.Bounds;
import org.posegen.animation.Ease;
import org.posegen.animation.ResolvedClip;
import org.posegen.io.FileSet;
import org.posegen.io.Json;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;

/**
 * Spine 4.2 JSON export (public format pages spine-json-format and spine-atlas-format): OUT.json,
 * OUT.atlas (libGDX text atlas, one page OUT.png with one region, the whole picture or the parts' atlas) and OUT.png.
 * Bones parent-first with x, y, rotation relative to the parent (y up, degrees counter-clockwise) and
 * their length; one slot per draw-order group, or per body part with parts ({@link SlotPlan}), back
 * to front, each with one weighted mesh attachment of the {@link ExportMesh} in the default skin; one
 * animation per clip with rotate timelines. Spine world coordinates are picture pixels with y negated (x_spine = x_px, y_spine = -y_px).
 */
public final class SpineExporter {
    /** The format version written; Spine runtimes refuse data of another major.minor. */
    public static final String VERSION = "4.2.00";

    private SpineExporter() {
    }

    /** Writes OUT.json (the main file, {@code out}) with OUT.atlas and OUT.png beside it, as one set; returns the files, main last. */
    public static List<Path> write(ExportJob job, Path out) {
        return ExportFormat.SPINE.write(job, out);
    }

    /** Writes OUT.png, OUT.atlas and {@code out} (OUT.json) into the set. */
    static List<Path> write(ExportJob job, Path out, FileSet set) {
        String base = ExportFiles.baseName(out);
        Path atlas = out.resolveSibling(base + ".atlas"), png = out.resolveSibling(base + ".png");
        ExportMesh mesh = ExportMesh.of(job);
        ObjectNode json = skeleton(job, mesh, base);
        set.write(png, ExportTexture.png(mesh));
        set.write(atlas, atlas(png.getFileName().toString(), base, mesh.texture().getWidth(), mesh.texture().getHeight())
                .getBytes(StandardCharsets.UTF_8));
        set.write(out, compact(json));
        return List.of(png, atlas, out);
    }

    /** The atlas text: one page, one region covering it. */
    static String atlas(String page, String region, int w, int h) {
        return page + "\nsize:" + w + "," + h + "\nformat:RGBA8888\nfilter:Linear,Linear\nrepeat:none\npma:false\n"
                + region + "\nbounds:0,0," + w + "," + h + "\n";
    }

    /** The skeleton JSON of {@code mesh}; {@code region} names the atlas region (the whole page) every attachment draws from. */
    static ObjectNode skeleton(ExportJob job, ExportMesh mesh, String region) {
        RiggedCharacter c = job.character();
        SkeletonData rig = c.rig();
        int nb = rig.boneCount();
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        float[] rest = mesh.restPositions();
        double[] box = Bounds.of(rest); // Spine's y is up: y_spine = -y_px
        double minX = box[0], minY = -box[3], maxX = box[2], maxY = -box[1];
        ObjectNode sk = root.putObject("skeleton");
        sk.put("spine", VERSION);
        sk.put("x", round(minX, 2));
        sk.put("y", round(minY, 2));
        sk.put("width", round(maxX - minX, 2));
        sk.put("height", round(maxY - minY, 2));
        if (!job.clips().isEmpty()) {
            sk.put("fps", job.clips().get(0).clip().fps());
        }
        sk.put("images", "./");

        // bones parent-first (the rig's pre-order); Spine's bone index is the position in this list
        BoneFrames setup = BoneFrames.rest(rig);
        int[] spineIndex = new int[nb];
        ArrayNode bones = root.putArray("bones");
        for (int k = 0; k < nb; k++) {
            int b = rig.preorder(k);
            spineIndex[b] = k;
            ObjectNode bone = bones.addObject();
            bone.put("name", rig.bone(b).name());
            if (rig.bone(b).parent() >= 0) {
                bone.put("parent", rig.bone(rig.bone(b).parent()).name());
            }
            bone.put("length", round(rig.bone(b).length(), 4));
            bone.put("x", round(setup.localX(b), 4));
            bone.put("y", round(setup.localY(b), 4));
            bone.put("rotation", round(Math.toDegrees(setup.localAngle(b)), 6));
        }

        List<SlotPlan.Slot> slots = mesh.slots();
        ArrayNode slotArray = root.putArray("slots");
        ObjectNode attachments = f.objectNode();
        InfluenceTable inf = InfluenceTable.of(mesh.weights(), job.maxInfluences());
        float[] uvs = mesh.uvs();
        for (SlotPlan.Slot s : slots) {
            slotArray.addObject().put("name", s.name()).put("bone", rig.bone(s.bone()).name()).put("attachment", s.name());
            SubMesh part = SubMesh.of(mesh.triangles(), s.triangles());
            ObjectNode m = attachments.putObject(s.name()).putObject(s.name());
            m.put("type", "mesh");
            m.put("path", region);
            ArrayNode u = m.putArray("uvs");
            ArrayNode tri = m.putArray("triangles");
            ArrayNode vert = m.putArray("vertices");
            for (int cv : part.vertices()) {
                u.add(uvs[2 * cv]).add(uvs[2 * cv + 1]);
                double x = rest[2 * cv], y = -rest[2 * cv + 1];
                vert.add(inf.count(cv));
                for (int k = 0; k < inf.count(cv); k++) {
                    int b = inf.bone(cv, k);
                    // the vertex in bone b's setup frame: turned back by the bone's angle about its start
                    double dx = x - setup.originX(b), dy = y + setup.originY(b);
                    double a = setup.worldAngle(b), cs = Math.cos(a), sn = Math.sin(a);
                    vert.add(spineIndex[b]).add(round(cs * dx + sn * dy, 4)).add(round(-sn * dx + cs * dy, 4))
                            .add(round(inf.weight(cv, k), 6));
                }
            }
            for (int i : part.triangles()) {
                tri.add(i);
            }
            m.put("hull", part.hull());
            m.put("width", mesh.texture().getWidth());
            m.put("height", mesh.texture().getHeight());
        }
        ObjectNode skin = root.putArray("skins").addObject();
        skin.put("name", "default");
        skin.set("attachments", attachments);

        ObjectNode animations = f.objectNode();
        if (!job.clips().isEmpty()) {
            for (ResolvedClip rc : job.clips()) {
                animations.set(rc.clip().name(), animation(RotationKeys.of(rc), rig));
            }
        } else if (job.poseName() != null) {
            animations.set(job.poseName(), animation(RotationKeys.ofPose(c.skeleton()), rig));
        }
        if (!animations.isEmpty()) {
            root.set("animations", animations);
        }
        return root;
    }

    /** One animation: a rotate timeline per bone that turns, values in degrees relative to the setup rotation. */
    static ObjectNode animation(List<RotationKeys.Key> keys, SkeletonData rig) {
        ObjectNode anim = JsonNodeFactory.instance.objectNode();
        ObjectNode bones = anim.putObject("bones");
        for (int k = 0; k < rig.boneCount(); k++) {
            int b = rig.preorder(k);
            if (RotationKeys.still(keys, b)) {
                continue;
            }
            ArrayNode rotate = bones.putObject(rig.bone(b).name()).putArray("rotate");
            for (int i = 0; i < keys.size(); i++) {
                RotationKeys.Key key = keys.get(i);
                ObjectNode o = rotate.addObject();
                o.put("time", round(key.time(), 6));
                double value = Math.toDegrees(key.value()[b]);
                o.put("value", round(value, 6));
                Ease e = key.ease();
                if (e == null || e.kind() == Ease.Kind.LINEAR) {
                    continue;
                }
                if (e.kind() == Ease.Kind.STEP) {
                    o.put("curve", "stepped");
                    continue;
                }
                RotationKeys.Key next = keys.get(i + 1);
                double t0 = key.time(), dt = next.time() - t0, dv = Math.toDegrees(next.value()[b]) - value;
                double[] p = e.exactBezier();
                o.putArray("curve").add(round(t0 + p[0] * dt, 6)).add(round(value + p[1] * dv, 6))
                        .add(round(t0 + p[2] * dt, 6)).add(round(value + p[3] * dv, 6));
            }
        }
        return anim;
    }

    static byte[] compact(ObjectNode json) {
        try {
            return (Json.mapper().writer().without(SerializationFeature.INDENT_OUTPUT).writeValueAsString(json) + "\n")
                    .getBytes(StandardCharsets.UTF_8);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
    }

    /** {@code x} rounded to {@code decimals} places (shorter files; far below a pixel). */
    static double round(double x, int decimals) {
        double s = Math.pow(10, decimals);
        double r = Math.rint(x * s) / s;
        return r == 0 ? 0 : r; // no -0
    }
}
