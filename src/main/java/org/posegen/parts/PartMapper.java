package org.posegen.parts;

import java.util.Arrays;

import org.posegen.math.Geometry;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.FloatIntHeap;

/**
 * Computes the {@link PartMap} of a picture from its fitted rig: every part grows from its bones
 * inside the opaque area, all parts at once (one Dijkstra run whose seeds are the cells along
 * every bone, labelled with the bone's part), and each cell goes to the part that reaches it first.
 * A step costs its length times {@code 1 + edgeCost * e}, where e is the colour step between the two
 * cells above a small threshold, so a part spreads freely over its own colours and pays to cross
 * a drawn outline or a change of colour: the cut between a limb and the body it touches settles on
 * the shortest such boundary, the line the artist drew between them, rather than halfway between
 * their bones.
 *
 * <p>Works on a grid of at most {@link #MAX_CELLS} cells (one pixel each, or a block of pixels for
 * large pictures, opaque when its mean alpha is at least half the picture's largest). Cells no part
 * reaches (islands without a bone, translucent rims) take the part of the nearest reached cell; each
 * pixel with alpha above 0 takes its cell's part. The band at each joint has a radius of 1.3 times
 * the joint's distance to the nearest transparent pixel, between half and twice the sigma.
 */
public final class PartMapper {
    /** Largest number of grid cells before pixels are grouped into blocks. */
    public static final int MAX_CELLS = 1 << 19;
    /** Colour steps (largest channel difference, 0..1) up to this are free. */
    static final float EDGE_THRESHOLD = 0.1f;
    /** Default cost of crossing a full colour step, as a fraction of the rig's bounding-box diagonal. */
    public static final double DEFAULT_EDGE_FRACTION = 0.06;

    private PartMapper() {
    }

    /**
     * The part map of a picture.
     *
     * @param argb   the picture's pixels, straight-alpha ARGB, row by row
     * @param sigma  the skinning sigma in pixels (bounds the blend bands)
     */
    public static PartMap compute(int[] argb, int width, int height, PartGroups groups, double sigma) {
        SkeletonData rig = groups.rig();
        double[] box = rig.bounds();
        double edgeCost = Math.max(4, DEFAULT_EDGE_FRACTION * Math.hypot(box[2] - box[0], box[3] - box[1]));
        return compute(argb, width, height, groups, sigma, edgeCost);
    }

    /** The part map with an explicit cost of crossing a full colour step, in pixels per pixel of step. */
    public static PartMap compute(int[] argb, int width, int height, PartGroups groups, double sigma, double edgeCost) {
        if (width <= 0 || height <= 0 || argb.length != width * height) {
            throw new IllegalArgumentException("picture of " + width + "x" + height + " needs " + (long) width * height
                    + " pixels, got " + argb.length);
        }
        PartGrid g = new PartGrid(argb, width, height);
        float[] edge = g.edges();
        double[] radius = new double[groups.partCount()];
        for (int p = 1; p < radius.length; p++) {
            double[] j = groups.joint(p);
            double d = distanceToTransparent(argb, width, height, g.threshold, j[0], j[1], 2 * sigma / 1.3);
            radius[p] = Math.max(0.5 * sigma, Math.min(2 * sigma, 1.3 * d));
        }
        LimbReach placed = LimbReach.of(g, groups, radius);
        double[] seg = LimbTips.trimmed(g, groups, placed);
        LimbReach reach = LimbReach.of(g, groups, radius, seg);
        short[] seeds = new short[g.opaque.length];
        TorsoCore core = TorsoCore.of(g, groups, reach, seg);
        short[] cellLabel = grow(g, edge, groups, (float) edgeCost, reach, core, seeds, seg);
        double[] box = groups.rig().bounds();
        int inkCells = (int) Math.ceil(Math.hypot(box[2] - box[0], box[3] - box[1]) / INK_FRACTION / g.factor);
        boolean[] givenBack = ForeignPieces.giveBack(g, cellLabel, groups, seg, inkCells, reach);
        JointCut.apply(g, cellLabel, groups, radius, reach, core.cells());
        HiddenLimbs.apply(g, cellLabel, groups, seg, inkCells);
        boolean[] hung = HangingRegions.apply(g, cellLabel, groups, seg, inkCells);
        for (int i = 0; i < hung.length; i++) {
            givenBack[i] |= hung[i];
        }
        giveOutlinesToTheFront(g, edge, cellLabel, groups, inkCells, radius, givenBack);
        fillUnreached(g, cellLabel);
        short[] labels = new short[width * height];
        boolean[] anchored = new boolean[width * height];
        int f = g.factor;
        for (int y = 0; y < height; y++) {
            int row = (y / f + 1) * g.stride + 1;
            for (int x = 0; x < width; x++) {
                int i = y * width + x, c = row + x / f;
                labels[i] = (argb[i] >>> 24) == 0 ? PartMap.NONE : cellLabel[c];
                anchored[i] = labels[i] == 0 && seeds[c] == 0;
            }
        }
        PartCleanup.keepConnected(labels, width, height, groups.partCount(), anchored);
        return new PartMap(width, height, labels, groups, radius);
    }

