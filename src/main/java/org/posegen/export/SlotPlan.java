package org.posegen.export;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.posegen.parts.PartGroups;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.DrawOrder;
import org.posegen.skinning.Weights;

/**
 * The slots (draw-order layers) of an export, the one place they are made. Without parts: one slot
 * per draw-order group, the bones sharing an {@code order} value, in drawing order (back to front),
 * each holding the triangles those bones dominate (as {@link org.posegen.skinning.DrawOrder} assigns
 * them); groups that dominate no triangle get no slot. With parts: one slot per body part (that has
 * triangles) in the parts' drawing order ({@link PartGroups#drawOrder()}), holding the part's
 * triangles in its own draw order and named after the part. A slot is attached to the bone that
 * dominates most of its triangles.
 */
public final class SlotPlan {
    /** One slot: its name, its bone (rig index) and its triangles (triangle numbers of the export mesh, in drawing order). */
    public record Slot(String name, int bone, int[] triangles) {
    }

    private SlotPlan() {
    }

    /** The slots of a bound character's canvas, back to front. */
    public static List<Slot> of(RiggedCharacter c) {
        SkeletonData rig = c.rig();
        int nb = rig.boneCount();
        int[] tris = c.mesh().triangles();
        float[] w = c.weights().values();
        int[] order = c.triangleOrder(); // sorted by the dominant bone's order, stable
        List<Slot> slots = new ArrayList<>();
        int i = 0;
        while (i < order.length) {
            int group = rig.bone(DrawOrder.dominantBone(tris, w, nb, order[i])).order();
            int start = i;
            while (i < order.length && rig.bone(DrawOrder.dominantBone(tris, w, nb, order[i])).order() == group) {
                i++;
            }
            int[] mine = new int[i - start];
            System.arraycopy(order, start, mine, 0, mine.length);
            int best = mostDominant(tris, w, nb, mine);
            slots.add(new Slot(rig.bone(best).name(), best, mine));
        }
        return slots;
    }

    /**
     * The slots of a parted character, back to front.
     *
     * @param triangles     the export mesh's triangles (every part's, part 0 first), three vertex indices each
     * @param weights       the export mesh's weights
     * @param firstTriangle the export mesh's triangle number of each part's first triangle
     */
    static List<Slot> of(PartedCharacter pc, int[] triangles, Weights weights, int[] firstTriangle) {
        PartGroups groups = pc.map().groups();
        SkeletonData rig = groups.rig();
        int nb = rig.boneCount();
        float[] w = weights.values();
        List<Slot> slots = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (int p : pc.drawOrder()) {
            int[] own = pc.triangleOrder(p);
            if (own.length == 0) {
                continue;
            }
            int[] mine = new int[own.length];
            for (int i = 0; i < own.length; i++) {
                mine[i] = own[i] + firstTriangle[p];
            }
            String name = groups.name(p);
            while (!names.add(name)) {
                name = name + "_part";
            }
            slots.add(new Slot(name, mostDominant(triangles, w, nb, mine), mine));
        }
        return slots;
    }

    /** The bone that dominates most of the listed triangles (the lowest index on a tie). */
    private static int mostDominant(int[] tris, float[] w, int nb, int[] triangleNumbers) {
        int[] perBone = new int[nb];
        for (int t : triangleNumbers) {
            perBone[DrawOrder.dominantBone(tris, w, nb, t)]++;
        }
        int best = 0;
        for (int b = 1; b < nb; b++) {
            if (perBone[b] > perBone[best]) {
                best = b;
            }
        }
        return best;
    }
}
