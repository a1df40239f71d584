package org.posegen.skeleton;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * A validated, immutable skeleton: a tree of bones with one root, as a rig file describes it. Bones
 * keep the order of the file and are referred to everywhere by that index. A parent-first (depth
 * first, pre-order) traversal is kept beside it, in which every bone's subtree is one contiguous
 * run; poses are applied in that order, root to leaves.
 */
public final class SkeletonData {
    /** Largest bone coordinate accepted, in pixels either way. */
    public static final double MAX_COORDINATE = 1e6;
    /** Smallest and largest bone reach accepted. */
    public static final double MIN_REACH = 0.01, MAX_REACH = 100;
    private final String name;
    private final BoneData[] bones;
    private final Map<String, Integer> indexByName;
    private final int[] preorder;
    private final int[] preorderPosition;
    private final int[] subtreeSize;

    private SkeletonData(String name, BoneData[] bones) {
        this.name = name;
        this.bones = bones;
        this.indexByName = new HashMap<>();
        for (int i = 0; i < bones.length; i++) {
            indexByName.put(bones[i].name(), i);
        }
        int n = bones.length;
        List<List<Integer>> children = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            children.add(new ArrayList<>());
        }
        int root = -1;
        for (int i = 0; i < n; i++) {
            if (bones[i].parent() < 0) {
                root = i;
            } else {
                children.get(bones[i].parent()).add(i);
            }
        }
        preorder = new int[n];
        preorderPosition = new int[n];
        subtreeSize = new int[n];
        int[] stack = new int[n];
        int sp = 0;
        int k = 0;
        stack[sp++] = root;
        while (sp > 0) {
            int b = stack[--sp];
            preorderPosition[b] = k;
            preorder[k++] = b;
            List<Integer> c = children.get(b);
            for (int j = c.size() - 1; j >= 0; j--) {
                stack[sp++] = c.get(j);
            }
        }
        for (int p = n - 1; p >= 0; p--) {
            int b = preorder[p];
            subtreeSize[b] += 1;
            if (bones[b].parent() >= 0) {
                subtreeSize[bones[b].parent()] += subtreeSize[b];
            }
        }
    }

    /**
     * Validates bone specs into a skeleton: at least one bone, unique non-empty names, known parents,
     * exactly one root, no cycles, no zero-length bones, finite coordinates, positive reach.
     *
     * @throws SkeletonException naming the offending bone
     */
    public static SkeletonData of(String name, List<BoneSpec> specs) {
        if (specs.isEmpty()) {
            throw new SkeletonException(null, "the skeleton has no bones");
        }
        Map<String, Integer> index = new HashMap<>();
        for (int i = 0; i < specs.size(); i++) {
            BoneSpec s = specs.get(i);
            if (s.name() == null || s.name().isBlank()) {
                throw new SkeletonException(null, "bone number " + (i + 1) + " has no name");
            }
            if (index.put(s.name(), i) != null) {
                throw new SkeletonException(s.name(), "the name is used by more than one bone");
            }
        }
        BoneData[] bones = new BoneData[specs.size()];
        String root = null;
        for (int i = 0; i < specs.size(); i++) {
            BoneSpec s = specs.get(i);
            int parent = -1;
            if (s.parent() == null) {
                if (root != null) {
                    throw new SkeletonException(s.name(), "a second root (no parent); '" + root
                            + "' is already the root, and a skeleton has exactly one");
                }
                root = s.name();
            } else {
                Integer p = index.get(s.parent());
                if (p == null) {
                    throw new SkeletonException(s.name(), "parent '" + s.parent() + "' is not a bone of this skeleton");
                }
                if (p == i) {
                    throw new SkeletonException(s.name(), "the bone is its own parent");
                }
                parent = p;
            }
            double[] c = {s.startX(), s.startY(), s.endX(), s.endY()};
            for (double v : c) {
                if (!(Math.abs(v) <= MAX_COORDINATE)) {
                    throw new SkeletonException(s.name(), "start and end must be numbers within +-" + (long) MAX_COORDINATE
                            + " pixels, got " + v);
                }
            }
            if (s.startX() == s.endX() && s.startY() == s.endY()) {
                throw new SkeletonException(s.name(), "zero length: start and end are the same point");
            }
            double reach = Double.isNaN(s.reach()) ? 1.0 : s.reach();
            if (!(reach >= MIN_REACH && reach <= MAX_REACH)) {
                throw new SkeletonException(s.name(), "reach must be between " + MIN_REACH + " and " + MAX_REACH
                        + ", got " + s.reach());
            }
            int order = s.order() == null ? i : s.order();
            bones[i] = new BoneData(s.name(), parent, s.startX(), s.startY(), s.endX(), s.endY(), reach, order);
        }
        if (root == null) {
            throw new SkeletonException(null, "the skeleton has no root: every bone has a parent, so they form a cycle");
        }
        // Every bone must reach the root by parent links; otherwise it sits on a cycle.
        byte[] state = new byte[bones.length]; // 0 unknown, 1 on current path, 2 reaches root
        for (int i = 0; i < bones.length; i++) {
            int b = i;
            List<Integer> path = new ArrayList<>();
            while (b >= 0 && state[b] == 0) {
                state[b] = 1;
                path.add(b);
                b = bones[b].parent();
            }
            if (b >= 0 && state[b] == 1) {
                throw new SkeletonException(bones[b].name(), "the parent chain forms a cycle");
            }
            for (int p : path) {
                state[p] = 2;
            }
        }
        return new SkeletonData(name == null ? "skeleton" : name, bones);
    }

    /** A new skeleton of the same name from changed bone data, validated again; this one is unchanged. */
    public SkeletonData withBones(List<BoneData> newBones) {
        List<BoneSpec> specs = new ArrayList<>();
        for (BoneData b : newBones) {
            specs.add(new BoneSpec(b.name(), b.parent() < 0 ? null : newBones.get(b.parent()).name(),
                    b.startX(), b.startY(), b.endX(), b.endY(), b.reach(), b.order()));
        }
        return of(name, specs);
    }

    public String name() {
        return name;
    }

    public int boneCount() {
        return bones.length;
    }

    public BoneData bone(int index) {
        return bones[index];
    }

    /** All bones in index order, as a new unmodifiable list. */
    public List<BoneData> bones() {
        return List.of(bones);
    }

    /** The index of the named bone, or -1. */
    public int indexOf(String boneName) {
        Integer i = indexByName.get(boneName);
        return i == null ? -1 : i;
    }

    /** The root bone's index. */
    public int root() {
        return preorder[0];
    }

    /** The bone at position {@code k} of the parent-first traversal. */
    public int preorder(int k) {
        return preorder[k];
    }

    /** Where bone {@code b} stands in the parent-first traversal. */
    public int preorderPosition(int b) {
        return preorderPosition[b];
    }

    /** The number of bones in the subtree of {@code b}, itself included. */
    public int subtreeSize(int b) {
        return subtreeSize[b];
    }

    /** True when {@code descendant} is {@code ancestor} or lies in its subtree. */
    public boolean isInSubtree(int ancestor, int descendant) {
        int p = preorderPosition[descendant] - preorderPosition[ancestor];
        return p >= 0 && p < subtreeSize[ancestor];
    }

    /** The rest segments of all bones, x0 y0 x1 y1 per bone, into {@code out} (length {@code 4 * boneCount}), which is returned. */
    public double[] restSegments(double[] out) {
        for (int b = 0; b < bones.length; b++) {
            BoneData d = bones[b];
            out[4 * b] = d.startX();
            out[4 * b + 1] = d.startY();
            out[4 * b + 2] = d.endX();
            out[4 * b + 3] = d.endY();
        }
        return out;
    }

    /** Bounding box of all bone ends: {minX, minY, maxX, maxY}. */
    public double[] bounds() {
        double[] r = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (BoneData b : bones) {
            r[0] = Math.min(r[0], Math.min(b.startX(), b.endX()));
            r[1] = Math.min(r[1], Math.min(b.startY(), b.endY()));
            r[2] = Math.max(r[2], Math.max(b.startX(), b.endX()));
            r[3] = Math.max(r[3], Math.max(b.startY(), b.endY()));
        }
        return r;
    }
}
