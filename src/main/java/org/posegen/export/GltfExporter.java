package org.posegen.export;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.posegen.animation.ResolvedClip;
import org.posegen.io.FileSet;
import org.posegen.io.Json;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;

/**
 * glTF 2.0 export: one skinned, indexed triangle mesh (the {@link ExportMesh}: the canvas over the
 * picture, or every body part's mesh over the parts' atlas) (unlit, alpha-blended, double-sided), one node per bone parented as the rig, a skin over the bone nodes in
 * rig order, and one animation per clip (a rotation channel per moving bone, sampled at the clip's
 * frame rate). 1 glTF unit = 100 picture pixels, x right, y up, z = 0. Triangles are indexed in
 * Posegen's draw order (with parts: part after part, back to front), so a renderer drawing in index
 * order puts the same parts in front.
 */
public final class GltfExporter {
    /** glTF units per picture pixel. */
    public static final double UNITS_PER_PIXEL = 0.01;
    private static final String GENERATOR = "Posegen 0.1";

    private GltfExporter() {
    }

    /** A built asset: the JSON, the binary buffer, and the picture as PNG (embedded in the buffer for GLB). */
    record Asset(ObjectNode json, byte[] bin, byte[] png) {
    }

    /** Writes {@code out} (X.gltf) with X.bin and X.png beside it, as one set; returns the files written, main file last. */
    public static List<Path> writeGltf(ExportJob job, Path out) {
        return ExportFormat.GLTF.write(job, out);
    }

    /** Writes {@code out} as one binary .glb with the picture embedded; returns the file written. */
    public static List<Path> writeGlb(ExportJob job, Path out) {
        return ExportFormat.GLB.write(job, out);
    }

    /** Writes X.png, X.bin and {@code out} (X.gltf) into the set. */
    static List<Path> writeGltf(ExportJob job, Path out, FileSet set) {
        String base = ExportFiles.baseName(out);
        Path bin = out.resolveSibling(base + ".bin"), png = out.resolveSibling(base + ".png");
        Asset a = build(job, false, ExportFiles.uri(bin.getFileName().toString()), ExportFiles.uri(png.getFileName().toString()));
        set.write(png, a.png());
        set.write(bin, a.bin());
        set.write(out, Json.bytes(a.json()));
        return List.of(png, bin, out);
    }

    /** The .glb bytes of a job. */
    public static byte[] glb(ExportJob job) {
        Asset a = build(job, true, null, null);
        byte[] json;
        try {
            json = Json.mapper().writer().without(SerializationFeature.INDENT_OUTPUT).writeValueAsBytes(a.json());
        } catch (JsonProcessingException e) {
            throw new IllegalStateException(e);
        }
        int jsonLen = pad4(json.length), binLen = a.bin().length;
        int total = 12 + 8 + jsonLen + 8 + binLen;
        ByteBuffer b = ByteBuffer.allocate(total).order(ByteOrder.LITTLE_ENDIAN);
        b.putInt(0x46546C67).putInt(2).putInt(total);
        b.putInt(jsonLen).putInt(0x4E4F534A).put(json);
        for (int i = json.length; i < jsonLen; i++) {
            b.put((byte) ' ');
        }
        b.putInt(binLen).putInt(0x004E4942).put(a.bin());
        return b.array();
    }

