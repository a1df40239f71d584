package org.posegen.parts;

import java.awt.image.BufferedImage;

import org.posegen.math.Geometry;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.Deformer;
import org.posegen.skinning.DrawOrder;
import org.posegen.skinning.Influences;
import org.posegen.skinning.Weights;

/**
 * A bound character cut into parts: one canvas mesh per part over the part's own texture (its
 * pixels plus what it hides under the parts in front of it, see {@link PartLayers}), so the arm's
 * triangles share no vertex with the torso's. A part's mesh is the picture's grid over the part's
 * box, its texture cropped to that box: memory and time grow with the parts' areas. Each part's vertices are skinned by the character's
 * weights restricted to the part's own bones, plus, near a joint, the bones of the part on the other
 * side of it by the joint's {@link PartMap#bandShare band share}: moving the arm cannot move the
 * torso away from the shoulder, while a shoulder or an elbow still blends, both sides of the joint
 * taking the same weights within the band so the joint does not open; above a leg's joint the leg's
 * weights pass to the hip ({@link LegHinge}), and the back leg's cloth between the legs takes the
 * front leg's bones too ({@link #crotchShare}); a garment drawn round both legs (a skirt) takes
 * the same weights in every part it is cut into, smooth by position ({@link JoinedLegs}). Parts are drawn from back
 * to front by {@link PartGroups#drawOrder()}, each part's triangles in its bones' draw order.
 *
 * <p>Poses are set on the character's skeleton; {@link #deform()} moves every part. Not thread-safe.
 */
public final class PartedCharacter {
    /**
     * Part textures start at picture pixels that are multiples of this: the first four mipmap
     * levels of a part's texture then average the same pixels as those of the whole picture.
     */
    public static final int TEXTURE_ALIGN = 16;
    /** Distance from a part's own pixels, in pixels, over which its cloth between the legs comes to follow the front leg fully. */
    static final double CROTCH_RAMP = 8;
    private final RiggedCharacter character;
    private final PartMap map;
    private final PartLayers layers;
    private final CanvasMesh[] meshes;
    private final Weights[] weights;
    private final Influences[] influences;
    private final Deformer[] deformers;
    private final float[][] positions;
    private final int[][] triangleOrders;
    private final BufferedImage[] textures;
    private final int[] textureX;
    private final int[] textureY;
    private final int[][] joined;
    private final LegHinge hinge;

    private PartedCharacter(RiggedCharacter c, PartMap map, PartLayers layers) {
        this.character = c;
        this.map = map;
        this.layers = layers;
        int n = map.partCount();
        meshes = new CanvasMesh[n];
        weights = new Weights[n];
        influences = new Influences[n];
        deformers = new Deformer[n];
        positions = new float[n][];
        triangleOrders = new int[n][];
        textures = new BufferedImage[n];
        textureX = new int[n];
        textureY = new int[n];
        joined = joined(map.groups());
        hinge = LegHinge.of(map, layers);
        CanvasMesh full = c.mesh();
        int w = map.width(), h = map.height();
        int[] fullVertexOfGrid = new int[(full.columns() + 1) * (full.rows() + 1)];
        java.util.Arrays.fill(fullVertexOfGrid, -1);
        int[] gi = full.gridIndex();
        for (int v = 0; v < gi.length; v++) {
            fullVertexOfGrid[gi[v]] = v;
        }
        for (int p = 0; p < n; p++) {
            int[] tex = layers.texture(p);
            int bw = layers.boxWidth(p), bh = layers.boxHeight(p);
            byte[] alpha = new byte[tex.length];
            for (int i = 0; i < alpha.length; i++) {
                alpha[i] = (byte) (tex[i] >>> 24);
            }
            CanvasMesh m = CanvasBuilder.build(w, h, full.columns(), full.rows(), alpha, layers.boxX(p), layers.boxY(p), bw, bh);
            meshes[p] = m;
            positions[p] = m.restPositions().clone();
            weights[p] = partWeights(p, m, fullVertexOfGrid);
            influences[p] = Influences.of(weights[p]);
            deformers[p] = new Deformer(c.rig().boneCount(), c.settings().blend());
            triangleOrders[p] = DrawOrder.triangleOrder(m.triangles(), weights[p], c.rig());
            textures[p] = crop(p, m, w, h);
        }
        deform();
    }

