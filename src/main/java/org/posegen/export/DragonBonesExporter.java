package org.posegen.export;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.math.Bounds;
import org.posegen.animation.Ease;
import org.posegen.animation.ResolvedClip;
import org.posegen.io.FileSet;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;

/**
 * DragonBones 5.5 JSON export (format document dragonbones_json_format_5.5.md, DragonBones/Tools):
 * OUT_ske.json (one armature), OUT_tex.json (texture atlas, one SubTexture: the whole picture) and
 * OUT_tex.png. Coordinates are picture pixels with y down, so a positive rotation turns clockwise on
 * screen; bones parent-first with their transform relative to the parent (skX = skY = rotation in
 * degrees); one slot per draw-order group, or per body part with parts ({@link SlotPlan}), with one
 * weighted mesh display of the {@link ExportMesh}
 * (slotPose the identity, so vertices are armature pixels; bonePose each bone's setup matrix).
 * Animations: one per clip, a rotateFrame timeline per bone turning, durations in frames at the
 * clip's frame rate, {@code tweenEasing} 0 (linear), a {@code curve}, or neither (hold) per frame.
 * Keys off the frame grid, or any turn of half a revolution or more between keys (which DragonBones
 * would take the short way round), are baked: one linear frame per clip frame.
 */
public final class DragonBonesExporter {
    private DragonBonesExporter() {
    }

    /** Writes STEM_ske.json ({@code out}) with STEM_tex.json and STEM_tex.png, as one set; returns the files, main last. */
    public static List<Path> write(ExportJob job, Path out) {
        return ExportFormat.DRAGONBONES.write(job, out);
    }

    /** Writes STEM_tex.png, STEM_tex.json and {@code out} (STEM_ske.json) into the set. */
    static List<Path> write(ExportJob job, Path out, FileSet set) {
        List<Path> files = ExportFormat.DRAGONBONES.files(out);
        Path png = files.get(0), tex = files.get(1);
        String stem = png.getFileName().toString().replaceAll("_tex\\.png$", "");
        ExportMesh mesh = ExportMesh.of(job);
        int w = mesh.texture().getWidth(), h = mesh.texture().getHeight();
        ObjectNode atlas = JsonNodeFactory.instance.objectNode();
        atlas.put("name", stem);
        atlas.put("imagePath", png.getFileName().toString());
        atlas.put("width", w);
        atlas.put("height", h);
        atlas.putArray("SubTexture").addObject().put("name", stem).put("x", 0).put("y", 0).put("width", w).put("height", h);
        set.write(png, ExportTexture.png(mesh));
        set.write(tex, SpineExporter.compact(atlas));
        set.write(out, SpineExporter.compact(skeleton(job, mesh, stem)));
        return List.of(png, tex, out);
    }

