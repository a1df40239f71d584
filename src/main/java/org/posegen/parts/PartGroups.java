package org.posegen.parts;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.regex.Pattern;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;

/**
 * Which bones form which body part. The root bone starts the body part (the torso); a bone whose
 * name says it belongs to the trunk (shoulder, clavicle, hip, pelvis, chest, spine, ...) and hangs
 * off the body part joins it; a leaf bone (hand, foot, head) joins its parent's part unless that is
 * the body part; every other bone starts a new part, which its chain continues. On the default
 * biped this gives head (neck + head), torso (spine, shoulders, hips), and per side upper arm,
 * forearm with hand, thigh, shin with foot; any other rig gets one part per bone chain the same way.
 *
 * <p>Each part but the body part has one joint, where its first bone starts; the part it hangs off
 * is its parent part. A part's draw order is the largest {@code order} of its bones, ties broken by
 * depth in the tree (a limb in front of what it hangs off), then by part number. Immutable.
 */
public final class PartGroups {
    private static final Pattern TRUNK = Pattern.compile(
            ".*(shoulder|clavicle|collar|hip|pelvis|chest|spine|torso|waist|abdomen|belly|root).*");

    private final SkeletonData rig;
    private final int[] partOfBone;
    private final int[][] bonesOfPart;
    private final int[] firstBone;
    private final int[] parentPart;
    private final String[] names;
    private final int[] drawRank;

    private PartGroups(SkeletonData rig, int[] partOfBone, List<List<Integer>> members, List<Integer> first) {
        this.rig = rig;
        this.partOfBone = partOfBone;
        int n = members.size();
        this.bonesOfPart = new int[n][];
        this.firstBone = new int[n];
        this.parentPart = new int[n];
        this.names = new String[n];
        for (int p = 0; p < n; p++) {
            bonesOfPart[p] = members.get(p).stream().mapToInt(Integer::intValue).toArray();
            firstBone[p] = first.get(p);
            int parentBone = rig.bone(firstBone[p]).parent();
            parentPart[p] = p == 0 ? -1 : partOfBone[parentBone];
            StringBuilder name = new StringBuilder();
            for (int b : members.get(p)) {
                name.append(name.length() == 0 ? "" : "+").append(rig.bone(b).name());
            }
            names[p] = p == 0 ? "torso" : name.toString();
        }
        // draw rank: by largest bone order, then depth, then part number
        long[] keys = new long[n];
        for (int p = 0; p < n; p++) {
            int order = Integer.MIN_VALUE;
            for (int b : bonesOfPart[p]) {
                order = Math.max(order, rig.bone(b).order());
            }
            int depth = 0;
            for (int q = p; parentPart[q] >= 0; q = parentPart[q]) {
                depth++;
            }
            keys[p] = ((long) (order + (1 << 20)) << 40) | ((long) depth << 20) | p;
        }
        long[] sorted = keys.clone();
        Arrays.sort(sorted);
        drawRank = new int[n];
        for (int r = 0; r < n; r++) {
            drawRank[(int) (sorted[r] & 0xFFFFF)] = r;
        }
    }

    /** The parts of {@code rig} by the rule in the class comment. */
    public static PartGroups of(SkeletonData rig) {
        int nb = rig.boneCount();
        int[] childCount = new int[nb];
        for (int b = 0; b < nb; b++) {
            if (rig.bone(b).parent() >= 0) {
                childCount[rig.bone(b).parent()]++;
            }
        }
        int[] part = new int[nb];
        List<List<Integer>> members = new ArrayList<>();
        List<Integer> first = new ArrayList<>();
        for (int k = 0; k < nb; k++) { // parent first, so a bone's parent already has its part
            int b = rig.preorder(k);
            BoneData d = rig.bone(b);
            int p;
            if (d.parent() < 0) {
                p = newPart(members, first, b);
            } else {
                int pp = part[d.parent()];
                boolean trunk = pp == 0 && TRUNK.matcher(d.name().toLowerCase(Locale.ROOT)).matches();
                boolean leaf = childCount[b] == 0 && pp != 0;
                p = trunk || leaf ? pp : newPart(members, first, b);
            }
            part[b] = p;
            members.get(p).add(b);
        }
        return new PartGroups(rig, part, members, first);
    }

    private static int newPart(List<List<Integer>> members, List<Integer> first, int bone) {
        members.add(new ArrayList<>());
        first.add(bone);
        return members.size() - 1;
    }

    public SkeletonData rig() {
        return rig;
    }

    /** Number of parts; part 0 is the body part (the root's). */
    public int partCount() {
        return bonesOfPart.length;
    }

    /** The part bone {@code b} belongs to. */
    public int partOf(int bone) {
        return partOfBone[bone];
    }

    /** The bones of part {@code p}, parent first; a new array. */
    public int[] bones(int p) {
        return bonesOfPart[p].clone();
    }

    /** True when bone {@code b} belongs to part {@code p}. */
    public boolean contains(int p, int bone) {
        return partOfBone[bone] == p;
    }

    /** The part {@code p} hangs off (-1 for the body part). */
    public int parentPart(int p) {
        return parentPart[p];
    }

    /** True when another part hangs off part {@code p} (an upper arm carrying its forearm). */
    public boolean hasChildPart(int p) {
        for (int q = 0; q < parentPart.length; q++) {
            if (parentPart[q] == p) {
                return true;
            }
        }
        return false;
    }

    /** Part {@code p}'s first bone (the one whose start is its joint). */
    public int firstBone(int p) {
        return firstBone[p];
    }

    /** Part {@code p}'s joint with its parent part, {x, y} in picture pixels (the body part: its root's start). */
    public double[] joint(int p) {
        BoneData b = rig.bone(firstBone[p]);
        return new double[]{b.startX(), b.startY()};
    }

    /** A name for the part: "torso" for the body part, else its bones' names joined by '+'. */
    public String name(int p) {
        return names[p];
    }

    /** Every part's {@link #name}, in part order. */
    public List<String> names() {
        return List.of(names);
    }

    /** Where part {@code p} stands in drawing order: 0 is drawn first (at the back). */
    public int drawRank(int p) {
        return drawRank[p];
    }

    /** Part numbers from back to front. */
    public int[] drawOrder() {
        int[] out = new int[drawRank.length];
        for (int p = 0; p < drawRank.length; p++) {
            out[drawRank[p]] = p;
        }
        return out;
    }
}