    static Asset build(ExportJob job, boolean embedImage, String binUri, String pngUri) {
        RiggedCharacter c = job.character();
        SkeletonData rig = c.rig();
        ExportMesh mesh = ExportMesh.of(job);
        int nb = rig.boneCount(), nv = mesh.vertexCount();
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        root.putObject("asset").put("version", "2.0").put("generator", GENERATOR);
        root.putArray("extensionsUsed").add("KHR_materials_unlit");
        root.put("scene", 0);
        GltfBuffers buf = new GltfBuffers();

        // the mesh: rest positions (y flipped), picture uvs, weights, triangles in draw order
        float[] rest = mesh.restPositions();
        float[] pos = new float[3 * nv];
        for (int v = 0; v < nv; v++) {
            pos[3 * v] = (float) (rest[2 * v] * UNITS_PER_PIXEL);
            pos[3 * v + 1] = (float) (-rest[2 * v + 1] * UNITS_PER_PIXEL);
        }
        ObjectNode attributes = f.objectNode();
        attributes.put("POSITION", buf.floats(pos, "VEC3", GltfBuffers.ARRAY_BUFFER, true));
        attributes.put("TEXCOORD_0", buf.floats(mesh.uvs().clone(), "VEC2", GltfBuffers.ARRAY_BUFFER, false));
        InfluenceTable inf = InfluenceTable.of(mesh.weights(), job.maxInfluences());
        int sets = (inf.slots() + 3) / 4;
        for (int s = 0; s < sets; s++) {
            int[] joints = new int[4 * nv];
            float[] weights = new float[4 * nv];
            for (int v = 0; v < nv; v++) {
                for (int k = 0; k < 4; k++) {
                    int slot = 4 * s + k;
                    if (slot < inf.slots() && slot < inf.count(v)) {
                        joints[4 * v + k] = inf.bone(v, slot);
                        weights[4 * v + k] = inf.weight(v, slot);
                    }
                }
            }
            attributes.put("JOINTS_" + s, buf.unsigned(joints, "VEC4", GltfBuffers.ARRAY_BUFFER, nb - 1, true));
            attributes.put("WEIGHTS_" + s, buf.floats(weights, "VEC4", GltfBuffers.ARRAY_BUFFER, false));
        }
        int[] tris = mesh.triangles();
        int[] order = mesh.triangleOrder();
        int[] indices = new int[3 * order.length];
        for (int i = 0; i < order.length; i++) {
            System.arraycopy(tris, 3 * order[i], indices, 3 * i, 3);
        }
        int indexAccessor = buf.unsigned(indices, "SCALAR", GltfBuffers.ELEMENT_ARRAY_BUFFER, nv - 1, false);
        ObjectNode prim = f.objectNode();
        prim.set("attributes", attributes);
        prim.put("indices", indexAccessor);
        prim.put("material", 0);
        prim.put("mode", 4);
        ObjectNode meshNode = root.putArray("meshes").addObject();
        meshNode.put("name", job.name());
        meshNode.putArray("primitives").add(prim);

        // the picture: unlit, blended, both sides
        ObjectNode material = root.putArray("materials").addObject();
        material.put("name", job.name());
        ObjectNode pbr = material.putObject("pbrMetallicRoughness");
        pbr.putObject("baseColorTexture").put("index", 0);
        pbr.put("metallicFactor", 0.0);
        pbr.put("roughnessFactor", 1.0);
        material.put("alphaMode", "BLEND");
        material.put("doubleSided", true);
        material.putObject("extensions").putObject("KHR_materials_unlit");
        root.putArray("samplers").addObject().put("magFilter", 9729).put("minFilter", 9729)
                .put("wrapS", 33071).put("wrapT", 33071);
        root.putArray("textures").addObject().put("sampler", 0).put("source", 0);
        byte[] png = ExportTexture.png(mesh);
        ObjectNode image = root.putArray("images").addObject();
        if (embedImage) {
            image.put("bufferView", buf.view(png, 0));
            image.put("mimeType", "image/png");
        } else {
            image.put("uri", pngUri);
        }

        // the bones: nodes 0..nb-1 in rig order, the skinned mesh node after them
        ArrayNode nodes = root.putArray("nodes");
        BoneFrames pose = BoneFrames.of(c.skeleton());
        for (int b = 0; b < nb; b++) {
            ObjectNode n = nodes.addObject();
            n.put("name", rig.bone(b).name());
            ArrayNode children = f.arrayNode();
            for (int ch = 0; ch < nb; ch++) {
                if (rig.bone(ch).parent() == b) {
                    children.add(ch);
                }
            }
            if (!children.isEmpty()) {
                n.set("children", children);
            }
            n.putArray("translation").add(pose.localX(b) * UNITS_PER_PIXEL).add(pose.localY(b) * UNITS_PER_PIXEL).add(0.0);
            putRotation(n.putArray("rotation"), pose.localAngle(b));
        }
        ObjectNode character = nodes.addObject();
        character.put("name", job.name());
        character.put("mesh", 0);
        character.put("skin", 0);
        root.putArray("scenes").addObject().put("name", job.name()).putArray("nodes").add(rig.root()).add(nb);

        BoneFrames restFrames = BoneFrames.rest(rig);
        float[] ibm = new float[16 * nb];
        for (int b = 0; b < nb; b++) {
            double a = restFrames.worldAngle(b), cs = Math.cos(a), sn = Math.sin(a);
            double ox = restFrames.originX(b) * UNITS_PER_PIXEL, oy = -restFrames.originY(b) * UNITS_PER_PIXEL;
            int o = 16 * b; // column-major inverse of translate(o) * rotateZ(a)
            ibm[o] = (float) cs;
            ibm[o + 1] = (float) -sn;
            ibm[o + 4] = (float) sn;
            ibm[o + 5] = (float) cs;
            ibm[o + 10] = 1;
            ibm[o + 12] = (float) -(cs * ox + sn * oy);
            ibm[o + 13] = (float) -(-sn * ox + cs * oy);
            ibm[o + 15] = 1;
        }
        ObjectNode skin = root.putArray("skins").addObject();
        skin.put("name", job.name());
        skin.put("inverseBindMatrices", buf.floats(ibm, "MAT4", 0, false));
        skin.put("skeleton", rig.root());
        ArrayNode joints = skin.putArray("joints");
        for (int b = 0; b < nb; b++) {
            joints.add(b);
        }

        if (!job.clips().isEmpty()) {
            ArrayNode animations = root.putArray("animations");
            for (ResolvedClip clip : job.clips()) {
                GltfAnimation.add(animations, buf, clip, rig, pose);
            }
        }
        byte[] bin = buf.bytes();
        ObjectNode buffer = root.putArray("buffers").addObject();
        buffer.put("byteLength", bin.length);
        if (!embedImage) {
            buffer.put("uri", binUri);
        }
        root.set("bufferViews", buf.bufferViews);
        root.set("accessors", buf.accessors);
        return new Asset(root, bin, png);
    }

    /** A rotation by {@code radians} about +z as a unit quaternion x, y, z, w. */
    static void putRotation(ArrayNode q, double radians) {
        double h = 0.5 * radians;
        q.add(0.0).add(0.0).add(Math.sin(h)).add(Math.cos(h));
    }

    private static int pad4(int n) {
        return (n + 3) & ~3;
    }
}