    /** The skeleton JSON of {@code mesh}; {@code texture} names the SubTexture (the whole page) every display draws. */
    static ObjectNode skeleton(ExportJob job, ExportMesh mesh, String texture) {
        RiggedCharacter c = job.character();
        SkeletonData rig = c.rig();
        int nb = rig.boneCount();
        JsonNodeFactory f = JsonNodeFactory.instance;
        int frameRate = frameRate(job.clips());
        ObjectNode root = f.objectNode();
        root.put("name", texture);
        root.put("version", "5.5");
        root.put("compatibleVersion", "5.5");
        root.put("frameRate", frameRate);
        ObjectNode arm = root.putArray("armature").addObject();
        arm.put("name", rig.name());
        arm.put("type", "Armature");
        arm.put("frameRate", frameRate);
        float[] rest = mesh.restPositions();
        double[] box = Bounds.of(rest);
        double minX = box[0], minY = box[1], maxX = box[2], maxY = box[3];
        arm.putObject("aabb").put("x", r(minX, 2)).put("y", r(minY, 2)).put("width", r(maxX - minX, 2)).put("height", r(maxY - minY, 2));

        BoneFrames setup = BoneFrames.rest(rig);
        int[] index = new int[nb];
        ArrayNode bones = arm.putArray("bone");
        for (int k = 0; k < nb; k++) {
            int b = rig.preorder(k);
            index[b] = k;
            ObjectNode bone = bones.addObject();
            bone.put("name", rig.bone(b).name());
            if (rig.bone(b).parent() >= 0) {
                bone.put("parent", rig.bone(rig.bone(b).parent()).name());
            }
            bone.put("length", r(rig.bone(b).length(), 4));
            double deg = r(-Math.toDegrees(setup.localAngle(b)), 6);
            bone.putObject("transform").put("x", r(setup.localX(b), 4)).put("y", r(-setup.localY(b), 4))
                    .put("skX", deg).put("skY", deg);
        }

        List<SlotPlan.Slot> slots = mesh.slots();
        ArrayNode slotArray = arm.putArray("slot");
        ArrayNode skinSlots = f.arrayNode();
        InfluenceTable inf = InfluenceTable.of(mesh.weights(), job.maxInfluences());
        float[] uvs = mesh.uvs();
        for (SlotPlan.Slot s : slots) {
            slotArray.addObject().put("name", s.name()).put("parent", rig.bone(s.bone()).name()).put("displayIndex", 0);
            SubMesh part = SubMesh.of(mesh.triangles(), s.triangles());
            ObjectNode d = f.objectNode();
            d.put("name", texture); // the SubTexture it draws (runtimes look a texture up by the display's path or name)
            d.put("type", "mesh");
            d.put("path", texture);
            d.put("width", mesh.texture().getWidth());
            d.put("height", mesh.texture().getHeight());
            ArrayNode vert = d.putArray("vertices"), u = d.putArray("uvs"), tri = d.putArray("triangles"), wts = d.putArray("weights");
            boolean[] used = new boolean[nb];
            for (int cv : part.vertices()) {
                vert.add(r(rest[2 * cv], 4)).add(r(rest[2 * cv + 1], 4));
                u.add(uvs[2 * cv]).add(uvs[2 * cv + 1]);
                wts.add(inf.count(cv));
                for (int k = 0; k < inf.count(cv); k++) {
                    wts.add(index[inf.bone(cv, k)]).add(r(inf.weight(cv, k), 6));
                    used[inf.bone(cv, k)] = true;
                }
            }
            for (int i : part.triangles()) {
                tri.add(i);
            }
            d.putArray("slotPose").add(1).add(0).add(0).add(1).add(0).add(0);
            ArrayNode pose = d.putArray("bonePose");
            for (int k = 0; k < nb; k++) {
                int b = rig.preorder(k);
                if (used[b]) { // the bone's setup matrix in armature pixels: a b c d tx ty (x' = a x + c y + tx)
                    double a = -setup.worldAngle(b), cs = Math.cos(a), sn = Math.sin(a);
                    pose.add(k).add(r(cs, 8)).add(r(sn, 8)).add(r(-sn, 8)).add(r(cs, 8))
                            .add(r(setup.originX(b), 4)).add(r(setup.originY(b), 4));
                }
            }
            ObjectNode slotSkin = skinSlots.addObject();
            slotSkin.put("name", s.name());
            slotSkin.putArray("display").add(d);
        }
        ObjectNode skin = arm.putArray("skin").addObject();
        skin.put("name", "");
        skin.set("slot", skinSlots);

        ArrayNode animations = f.arrayNode();
        for (ResolvedClip rc : job.clips()) {
            animations.add(animation(rc, frameRate));
        }
        if (job.clips().isEmpty() && job.poseName() != null) {
            animations.add(animation(job.poseName(), RotationKeys.ofPose(c.skeleton()), rig, 1, 1, frameRate));
        }
        if (!animations.isEmpty()) {
            arm.set("animation", animations);
            arm.putArray("defaultActions").addObject().put("gotoAndPlay", animations.get(0).get("name").asText());
        }
        return root;
    }

    /** Most frames per second written: Posegen's own limit for a clip. */
    static final int MAX_FRAME_RATE = 240;

    /**
     * The armature's one frame rate for all its animations: the least common multiple of the clips'
     * (whole) frame rates when that is at most {@value #MAX_FRAME_RATE}, so every clip's frames fall on
     * whole DragonBones frames; else the first clip's; 24 without clips.
     */
    static int frameRate(List<ResolvedClip> clips) {
        if (clips.isEmpty()) {
            return 24;
        }
        int first = (int) Math.max(1, Math.round(clips.get(0).clip().fps()));
        long lcm = 1;
        for (ResolvedClip rc : clips) {
            double fps = rc.clip().fps();
            if (fps != Math.rint(fps) || fps < 1) {
                return first;
            }
            long f = (long) fps;
            lcm = lcm / gcd(lcm, f) * f;
            if (lcm > MAX_FRAME_RATE) {
                return first;
            }
        }
        return (int) lcm;
    }

    private static long gcd(long a, long b) {
        return b == 0 ? a : gcd(b, a % b);
    }