    /**
     * Part p's texture cropped to the box of its mesh grown by one pixel (what the texture filter
     * reads), its corner moved out to a multiple of {@link #TEXTURE_ALIGN} pixels (so the first
     * mipmap levels average the same pixels as the whole picture's) and kept within the picture;
     * 1 x 1 transparent for a part with no triangle. Sets the texture's place.
     */
    private BufferedImage crop(int p, CanvasMesh m, int w, int h) {
        if (m.triangleCount() == 0) {
            return new BufferedImage(1, 1, BufferedImage.TYPE_INT_ARGB);
        }
        double[] r = org.posegen.math.Bounds.of(m.restPositions());
        int x0 = Math.max(0, (int) Math.floor(r[0]) - 1) / TEXTURE_ALIGN * TEXTURE_ALIGN;
        int y0 = Math.max(0, (int) Math.floor(r[1]) - 1) / TEXTURE_ALIGN * TEXTURE_ALIGN;
        int x1 = Math.min(w, ceilAligned((int) Math.ceil(r[2]) + 1)), y1 = Math.min(h, ceilAligned((int) Math.ceil(r[3]) + 1));
        int cw = x1 - x0, ch = y1 - y0;
        int[] px = new int[cw * ch];
        int bx = layers.boxX(p), by = layers.boxY(p), bw = layers.boxWidth(p), bh = layers.boxHeight(p);
        int[] tex = layers.texture(p);
        for (int y = Math.max(by, y0); y < Math.min(by + bh, y1); y++) {
            for (int x = Math.max(bx, x0); x < Math.min(bx + bw, x1); x++) {
                px[(y - y0) * cw + x - x0] = tex[(y - by) * bw + x - bx];
            }
        }
        BufferedImage img = new BufferedImage(cw, ch, BufferedImage.TYPE_INT_ARGB);
        img.setRGB(0, 0, cw, ch, px, 0, cw);
        textureX[p] = x0;
        textureY[p] = y0;
        return img;
    }

    private static int ceilAligned(int v) {
        return (v + TEXTURE_ALIGN - 1) / TEXTURE_ALIGN * TEXTURE_ALIGN;
    }

    /** Cuts a bound character into its automatic parts. */
    public static PartedCharacter of(RiggedCharacter c) {
        return of(c, Parts.map(c));
    }

    /** Cuts a bound character along a given part map (of the character's picture and rig). */
    public static PartedCharacter of(RiggedCharacter c, PartMap map) {
        BufferedImage p = c.picture();
        if (map.width() != p.getWidth() || map.height() != p.getHeight()) {
            throw new IllegalArgumentException("part map is " + map.width() + "x" + map.height() + ", the picture "
                    + p.getWidth() + "x" + p.getHeight());
        }
        if (map.groups().rig().boneCount() != c.rig().boneCount()) {
            throw new IllegalArgumentException("part map was made for another rig");
        }
        int[] argb = p.getRGB(0, 0, p.getWidth(), p.getHeight(), null, 0, p.getWidth());
        return new PartedCharacter(c, map, PartLayers.compute(map, argb));
    }