    /** The widest outline a part in front takes over, as a fraction (1 / this) of the rig's diagonal. */
    static final double INK_FRACTION = 150;
    /** A cell counts as on a drawn line when its colour step is at least this. */
    static final float INK_EDGE = 0.3f;

    /**
     * A line drawn between two parts belongs to the one in front (the artist drew the arm's outline
     * over the torso): dark cells ({@link #isDark}) of a part behind that lie on a line ({@link #INK_EDGE})
     * or have the colour of a dark neighbour in front (the inside of a thick line, a blot where lines
     * meet) pass to that neighbouring part in front, repeated {@code width} times, so the line moves
     * with the front part while the light side of the line stays. Not on the silhouette (a part's own outline against the background stays its
     * own), not near the joint of the two parts (there they blend) and not in the {@code kept} cells
     * (what {@link ForeignPieces} gave back: a dark belt beside a hand is not the hand's outline).
     */
    private static void giveOutlinesToTheFront(PartGrid g, float[] edge, short[] label, PartGroups groups, int width,
                                               double[] radius, boolean[] kept) {
        int s = g.stride;
        int[] step = {1, -1, s, -s};
        short[] next = label.clone();
        for (int round = 0; round < width; round++) {
            boolean changed = false;
            for (int cy = 0; cy < g.height; cy++) {
                for (int cx = 0; cx < g.width; cx++) {
                    int i = g.index(cx, cy);
                    int l = label[i];
                    if (l < 0) {
                        continue;
                    }
                    boolean line = edge[i] >= INK_EDGE, dark = isDark(g.colour[i]);
                    if (!dark || kept[i] || onSilhouette(g, i)) {
                        continue;
                    }
                    int best = l;
                    for (int d : step) {
                        int m = label[i + d];
                        if (m >= 0 && groups.drawRank(m) > groups.drawRank(best) && !nearTheirJoint(g, i, l, m, groups, radius)
                                && (line || (isDark(g.colour[i + d]) && colourStep(g.colour[i], g.colour[i + d]) == 0))) {
                            best = m;
                        }
                    }
                    if (best != l) {
                        next[i] = (short) best;
                        changed = true;
                    }
                }
            }
            System.arraycopy(next, 0, label, 0, label.length);
            if (!changed) {
                break;
            }
        }
    }

    /** Distance from (x, y) to the nearest pixel below the opaque threshold (or outside), at most {@code cap}. */
    private static double distanceToTransparent(int[] argb, int w, int h, int threshold, double x, double y, double cap) {
        int r = (int) Math.ceil(cap);
        double best = cap;
        int cx = (int) Math.floor(x), cy = (int) Math.floor(y);
        for (int py = cy - r; py <= cy + r; py++) {
            for (int px = cx - r; px <= cx + r; px++) {
                boolean clear = px < 0 || py < 0 || px >= w || py >= h || (argb[py * w + px] >>> 24) < threshold;
                if (clear) {
                    double dx = px + 0.5 - x, dy = py + 0.5 - y;
                    best = Math.min(best, Math.sqrt(dx * dx + dy * dy));
                }
            }
        }
        return best;
    }