    /** One clip: its keys when they fall on whole frames and no bone turns half a revolution between two, else every frame baked. */
    static ObjectNode animation(ResolvedClip rc, int frameRate) {
        SkeletonData rig = rc.rig();
        List<RotationKeys.Key> keys = RotationKeys.of(rc);
        boolean keyed = true;
        for (int i = 0; i < keys.size() && keyed; i++) {
            double fr = keys.get(i).time() * frameRate;
            keyed = Math.abs(fr - Math.rint(fr)) < 1e-6;
            for (int b = 0; b < rig.boneCount() && keyed && i + 1 < keys.size(); b++) {
                keyed = Math.abs(keys.get(i + 1).value()[b] - keys.get(i).value()[b]) < Math.PI - 1e-6;
            }
        }
        if (!keyed) {
            keys = baked(rc, keys, frameRate);
        }
        int duration = (int) Math.round(rc.clip().duration() * frameRate);
        return animation(rc.clip().name(), keys, rig, duration, rc.clip().loop() ? 0 : 1, frameRate);
    }

    /** The clip sampled at every frame (linear between frames, held through step keys), values unwrapped frame to frame. */
    static List<RotationKeys.Key> baked(ResolvedClip rc, List<RotationKeys.Key> keys, int frameRate) {
        SkeletonData rig = rc.rig();
        double[] restLocal = RotationKeys.restLocal(rig);
        int frames = (int) Math.round(rc.clip().duration() * frameRate);
        List<RotationKeys.Key> out = new ArrayList<>();
        double[] prev = null;
        for (int i = 0; i <= frames; i++) {
            double t = i == frames ? rc.clip().duration() : (double) i / frameRate;
            // at the end, the last key's own pose (a looping clip's sample there would be time 0's)
            double[] a = i == frames ? rc.keyAngles(rc.keyCount() - 1) : rc.sample(t);
            double[] v = new double[rig.boneCount()];
            for (int b = 0; b < v.length; b++) {
                int p = rig.bone(b).parent();
                double x = (p < 0 ? a[b] : a[b] - a[p]) - restLocal[b];
                v[b] = prev == null ? RotationKeys.wrap(x) : prev[b] + RotationKeys.wrap(x - prev[b]);
            }
            Ease e = i == frames ? null : GltfAnimation.holdsAt(rc, t) ? Ease.STEP : Ease.LINEAR;
            out.add(new RotationKeys.Key(t, v, e));
            prev = v;
        }
        return out;
    }

    private static ObjectNode animation(String name, List<RotationKeys.Key> keys, SkeletonData rig, int duration, int playTimes,
                                        int frameRate) {
        ObjectNode anim = JsonNodeFactory.instance.objectNode();
        anim.put("name", name);
        anim.put("duration", duration);
        anim.put("playTimes", playTimes);
        ArrayNode timelines = anim.putArray("bone");
        int n = keys.size();
        for (int k = 0; k < rig.boneCount(); k++) {
            int b = rig.preorder(k);
            if (RotationKeys.still(keys, b)) {
                continue;
            }
            ObjectNode tl = timelines.addObject();
            tl.put("name", rig.bone(b).name());
            ArrayNode frames = tl.putArray("rotateFrame");
            for (int i = 0; i < n; i++) {
                RotationKeys.Key key = keys.get(i);
                ObjectNode fr = frames.addObject();
                int start = frameOf(key.time(), frameRate, duration);
                int end = i + 1 < n ? frameOf(keys.get(i + 1).time(), frameRate, duration) : duration;
                fr.put("duration", end - start); // the last key's is 0 (a one-key pose holds for the animation)
                Ease e = key.ease();
                if (e != null && e.kind() == Ease.Kind.LINEAR) {
                    fr.put("tweenEasing", 0);
                } else if (e != null && e.kind() != Ease.Kind.STEP) {
                    double[] p = e.exactBezier();
                    fr.putArray("curve").add(r(p[0], 8)).add(r(p[1], 8)).add(r(p[2], 8)).add(r(p[3], 8));
                }
                fr.put("rotate", r(-Math.toDegrees(key.value()[b]), 6));
            }
        }
        return anim;
    }

    /** A key's frame number at the frame rate, at most the duration. */
    private static int frameOf(double time, int frameRate, int duration) {
        return (int) Math.min(duration, Math.round(time * frameRate));
    }

    private static double r(double x, int decimals) {
        return SpineExporter.round(x, decimals);
    }
}
