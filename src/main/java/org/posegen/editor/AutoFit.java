package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.util.List;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitException;
import org.posegen.skeleton.fit.FitResult;

/**
 * The editor's automatic fit: the biped fitted to a picture ({@link BipedFit}) put in place of a
 * rig that holds the biped (its 19 bones by name and parent), each bone keeping its reach and draw
 * order; the rig's other bones (a tail, a weapon, fingers) are carried along with their parents,
 * keeping their place in the parent's frame, turned and scaled as the parent is. Used on import (where a failure falls back to the rig placed over the picture, with a
 * notice) and by Skeleton ▸ Auto-fit. Stateless; positions in picture pixels; runs on the caller's
 * thread (about 0.1 s).
 */
public final class AutoFit {
    private AutoFit() {
    }

    /**
     * A rig for a picture and what to tell the user.
     *
     * @param rig    the fitted rig, or the fallback
     * @param check  the joints to check (none when not fitted)
     * @param notice one line for the status bar
     * @param fitted whether the rig was fitted (false: the fallback)
     */
    public record Outcome(SkeletonData rig, FitCheck check, String notice, boolean fitted) {
    }

    /**
     * Fits {@code current}, a biped, to the picture; when it is not a biped or the picture cannot
     * be fitted, {@code placed} (the rig placed over the picture's opaque area) with a notice saying why.
     */
    public static Outcome orPlaced(BufferedImage picture, SkeletonData current, SkeletonData placed) {
        if (BackgroundRemoval.needed(picture)) {
            return new Outcome(placed, FitCheck.NONE, "The picture has no transparent background, so the character cannot be "
                    + "told from it: the skeleton is placed over the whole picture. File ▸ Remove Background… makes a flat "
                    + "background transparent", false);
        }
        String problem = notBiped(current);
        if (problem != null) {
            return new Outcome(placed, FitCheck.NONE, "The skeleton is placed over the picture, not fitted: " + problem
                    + ". Fit it by hand (drag its yellow points)", false);
        }
        try {
            return fitted(BipedFit.fit(picture), current);
        } catch (FitException e) {
            return new Outcome(placed, FitCheck.NONE, "Could not fit the skeleton automatically (" + e.getMessage()
                    + "); it is placed over the picture instead: fit it by hand (drag its yellow points)", false);
        }
    }

    /**
     * Fits {@code current}, a biped, to the picture.
     *
     * @throws FitException when the picture cannot be fitted
     * @throws IllegalStateException when {@code current} is not the biped
     */
    public static Outcome refit(BufferedImage picture, SkeletonData current) {
        String problem = notBiped(current);
        if (problem != null) {
            throw new IllegalStateException("Auto-fit places the 19-bone biped, and " + problem);
        }
        if (BackgroundRemoval.needed(picture)) {
            throw new FitException("the picture has no transparent background, so the character cannot be told from it: "
                    + "File ▸ Remove Background… makes a flat background transparent", false);
        }
        return fitted(BipedFit.fit(picture), current);
    }

    private static Outcome fitted(FitResult fit, SkeletonData current) {
        BoneData[] bones = new BoneData[current.boneCount()];
        double[][] moves = new double[current.boneCount()][]; // each bone's move from its old place to its new one
        for (int k = 0; k < current.boneCount(); k++) { // parents first
            int b = current.preorder(k);
            BoneData old = current.bone(b);
            int f = fit.rig().indexOf(old.name());
            if (f >= 0) {
                BoneData n = fit.rig().bone(f);
                bones[b] = old.withPositions(n.startX(), n.startY(), n.endX(), n.endY());
                moves[b] = similarity(old, n);
            } else { // an extra bone (a tail, a weapon, a finger) goes along with its parent
                double[] m = moves[b] = moves[old.parent()];
                bones[b] = old.withPositions(m[0] + m[2] * old.startX() - m[3] * old.startY(), m[1] + m[3] * old.startX() + m[2] * old.startY(),
                        m[0] + m[2] * old.endX() - m[3] * old.endY(), m[1] + m[3] * old.endX() + m[2] * old.endY());
            }
        }
        SkeletonData rig = current.withBones(List.of(bones));
        FitCheck check = FitCheck.of(fit);
        String unsure = check.notice(rig);
        int extra = current.boneCount() - Biped.BONES.size();
        return new Outcome(rig, check, "Skeleton fitted to the picture" + (extra > 0 ? " (its " + extra
                + " bone(s) beyond the biped's carried along with their parents)" : "") + ". " + (unsure != null ? unsure
                : "The fit is sure of every joint; drag a yellow point to correct one"), true);
    }

    /**
     * The turn, uniform scale and shift that carry bone {@code a}'s start and end onto {@code b}'s,
     * as {tx, ty, c, s} with p' = (tx + c x - s y, ty + s x + c y); a shift alone for a zero-length bone.
     */
    private static double[] similarity(BoneData a, BoneData b) {
        double ax = a.endX() - a.startX(), ay = a.endY() - a.startY(), bx = b.endX() - b.startX(), by = b.endY() - b.startY();
        double l2 = ax * ax + ay * ay;
        double c = l2 < 1e-12 ? 1 : (ax * bx + ay * by) / l2, s = l2 < 1e-12 ? 0 : (ax * by - ay * bx) / l2;
        return new double[]{b.startX() - (c * a.startX() - s * a.startY()), b.startY() - (s * a.startX() + c * a.startY()), c, s};
    }

    /**
     * Why {@code rig} does not hold the biped (its 19 bones by name, each hanging from the biped's
     * parent), or null when it does; bones beyond those may hang anywhere.
     */
    static String notBiped(SkeletonData rig) {
        for (int b = 0; b < Biped.BONES.size(); b++) {
            String name = Biped.BONES.get(b);
            int i = rig.indexOf(name);
            if (i < 0) {
                return "this rig has no bone " + name;
            }
            int q = rig.bone(i).parent();
            String want = Biped.parent(b) < 0 ? null : Biped.BONES.get(Biped.parent(b)), got = q < 0 ? null : rig.bone(q).name();
            if (!java.util.Objects.equals(want, got)) {
                return "its bone " + name + " hangs from " + (got == null ? "nothing" : got) + ", not from "
                        + (want == null ? "nothing" : want);
            }
        }
        return null;
    }
}
