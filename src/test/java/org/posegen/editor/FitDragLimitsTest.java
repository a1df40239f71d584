package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;


import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Mode;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Joints;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;

/** Joints and bones dragged while fitting stay within the picture plus a margin (issue 11 item 15). */
class FitDragLimitsTest extends PoseDocumentTestBase {
    @Override
    Mode startMode() {
        return Mode.FIT;
    }

    @Test
    void aJointDraggedFarOutsideThePictureStopsAtTheMargin() {
        // 400 x 500 picture: the margin is a quarter of 500, 125 px
        double[] limits = FitDrag.pictureLimits(TestDocuments.W, TestDocuments.H);
        assertEquals(-125, limits[0]);
        assertEquals(525, limits[2]);
        assertEquals(625, limits[3]);
        int hand = model.rig().indexOf("hand_r");
        model.gestures().beginJointDrag(model.joints().jointOf(hand, true));
        model.gestures().dragJointTo(9734, -3000);
        model.gestures().endGesture();
        BoneData h = model.rig().bone(hand);
        assertEquals(525, h.endX(), 1e-9);
        assertEquals(-125, h.endY(), 1e-9);
        model.gestures().beginJointDrag(model.joints().jointOf(hand, true));
        model.gestures().dragJointTo(300, 200);
        model.gestures().endGesture();
        assertEquals(300, model.rig().bone(hand).endX(), 1e-9, "inside, the joint goes where it is dragged");
    }

    @Test
    void aBoneDraggedByItsMiddleKeepsItsWholeSubtreeWithinTheMargin() {
        int arm = model.rig().indexOf("upper_arm_r");
        double handX = model.rig().bone(model.rig().indexOf("hand_r")).endX();
        model.gestures().beginBoneMove(arm);
        model.gestures().dragBoneBy(10_000, 0);
        model.gestures().endGesture();
        assertEquals(525, model.rig().bone(model.rig().indexOf("hand_r")).endX(), 1e-9, "the subtree's farthest end at the limit");
        assertEquals(525 - handX, model.rig().bone(arm).startX() - 240, 1e-9, "the whole subtree moved by the same amount");
    }

    @Test
    void aJointAlreadyOutsideMayStayButNotGoFarther() {
        SkeletonData rig = model.rig();
        int hand = rig.indexOf("hand_r");
        BoneData h = rig.bone(hand);
        SkeletonData far = SkeletonEdits.withBone(rig, hand, h.withPositions(h.startX(), h.startY(), 900, h.endY()));
        FitDrag d = FitDrag.joint(far, Joints.of(far), Joints.of(far).jointOf(hand, true))
                .within(FitDrag.pictureLimits(TestDocuments.W, TestDocuments.H));
        assertTrue(d.moveJointTo(950, 157));
        assertEquals(900, d.work()[4 * hand + 2], 1e-9);
        assertTrue(d.moveJointTo(700, 157));
        assertEquals(700, d.work()[4 * hand + 2], 1e-9);
    }

    @Test
    void theDefaultSigmaComesFromTheCharactersOpaqueAreaNotFromTheBones() {
        float[] p = model.mesh().restPositions();
        double x0 = Double.MAX_VALUE, y0 = Double.MAX_VALUE, x1 = -Double.MAX_VALUE, y1 = -Double.MAX_VALUE;
        for (int i = 0; i < p.length; i += 2) {
            x0 = Math.min(x0, p[i]);
            x1 = Math.max(x1, p[i]);
            y0 = Math.min(y0, p[i + 1]);
            y1 = Math.max(y1, p[i + 1]);
        }
        double[] opaque = PictureBounds.opaqueBox(model.picture());
        assertTrue(x0 <= opaque[0] && x1 >= opaque[2] && x1 - x0 <= opaque[2] - opaque[0] + 2 * 10, "the trimmed canvas covers the opaque area to a cell");
        double sigma = model.settings().effectiveSigma(model.mesh());
        assertEquals(0.03 * Math.hypot(x1 - x0, y1 - y0), sigma, 1e-9);
        // a joint put 9,734 px away (a rig loaded, not dragged) leaves the default sigma, so every weight, as it was
        SkeletonData rig = model.rig();
        int hand = rig.indexOf("hand_r");
        BoneData h = rig.bone(hand);
        model.rigOperations().replaceRig(SkeletonEdits.withBone(rig, hand, h.withPositions(h.startX(), h.startY(), 9734, h.endY())), "Far");
        assertEquals(sigma, model.settings().effectiveSigma(model.mesh()), 0);
    }
}