    /** The character's weights restricted to part p's bones and its joints' band shares. */
    private Weights partWeights(int p, CanvasMesh m, int[] fullVertexOfGrid) {
        SkeletonData rig = character.rig();
        int nb = rig.boneCount();
        PartGroups groups = map.groups();
        float[] src = character.weights().values();
        float[] rest = m.restPositions();
        int[] gi = m.gridIndex();
        int n = m.vertexCount();
        float[] out = new float[n * nb];
        double[] seg = rig.restSegments(new double[4 * nb]);
        double[] share = new double[groups.partCount()];
        int sibling = layers.crotchSibling(p);
        int[] fromOwn = sibling < 0 ? null : distanceFromOwn(p);
        double[] row = new double[nb], scratch = new double[nb];
        for (int v = 0; v < n; v++) {
            double x = rest[2 * v], y = rest[2 * v + 1];
            shares(p, x, y, share);
            if (sibling >= 0) {
                share[sibling] = Math.max(share[sibling], crotchShare(p, x, y, fromOwn));
            }
            int fv = fullVertexOfGrid[gi[v]];
            double sum = 0;
            int o = v * nb;
            if (fv >= 0) {
                for (int b = 0; b < nb; b++) {
                    row[b] = src[fv * nb + b];
                }
                hinge.apply(x, y, row);
                for (int b = 0; b < nb; b++) {
                    double wb = row[b] * share[groups.partOf(b)];
                    out[o + b] = (float) wb;
                    sum += wb;
                }
            }
            java.util.Arrays.fill(row, 0);
            if (sum > 1e-12) {
                for (int b = 0; b < nb; b++) {
                    row[b] = out[o + b] / sum;
                }
            } else {
                row[nearestSharedBone(x, y, seg, groups, share)] = 1;
            }
            layers.legs().blend(groups, p, x, y, row, scratch);
            for (int b = 0; b < nb; b++) {
                out[o + b] = (float) row[b];
            }
        }
        return new Weights(n, nb, out);
    }

    /**
     * How much of each part's bones a vertex of part p at (x, y) takes: 1 for p, the band share for
     * a part across one of p's joints, and across two joints the product of the two shares, so
     * within a band both sides of the joint take exactly the same bones (also where two bands meet,
     * as at the neck and the shoulders).
     */
    private void shares(int p, double x, double y, double[] share) {
        java.util.Arrays.fill(share, 0);
        share[p] = 1;
        for (int r : joined[p]) { // only parts across a joint share (bandShare is 0 for the others)
            share[r] = Math.max(share[r], map.bandShare(p, r, x, y));
        }
        for (int r : joined[p]) {
            double sr = map.bandShare(p, r, x, y);
            if (sr <= 0) {
                continue;
            }
            for (int q : joined[r]) {
                if (q != p) {
                    share[q] = Math.max(share[q], sr * map.bandShare(r, q, x, y));
                }
            }
        }
    }

    /**
     * How much of its crotch sibling's bones a vertex of part p at (x, y) takes where p continues
     * under that sibling between the legs ({@link PartLayers#isCrotch}): rising from 0 at p's own
     * pixels to 1 at {@link #CROTCH_RAMP} pixels from them, so the cloth between the legs stretches
     * from the back leg to the front one instead of following the back leg alone; none within p's
     * joint band, where both sides of the joint take the same shares.
     */
    private double crotchShare(int p, double x, double y, int[] fromOwn) {
        int bx = layers.boxX(p), by = layers.boxY(p), bw = layers.boxWidth(p);
        double best = 0;
        for (int dy = -1; dy <= 0; dy++) { // the four pixels round the vertex
            for (int dx = -1; dx <= 0; dx++) {
                int px = (int) Math.floor(x) + dx, py = (int) Math.floor(y) + dy;
                if (layers.isCrotch(p, px, py)) {
                    double d = fromOwn[(py - by) * bw + px - bx] / (double) Chamfer.UNIT;
                    best = Math.max(best, Math.min(1, d / CROTCH_RAMP));
                }
            }
        }
        int parent = map.groups().parentPart(p);
        return best * (1 - map.bandShare(p, parent, x, y));
    }

