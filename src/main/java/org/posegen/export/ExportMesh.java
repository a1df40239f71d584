package org.posegen.export;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.mesh.CanvasMesh;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.Weights;

/**
 * The one mesh an export writes, whatever the format: rest vertex positions in picture pixels (x y
 * per vertex, y down), texture coordinates into {@link #texture()} (0..1, origin top-left), the
 * weight map over these vertices, triangles (three vertex indices each) and the slots
 * ({@link SlotPlan}) in drawing order. Without parts it is the character's canvas over the picture.
 * With parts ({@link ExportJob#parts()}) it is every part's own mesh one after another, part 0's
 * vertices and triangles first, each with its own weights, over a {@link PartAtlas} of the parts'
 * textures (so a part moved away shows what it hid), and one slot per part. Built on the calling
 * thread from the job's character as it is; immutable after.
 */
public final class ExportMesh {
    private final float[] rest;
    private final float[] uvs;
    private final Weights weights;
    private final int[] triangles;
    private final List<SlotPlan.Slot> slots;
    private final BufferedImage texture;
    private final PartedCharacter parts;
    private final RiggedCharacter character;

    private ExportMesh(RiggedCharacter character, PartedCharacter parts, float[] rest, float[] uvs, Weights weights,
                       int[] triangles, List<SlotPlan.Slot> slots, BufferedImage texture) {
        this.character = character;
        this.parts = parts;
        this.rest = rest;
        this.uvs = uvs;
        this.weights = weights;
        this.triangles = triangles;
        this.slots = List.copyOf(slots);
        this.texture = texture;
    }

    /** The mesh of a job: its parts when it has them, else its character's canvas. */
    public static ExportMesh of(ExportJob job) {
        RiggedCharacter c = job.character();
        if (job.parts() == null) {
            CanvasMesh m = c.mesh();
            return new ExportMesh(c, null, m.restPositions(), m.uvs(), c.weights(), m.triangles(), SlotPlan.of(c), c.picture());
        }
        PartedCharacter pc = job.parts();
        PartAtlas atlas = PartAtlas.of(pc);
        int n = pc.partCount(), nb = c.rig().boneCount();
        int vertices = 0, tris = 0;
        for (int p = 0; p < n; p++) {
            vertices += pc.mesh(p).vertexCount();
            tris += pc.mesh(p).triangleCount();
        }
        float[] rest = new float[2 * vertices], uvs = new float[2 * vertices], w = new float[vertices * nb];
        int[] triangles = new int[3 * tris];
        int[] firstTriangle = new int[n];
        double pw = atlas.page().getWidth(), ph = atlas.page().getHeight();
        int v0 = 0, t0 = 0;
        for (int p = 0; p < n; p++) {
            CanvasMesh m = pc.mesh(p);
            float[] r = m.restPositions();
            System.arraycopy(r, 0, rest, 2 * v0, r.length);
            for (int v = 0; v < m.vertexCount(); v++) {
                uvs[2 * (v0 + v)] = (float) ((r[2 * v] + atlas.offsetX(p)) / pw);
                uvs[2 * (v0 + v) + 1] = (float) ((r[2 * v + 1] + atlas.offsetY(p)) / ph);
            }
            float[] pwts = pc.weights(p).values();
            System.arraycopy(pwts, 0, w, v0 * nb, pwts.length);
            int[] mt = m.triangles();
            for (int i = 0; i < mt.length; i++) {
                triangles[3 * t0 + i] = mt[i] + v0;
            }
            firstTriangle[p] = t0;
            v0 += m.vertexCount();
            t0 += m.triangleCount();
        }
        Weights weights = new Weights(vertices, nb, w);
        return new ExportMesh(c, pc, rest, uvs, weights, triangles, SlotPlan.of(pc, triangles, weights, firstTriangle),
                atlas.page());
    }

    /** Rest positions, x y per vertex in picture pixels; do not modify. */
    public float[] restPositions() {
        return rest;
    }

    /** Texture coordinates into {@link #texture()}, u v per vertex; do not modify. */
    public float[] uvs() {
        return uvs;
    }

    public int vertexCount() {
        return rest.length / 2;
    }

    /** The weights over this mesh's vertices (rig bone order). */
    public Weights weights() {
        return weights;
    }

    /** Vertex indices, three per triangle; do not modify. */
    public int[] triangles() {
        return triangles;
    }

    /** The slots, back to front. */
    public List<SlotPlan.Slot> slots() {
        return slots;
    }

    /** Every triangle in drawing order: the slots' triangles, back to front. */
    public int[] triangleOrder() {
        int n = 0;
        for (SlotPlan.Slot s : slots) {
            n += s.triangles().length;
        }
        int[] out = new int[n];
        int i = 0;
        for (SlotPlan.Slot s : slots) {
            System.arraycopy(s.triangles(), 0, out, i, s.triangles().length);
            i += s.triangles().length;
        }
        return out;
    }

    /** The texture (straight alpha): the picture, or the parts' atlas. */
    public BufferedImage texture() {
        return texture;
    }

    /** True when the mesh is the character's parts. */
    public boolean parted() {
        return parts != null;
    }

    /**
     * Posegen's own deformed positions of these vertices for the character's current pose (x y per
     * vertex, picture pixels; the parts deformed first when there are parts): what an engine should
     * show. A new array.
     */
    public float[] posedPositions() {
        if (parts == null) {
            character.deform();
            return character.positions().clone();
        }
        parts.deform();
        float[] out = new float[rest.length];
        int o = 0;
        for (int p = 0; p < parts.partCount(); p++) {
            float[] q = parts.positions(p);
            System.arraycopy(q, 0, out, o, q.length);
            o += q.length;
        }
        return out;
    }
}