    /** The multi-source Dijkstra of the class comment: a part label per padded cell (NONE where unreached). */
    private static short[] grow(PartGrid g, float[] edge, PartGroups groups, float edgeCost, LimbReach reach, TorsoCore torso,
                                short[] seeds, double[] seg) {
        boolean[] core = torso.cells();
        int cells = g.opaque.length;
        float[] dist = new float[cells];
        Arrays.fill(dist, Float.POSITIVE_INFINITY);
        short[] label = new short[cells];
        Arrays.fill(label, PartMap.NONE);
        FloatIntHeap heap = new FloatIntHeap(4096);
        for (int i = 0; i < cells; i++) {
            if (core[i]) {
                dist[i] = 0;
                label[i] = 0;
                heap.push(0, i);
            }
        }
        SkeletonData rig = groups.rig();
        for (int b = 0; b < rig.boneCount(); b++) {
            int p = groups.partOf(b);
            boolean trunk = rig.bone(b).parent() >= 0 && p == 0;
            double skip = p > 0 && groups.firstBone(p) == b && groups.parentPart(p) == 0
                    ? pastTheLine(g, edge, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3],
                    Math.min(Math.min(reach.halfWidth(p), JOINT_SLACK * diagonal(rig)),
                            0.5 * Math.hypot(seg[4 * b + 2] - seg[4 * b], seg[4 * b + 3] - seg[4 * b + 1]))) : 0;
            seed(g, edge, edgeCost, trunk, p == 0 ? torso : null, skip, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3],
                    (short) p, dist, label, heap);
        }
        System.arraycopy(label, 0, seeds, 0, cells); // every part's seeds (the body part's: its core and bones)
        int s = g.stride;
        int[] step = {1, -1, s, -s, s + 1, s - 1, -s + 1, -s - 1};
        float f = g.factor;
        float[] len = {f, f, f, f, f * 1.4142135f, f * 1.4142135f, f * 1.4142135f, f * 1.4142135f};
        boolean[] opaque = g.opaque;
        while (!heap.isEmpty()) {
            int u = heap.peekValue();
            float du = heap.peekKey();
            heap.pop();
            if (du > dist[u]) {
                continue;
            }
            for (int k = 0; k < 8; k++) {
                int v = u + step[k];
                if (!opaque[v] || !reach.allows(label[u], v)) {
                    continue;
                }
                if (k >= 4 && !opaque[u + step[k & 1]] && !opaque[u + step[2 + ((k >> 1) & 1)]]) {
                    continue; // a diagonal step needs one open corner
                }
                float nd = du + len[k] * (1 + edgeCost * edge[v]);
                if (nd < dist[v]) {
                    dist[v] = nd;
                    label[v] = label[u];
                    heap.push(nd, v);
                }
            }
        }
        return label;
    }

    /** How far (a fraction of the rig's diagonal) a limb's joint may sit on the body's side of the line drawn across the limb's start. */
    static final double JOINT_SLACK = 0.01;

    private static double diagonal(SkeletonData rig) {
        double[] box = rig.bounds();
        return Math.hypot(box[2] - box[0], box[3] - box[1]);
    }

    /**
     * Where a limb's first bone starts on the body's side of a line drawn across it (a hip joint
     * placed on the coat above its hem): the distance along segment a-b, in pixels, to the end of the
     * first run of cells on a line ({@link #INK_EDGE}) that starts within {@code limit}; 0 if none does.
     */
    private static double pastTheLine(PartGrid g, float[] edge, double ax, double ay, double bx, double by, double limit) {
        double length = Math.hypot(bx - ax, by - ay), step = 0.5 * g.factor;
        boolean inLine = false;
        for (double s = 0; s < length; s += step) {
            int cx = (int) Math.floor((ax + s / length * (bx - ax)) / g.factor), cy = (int) Math.floor((ay + s / length * (by - ay)) / g.factor);
            boolean line = cx >= 0 && cy >= 0 && cx < g.width && cy < g.height && edge[g.index(cx, cy)] >= INK_EDGE;
            if (line && !inLine && s > limit) {
                return 0;
            }
            if (!line && inLine) {
                return s;
            }
            inLine = line;
        }
        return 0;
    }

    /** True for a cell next to a transparent one: a line there is the part's own outline against the background. */
    private static boolean onSilhouette(PartGrid g, int i) {
        int s = g.stride;
        return !g.opaque[i + 1] || !g.opaque[i - 1] || !g.opaque[i + s] || !g.opaque[i - s];
    }

    /** True when parts a and b meet at a joint and cell i lies within its band: there the parts blend, not cut. */
    private static boolean nearTheirJoint(PartGrid g, int i, int a, int b, PartGroups groups, double[] radius) {
        int child = groups.parentPart(a) == b ? a : groups.parentPart(b) == a ? b : -1;
        if (child < 0) {
            return false;
        }
        double[] j = groups.joint(child);
        double x = (i % g.stride - 1 + 0.5) * g.factor, y = (i / g.stride - 1 + 0.5) * g.factor;
        double dx = x - j[0], dy = y - j[1], r = radius[child];
        return dx * dx + dy * dy < r * r;
    }

    /** Dark enough to be ink: every channel below 96 of 255. */
    static boolean isDark(int rgb) {
        return ((rgb >> 16) & 0xFF) < 96 && ((rgb >> 8) & 0xFF) < 96 && (rgb & 0xFF) < 96;
    }

    /** The colour step between two cells, 0..1, less the free threshold. */
    static float colourStep(int a, int b) {
        int dr = Math.abs(((a >> 16) & 0xFF) - ((b >> 16) & 0xFF));
        int dg = Math.abs(((a >> 8) & 0xFF) - ((b >> 8) & 0xFF));
        int db = Math.abs((a & 0xFF) - (b & 0xFF));
        float d = Math.max(dr, Math.max(dg, db)) / 255f;
        return d <= EDGE_THRESHOLD ? 0 : (d - EDGE_THRESHOLD) / (1 - EDGE_THRESHOLD);
    }

    /**
     * Seeds the opaque cells a bone's segment passes through. A trunk bone other than the root (a
     * shoulder, a hip) starts inside the torso and reaches into the limb it carries, so its seeds
     * carry the edge cost met along the segment from its start: the end of a shoulder bone that
     * reaches into the drawn sleeve does not claim the sleeve for the torso. Limb bones seed at no
     * cost along their whole length, so the cut between two parts of a limb stays at their joint
     * (where the bend is), not at a change of colour such as a cuff. The first {@code skip} pixels of
     * the segment are not seeded, nor, for a bone of the body part ({@code torso} not null), what lies
     * near a limb. A bone that meets no opaque cell seeds the one nearest to it.
     */
    private static void seed(PartGrid g, float[] edge, float edgeCost, boolean fromStart, TorsoCore torso, double skip, double ax, double ay,
                             double bx, double by, short part, float[] dist, short[] label, FloatIntHeap heap) {
        int f = g.factor;
        double length = Math.hypot(bx - ax, by - ay);
        int steps = Math.max(1, (int) Math.ceil(2 * length / f));
        double stepLength = length / steps;
        float acc = 0;
        int seeded = 0;
        int last = -1;
        for (int k = 0; k <= steps; k++) {
            double t = (double) k / steps;
            if (t * length < skip || (torso != null && !torso.awayFromLimbs(ax + t * (bx - ax), ay + t * (by - ay)))) {
                continue;
            }
            int cx = (int) Math.floor((ax + t * (bx - ax)) / f), cy = (int) Math.floor((ay + t * (by - ay)) / f);
            if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) {
                continue;
            }
            int i = g.index(cx, cy);
            if (!g.opaque[i]) {
                continue;
            }
            if (fromStart && i != last) {
                acc += (float) (stepLength * edgeCost * edge[i]);
            }
            last = i;
            seeded++;
            if (acc < dist[i]) {
                dist[i] = acc;
                label[i] = part;
                heap.push(acc, i);
            }
        }
        if (seeded > 0) {
            return;
        }
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int cy = 0; cy < g.height; cy++) {
            for (int cx = 0; cx < g.width; cx++) {
                int i = g.index(cx, cy);
                if (g.opaque[i]) {
                    double d = Geometry.pointSegmentDistanceSq((cx + 0.5) * f, (cy + 0.5) * f, ax, ay, bx, by);
                    if (d < bestD) {
                        bestD = d;
                        best = i;
                    }
                }
            }
        }
        if (best >= 0 && label[best] == PartMap.NONE) {
            dist[best] = (float) Math.sqrt(bestD);
            label[best] = part;
            heap.push(dist[best], best);
        }
    }

    /**
     * Faint cells farther than this from every grown one (in cells; alpha under half the picture's
     * strongest, as a haze or a backdrop of alpha 30 around the figure) stay with the body part: they
     * are no piece of a limb, and torn into the limbs' parts they flew off with them.
     */
    static final int FAINT_REACH = 3;

    /**
     * Gives every unlabelled cell the label of a nearest labelled one (breadth first over the whole
     * grid), or the body part's beyond {@link #FAINT_REACH} cells of every labelled one.
     */
    private static void fillUnreached(PartGrid g, short[] label) {
        int s = g.stride;
        int[] queue = new int[label.length];
        int[] steps = new int[label.length];
        int head = 0, tail = 0;
        for (int cy = 0; cy < g.height; cy++) {
            for (int cx = 0; cx < g.width; cx++) {
                int i = g.index(cx, cy);
                if (label[i] != PartMap.NONE) {
                    queue[tail++] = i;
                }
            }
        }
        if (tail == 0) {
            Arrays.fill(label, (short) 0);
            return;
        }
        while (head < tail) {
            int u = queue[head++];
            int ux = u % s - 1, uy = u / s - 1;
            for (int k = 0; k < 4; k++) {
                int cx = ux + (k == 0 ? 1 : k == 1 ? -1 : 0), cy = uy + (k == 2 ? 1 : k == 3 ? -1 : 0);
                int v = g.index(cx, cy);
                if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height || label[v] != PartMap.NONE) {
                    continue;
                }
                steps[v] = steps[u] + 1;
                label[v] = steps[v] > FAINT_REACH ? 0 : label[u];
                queue[tail++] = v;
            }
        }
    }
}