    /** Chamfer distance (in {@link Chamfer#UNIT}s) from part p's own pixels, over its texture box. */
    private int[] distanceFromOwn(int p) {
        int bx = layers.boxX(p), by = layers.boxY(p), bw = layers.boxWidth(p), bh = layers.boxHeight(p);
        boolean[] own = new boolean[bw * bh];
        for (int y = 0; y < bh; y++) {
            for (int x = 0; x < bw; x++) {
                own[y * bw + x] = map.partAt(bx + x, by + y) == p;
            }
        }
        return Chamfer.distance(bw, bh, own);
    }

    /** Per part the parts across one of its joints: its parent part and its child parts. */
    private static int[][] joined(PartGroups groups) {
        int n = groups.partCount();
        int[] count = new int[n];
        for (int q = 0; q < n; q++) {
            int r = groups.parentPart(q);
            if (r >= 0) {
                count[q]++;
                count[r]++;
            }
        }
        int[][] out = new int[n][];
        for (int q = 0; q < n; q++) {
            out[q] = new int[count[q]];
            count[q] = 0;
        }
        for (int q = 0; q < n; q++) {
            int r = groups.parentPart(q);
            if (r >= 0) {
                out[q][count[q]++] = r;
                out[r][count[r]++] = q;
            }
        }
        return out;
    }

    /**
     * For a vertex none of whose weights fall on the bones it may take (a vertex in the gap between
     * two legs, weighted to the other leg): the nearest bone of the parts it takes a share of. Within
     * a joint's blend band both sides take a share of the same parts, so both copies of a shared
     * vertex follow the same bone and the joint stays closed; elsewhere that is the part's own bones.
     */
    private static int nearestSharedBone(double x, double y, double[] seg, PartGroups groups, double[] share) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int b = 0; b < seg.length / 4; b++) {
            if (share[groups.partOf(b)] <= 0) {
                continue;
            }
            double d = Geometry.pointSegmentDistanceSq(x, y, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3]);
            if (d < bestD) {
                bestD = d;
                best = b;
            }
        }
        return best;
    }

    public RiggedCharacter character() {
        return character;
    }

    public PartMap map() {
        return map;
    }

    public PartLayers layers() {
        return layers;
    }

    public int partCount() {
        return meshes.length;
    }

    /** Part p's mesh (at rest; its deformed vertices are {@link #positions(int)}). */
    public CanvasMesh mesh(int p) {
        return meshes[p];
    }

    /** Part p's deformed vertex positions, x y per vertex, rewritten by {@link #deform()}; do not modify. */
    public float[] positions(int p) {
        return positions[p];
    }

    /** Part p's weight map over its mesh's vertices. */
    public Weights weights(int p) {
        return weights[p];
    }

    /**
     * Part p's texture: its own pixels and its inpainted hidden pixels, transparent elsewhere,
     * cropped to the box its mesh covers (plus a pixel): its pixel (0, 0) is picture pixel
     * ({@link #textureX(int)}, {@link #textureY(int)}). TYPE_INT_ARGB, straight alpha; shared, do not modify.
     */
    public BufferedImage texture(int p) {
        return textures[p];
    }

    /** The picture x of part p's texture's left column. */
    public int textureX(int p) {
        return textureX[p];
    }

    /** The picture y of part p's texture's top row. */
    public int textureY(int p) {
        return textureY[p];
    }

    /** Part p's triangles in its bones' draw order (for the renderer's setTriangleOrder). */
    public int[] triangleOrder(int p) {
        return triangleOrders[p];
    }

    /** Parts from back to front. */
    public int[] drawOrder() {
        return map.groups().drawOrder();
    }

    /** Moves every part's mesh to the character skeleton's current pose (and the character's own mesh). */
    public void deform() {
        character.deform();
        for (int p = 0; p < meshes.length; p++) {
            deformers[p].setMode(character.settings().blend());
            deformers[p].deform(meshes[p], influences[p], character.skeleton(), positions[p]);
        }
    }
}
