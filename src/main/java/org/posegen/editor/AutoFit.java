package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitException;
import org.posegen.skeleton.fit.FitResult;

/**
 * The editor's automatic fit: the biped fitted to a picture ({@link BipedFit}) put in place of a
 * rig that is the biped (its 19 bones by name and parent), each bone keeping its reach and draw
 * order. Used on import (where a failure falls back to the rig placed over the picture, with a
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
                    + "File ▸ Remove Background… makes a flat background transparent");
        }
        return fitted(BipedFit.fit(picture), current);
    }

    private static Outcome fitted(FitResult fit, SkeletonData current) {
        List<BoneData> bones = new ArrayList<>();
        for (int b = 0; b < current.boneCount(); b++) {
            BoneData f = fit.rig().bone(fit.rig().indexOf(current.bone(b).name()));
            bones.add(current.bone(b).withPositions(f.startX(), f.startY(), f.endX(), f.endY()));
        }
        SkeletonData rig = current.withBones(bones);
        FitCheck check = FitCheck.of(fit);
        String unsure = check.notice(rig);
        return new Outcome(rig, check, "Skeleton fitted to the picture. " + (unsure != null ? unsure
                : "The fit is sure of every joint; drag a yellow point to correct one"), true);
    }

    /** Why {@code rig} is not the biped (its bones and parents by name), or null when it is. */
    static String notBiped(SkeletonData rig) {
        if (rig.boneCount() != Biped.BONES.size()) {
            return "this rig has " + rig.boneCount() + " bones, not the biped's " + Biped.BONES.size();
        }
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
