package org.posegen.skeleton.fit;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonException;

/**
 * Fits the 19-bone biped to a character picture from its alpha channel (and, where the outline does
 * not show them, the drawn lines of an arm over the body and the colours of a garment over the hips): the silhouette's
 * distance transform and pruned medial skeleton give the head, hands and feet and the paths
 * between them, and the widths along those paths place the joints ({@link Placement}). The fit
 * runs on the silhouette and on its mirror image and averages the two (the mirror's left and right
 * swapped back), so a picture mirrored left-right gets exactly the mirrored rig.
 */
public final class BipedFit {
    private BipedFit() {
    }

    /**
     * Fits the biped to a picture.
     *
     * @throws FitException when the picture has no opaque pixels, shows several characters, or its
     *                      silhouette is not a recognisable biped
     */
    public static FitResult fit(BufferedImage picture) {
        WorkMask m = WorkMask.of(picture);
        Ink ink = Ink.of(picture, m);
        Placement a = null, b = null;
        FitException failure = null;
        try {
            a = Placement.fit(m, ink);
        } catch (FitException e) {
            failure = e;
        }
        try {
            b = Placement.fit(m.mirrored(), ink.mirrored());
        } catch (FitException e) {
            failure = failure == null ? e : failure;
        }
        if (a == null && b == null) {
            if (!org.posegen.picture.FlatBackground.hasTransparency(picture)) {
                throw new FitException("the picture has no transparent background, so the character cannot be told from it"
                        + " (fitting reads the outline from the alpha channel): make the background transparent first,"
                        + " e.g. with the editor's File ▸ Remove Background…", false);
            }
            throw failure;
        }
        double[] cells = new double[2 * Biped.JOINT_COUNT];
        double[] conf = new double[Biped.JOINT_COUNT];
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            int mj = Biped.mirrorJoint(j);
            double n = 0;
            if (a != null) {
                cells[2 * j] += a.joints[2 * j];
                cells[2 * j + 1] += a.joints[2 * j + 1];
                conf[j] += a.confidence[j];
                n++;
            }
            if (b != null) {
                cells[2 * j] += m.w - b.joints[2 * mj];
                cells[2 * j + 1] += b.joints[2 * mj + 1];
                conf[j] += b.confidence[mj];
                n++;
            }
            cells[2 * j] /= n;
            cells[2 * j + 1] /= n;
            conf[j] /= n;
        }
        List<String> notes = new ArrayList<>(m.notes);
        if (a == null || b == null) {
            notes.add("only one of the silhouette and its mirror image could be fitted: " + failure.getMessage());
            for (int j = 0; j < conf.length; j++) {
                conf[j] *= 0.8;
            }
        }
        double[] joints = new double[cells.length];
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            joints[2 * j] = m.pictureX(cells[2 * j]);
            joints[2 * j + 1] = m.pictureY(cells[2 * j + 1]);
        }
        SkeletonData rig;
        try {
            rig = Biped.rig(joints);
        } catch (SkeletonException e) {
            throw new FitException("no recognisable biped: the joints found make an invalid skeleton (" + e.getMessage() + ")");
        }
        String crossing = Crossings.find(rig);
        if (crossing != null) {
            throw new FitException("no recognisable biped: the joints found would make crossed bones (" + crossing + ")");
        }
        String off = offBody(m, cells);
        if (off != null) {
            throw new FitException("no recognisable biped: its " + off + " would lie outside the silhouette (two characters"
                    + " touching, or a figure that is not a standing person)");
        }
        return new FitResult(rig, conf, notes);
    }

    /**
     * The first of the body's own joints (pelvis, middle of the shoulder line, chin) that lies off the
     * working mask by more than one cell (two for the chin, which a head drawn apart may leave in
     * the gap), or null: a fit that puts them in the air matched the biped to something else.
     */
    private static String offBody(WorkMask m, double[] cells) {
        for (int j = 0; j < 3; j++) {
            int r = j == 2 ? 2 : 1, cx = (int) Math.floor(cells[2 * j]), cy = (int) Math.floor(cells[2 * j + 1]);
            boolean near = false;
            for (int y = Math.max(0, cy - r); y <= Math.min(m.h - 1, cy + r) && !near; y++) {
                for (int x = Math.max(0, cx - r); x <= Math.min(m.w - 1, cx + r) && !near; x++) {
                    near = m.in[y * m.w + x];
                }
            }
            if (!near) {
                return Biped.JOINT_LABELS.get(j);
            }
        }
        return null;
    }
}
