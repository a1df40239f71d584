package org.posegen.editor;

import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.Locale;

import org.posegen.editor.document.Document;
import org.posegen.editor.document.RigState;
import org.posegen.editor.edit.ResetWeightsEdit;
import org.posegen.editor.edit.RigChangeEdit;
import org.posegen.editor.edit.SkinningEdit;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.skeleton.SkeletonException;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;

/**
 * The skeleton operations of a session: structure changes, each one {@link RigChangeEdit} (add,
 * delete, rename a bone, set its reach or draw order, replace or place the rig), and auto skinning
 * with other settings ({@link SkinningEdit}). The rig changes themselves
 * are {@link SkeletonEdits}; this class turns them into edits with the pose and the selection to go
 * with them. Reached through {@link EditorSession#rigOperations()}.
 */
public final class RigOperations {
    private final EditorSession session;

    RigOperations(EditorSession session) {
        this.session = session;
    }

    /** Adds a bone as a child of the selected bone and selects it. */
    public void addBone() {
        int parent = session.selectedBone();
        if (parent < 0) {
            throw new IllegalStateException("select the bone the new bone should hang from first");
        }
        session.gestures().cancelGesture();
        SkeletonData rig = session.rig();
        String name = SkeletonEdits.freshName(rig);
        SkeletonData after = SkeletonEdits.addChild(rig, parent, name, EditorSession.MIN_NEW_BONE_LENGTH);
        session.perform(RigChangeEdit.addBone(doc(), name, rig.bone(parent).name(), session.rigState(),
                new RigState(after, session.pose().withBoneAdded(), after.boneCount() - 1)));
    }

    /**
     * Deletes a bone; its children re-attach to its parent, which becomes selected.
     *
     * @throws SkeletonException for the last bone, or a root with several children
     */
    public void deleteBone(int bone) {
        session.checkBone(bone);
        session.gestures().cancelGesture();
        SkeletonData rig = session.rig();
        SkeletonData after = SkeletonEdits.delete(rig, bone);
        int parent = rig.bone(bone).parent();
        int sel = parent < 0 ? -1 : (parent > bone ? parent - 1 : parent);
        session.perform(RigChangeEdit.deleteBone(doc(), rig.bone(bone).name(), session.rigState(),
                new RigState(after, session.pose().withoutBone(rig, bone), sel)));
    }

    /**
     * Renames a bone (nothing happens for its own name).
     *
     * @throws SkeletonException for a blank name or one in use
     */
    public void renameBone(int bone, String name) {
        session.checkBone(bone);
        String old = session.rig().bone(bone).name();
        if (name != null && name.strip().equals(old)) {
            return;
        }
        session.gestures().cancelGesture();
        SkeletonData after = SkeletonEdits.rename(session.rig(), bone, name);
        property("Rename bone " + old + " to " + after.bone(bone).name(), after, bone);
    }

    /** Replaces the rig (a rig file loaded); rotations carry over by bone name. */
    public void replaceRig(SkeletonData newRig, String label) {
        session.gestures().cancelGesture();
        LocalPose r = session.pose().remapped(session.rig(), newRig);
        session.perform(RigChangeEdit.replaceRig(doc(), label, session.rigState(), new RigState(newRig, r, -1)));
    }

    /**
     * Places a rig fitted to a picture whose opaque area was {@code fittedBox} over this picture's
     * opaque area, replacing the current rig.
     */
    public void placeRig(SkeletonData template, double[] fittedBox, String label) {
        replaceRig(SkeletonEdits.placeOver(template, fittedBox, DocumentLoader.opaqueOrFull(session.picture())), label);
    }

    /**
     * Fits the biped to the picture again ({@link AutoFit}) as one edit, "Auto-fit", in fit mode;
     * the joints the fit is unsure of are drawn in the warning colour and named in the notice.
     *
     * @throws org.posegen.skeleton.fit.FitException when the picture cannot be fitted (nothing changes)
     * @throws IllegalStateException when the rig is not the biped (nothing changes)
     */
    public AutoFit.Outcome autoFit() {
        AutoFit.Outcome o = AutoFit.refit(session.picture(), session.rig());
        session.batch(() -> {
            session.gestures().cancelGesture();
            session.loader().showFit(o);
            session.perform(RigChangeEdit.replaceRig(doc(), "Auto-fit", session.rigState(),
                    new RigState(o.rig(), session.pose().remapped(session.rig(), o.rig()), -1)));
        });
        return o;
    }

    /**
     * Sets how far a bone's skinning influence reaches, as a multiple of sigma (1 = the default),
     * as one edit; the picture is bound again.
     */
    public void setBoneReach(int bone, double reach) {
        session.checkBone(bone);
        if (!(reach > 0) || Double.isInfinite(reach)) {
            throw new IllegalArgumentException("reach must be a positive number, got " + reach);
        }
        BoneData d = session.rig().bone(bone);
        if (d.reach() != reach) {
            session.gestures().cancelGesture();
            property("Set reach of " + d.name() + " to " + trim(reach) + "×",
                    SkeletonEdits.withBone(session.rig(), bone, d.withReach(reach)), bone);
        }
    }

    /** Sets a bone's draw order (larger is drawn in front where parts overlap) as one edit. */
    public void setBoneOrder(int bone, int order) {
        session.checkBone(bone);
        BoneData d = session.rig().bone(bone);
        if (d.order() != order) {
            session.gestures().cancelGesture();
            property("Set draw order of " + d.name() + " to " + order,
                    SkeletonEdits.withBone(session.rig(), bone, d.withOrder(order)), bone);
        }
    }

    /**
     * Auto skinning with {@code s}: an edit when the settings differ, or when painted weights are
     * discarded for computed ones (the same settings again); the binding is made current at once.
     *
     * @return whether an edit was made
     */
    public boolean setSkinning(BindSettings s) {
        if (!Double.isNaN(s.sigma()) && !(s.sigma() > 0)) {
            throw new IllegalArgumentException("sigma must be a positive number of pixels, got " + s.sigma());
        }
        session.gestures().cancelGesture();
        if (!s.equals(doc().settings())) {
            session.perform(new SkinningEdit(doc(), s));
            return true;
        }
        if (doc().paintedNow() != null) { // pressed again: compute afresh instead of the painted map
            session.perform(new ResetWeightsEdit(doc()));
            return true;
        }
        session.rebind();
        return false;
    }

    /** Blends bone motions linearly or rigidly (an edit of the skinning settings; the weights stay). */
    public void setBlendMode(BlendMode m) {
        setSkinning(doc().settings().withBlend(m));
    }

    /** The lowest and the highest draw order of the rig's bones. */
    public static int[] orderRange(SkeletonData rig) {
        int lo = Integer.MAX_VALUE, hi = Integer.MIN_VALUE;
        for (BoneData d : rig.bones()) {
            lo = Math.min(lo, d.order());
            hi = Math.max(hi, d.order());
        }
        return new int[]{lo, hi};
    }

    private void property(String label, SkeletonData after, int bone) {
        session.perform(RigChangeEdit.boneProperty(doc(), label, session.rigState(), new RigState(after, session.pose(), bone)));
    }

    private Document doc() {
        return session.document();
    }

    private static String trim(double v) {
        return new DecimalFormat("0.##", DecimalFormatSymbols.getInstance(Locale.ROOT)).format(v);
    }
}
