package org.posegen.editor;

import org.posegen.editor.document.Document;
import org.posegen.editor.edit.DocumentEdit;
import org.posegen.editor.edit.PoseEdit;
import org.posegen.editor.edit.RotateBoneEdit;
import org.posegen.math.Angles;
import java.util.List;

import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Mirror;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonException;

/**
 * The pose operations of a session, each one edit shown in pose mode: a bone turned by an angle or
 * to an angle, a stored pose loaded, the pose mirrored, any pose set, the rest pose restored.
 * Reached through {@link EditorSession#posing()}.
 */
public final class PoseOperations {
    private final EditorSession session;

    PoseOperations(EditorSession session) {
        this.session = session;
    }

    /**
     * Turns a bone (and its subtree) by {@code radians} counter-clockwise as one edit.
     *
     * @param mergeable whether it may merge with the previous turn of the same bone (keyboard)
     */
    public void rotateBone(int bone, double radians, boolean mergeable) {
        session.checkBone(bone);
        session.batch(() -> {
            session.toPoseMode();
            session.perform(RotateBoneEdit.by(doc(), bone, radians, mergeable));
        });
    }

    /** Turns a bone to the absolute screen angle {@code radians} (0 right, pi/2 up) the shortest way, as one edit. */
    public void setBoneAngle(int bone, double radians) {
        session.checkBone(bone);
        session.batch(() -> {
            session.toPoseMode();
            Skeleton s = new Skeleton(doc().rig());
            doc().pose().applyTo(s);
            double delta = Angles.shortestRotation(s.angle(bone), radians);
            if (Math.abs(delta) >= 1e-12) {
                session.perform(RotateBoneEdit.typed(doc(), bone, delta, DocumentEdit.degrees(Angles.normalize(radians))));
            }
        });
    }

    /**
     * Puts the skeleton into a stored pose (applied to the rest pose, then its IK targets) as one
     * edit. A pose naming bones the rig lacks applies to the bones it has; the session's notice
     * names the others.
     *
     * @return the bones the pose names that the rig lacks (empty when it fits)
     * @throws SkeletonException when an IK target's chain is longer than the rig allows
     */
    public List<String> loadPose(Pose stored) {
        List<String> missing = stored.unknownBones(doc().rig());
        Skeleton s = new Skeleton(doc().rig());
        stored.restrictedTo(doc().rig()).applyTo(s);
        if (!missing.isEmpty()) { // before the edit: the notice is taken when the edit is heard of
            session.notice("Pose " + stored.name() + " applied to the bones this skeleton has; it also names "
                    + Pose.listed(missing) + ", which the skeleton lacks");
        }
        setPose(LocalPose.capture(s), "Load pose " + stored.name());
        return missing;
    }

    /** Mirrors the pose shown about the vertical (left and right swapped) as one edit. */
    public void mirrorPose() {
        Skeleton s = new Skeleton(doc().rig());
        shownPose().applyTo(s);
        Mirror.apply(s);
        setPose(LocalPose.capture(s), "Mirror pose");
    }

    /**
     * The pose edits start from: the playhead's pose on the timeline while it is shown, else the
     * document's (also during a tween into it). What a new key, a mirror or a drag starts from.
     */
    public LocalPose shownPose() {
        return session.display().isPreviewAdoptable() ? LocalPose.of(session.display().previewRotations()) : doc().pose();
    }

    /** Puts the skeleton into {@code p} (local rotations for this rig) as one edit named {@code label}. */
    public void setPose(LocalPose p, String label) {
        if (p.boneCount() != doc().rig().boneCount()) {
            throw new IllegalArgumentException("the pose has " + p.boneCount() + " bones, the rig " + doc().rig().boneCount());
        }
        session.batch(() -> {
            session.toPoseMode();
            session.perform(new PoseEdit(doc(), label, p));
        });
    }

    /** Back to the rest pose, as one edit (nothing happens if already there). */
    public void resetPose() {
        session.batch(() -> {
            session.gestures().cancelGesture();
            session.endPreview();
            if (!doc().pose().isRest()) {
                session.perform(new PoseEdit(doc(), "Reset to rest pose", LocalPose.rest(doc().rig())));
            }
        });
    }

    private Document doc() {
        return session.document();
    }
}
