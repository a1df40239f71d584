package org.posegen.editor;

import org.posegen.editor.document.Mode;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.io.InputException;
import org.posegen.skinning.BindSettings;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonException;
import org.posegen.skinning.SkinningMethod;

class EditorSessionTest {
    private static final double EPS = 1e-4;

    @TempDir
    Path dir;
    private final ModelThread thread = new ModelThread();
    private EditorSession model;
    private final List<Change> changes = new ArrayList<>();

    @BeforeEach
    void open() throws Exception {
        model = TestDocuments.model(thread, dir, Mode.POSE);
        model.addListener(changes::addAll);
    }

    @AfterEach
    void close() {
        model.close();
    }

    private int bone(String name) {
        return model.rig().indexOf(name);
    }

    private double deg(double radians) {
        return Math.toDegrees(radians);
    }

    @Test
    void startsBoundCleanAndWithoutHistory() {
        assertTrue(model.isBound());
        assertFalse(model.isDirty());
        assertFalse(model.canUndo());
        assertEquals("Undo", model.undoName());
        assertNull(model.controlPoints(), "no control points in pose mode");
    }

    @Test
    void fitModeShowsTheRestPoseAndPoseModeThePose() {
        int arm = bone("upper_arm_l");
        model.posing().rotateBone(arm, Math.toRadians(30), false);
        float[] posed = model.positions().clone();
        double posedAngle = model.display().angle(arm);
        model.setMode(Mode.FIT);
        assertArrayEquals(model.mesh().restPositions(), model.positions(), "fitting shows the picture at rest");
        assertEquals(deg(new org.posegen.skeleton.Skeleton(model.rig()).angle(arm)), deg(model.display().angle(arm)), EPS);
        assertNotNull(model.controlPoints());
        model.setMode(Mode.POSE);
        assertArrayEquals(posed, model.positions(), 1e-3f);
        assertEquals(posedAngle, model.display().angle(arm), 1e-6);
    }

    @Test
    void aClickRotationIsOneNamedEdit() {
        int arm = bone("upper_arm_l");
        double before = model.display().angle(arm);
        double child = model.display().angle(bone("lower_arm_l"));
        model.posing().rotateBone(arm, Math.toRadians(3), false);
        assertEquals(3, deg(model.display().angle(arm) - before), 1e-3);
        assertEquals(3, deg(model.display().angle(bone("lower_arm_l")) - child), 1e-3, "children follow");
        assertEquals("Undo Rotate upper_arm_l by 3°", model.undoName());
        model.undo();
        assertEquals(before, model.display().angle(arm), 1e-9);
    }

    @Test
    void keyboardTurnsOfOneBoneMerge() {
        int arm = bone("upper_arm_l");
        for (int i = 0; i < 4; i++) {
            model.posing().rotateBone(arm, Math.toRadians(1), true);
        }
        model.posing().rotateBone(arm, Math.toRadians(-10), true);
        assertEquals("Undo Rotate upper_arm_l by -6°", model.undoName());
        model.posing().rotateBone(bone("head"), Math.toRadians(1), true);
        model.undo();
        model.undo();
        assertFalse(model.canUndo());
    }

    @Test
    void aTypedAngleIsReachedTheShortestWay() {
        int arm = bone("lower_arm_r");
        model.posing().setBoneAngle(arm, Math.toRadians(35));
        assertEquals(35, deg(model.display().angle(arm)), 1e-3);
        assertEquals("Undo Set angle of lower_arm_r to 35°", model.undoName());
        model.posing().setBoneAngle(arm, Math.toRadians(35));
        model.undo();
        assertFalse(model.canUndo(), "setting the same angle again is no edit");
    }

    @Test
    void loadingAStoredPoseMatchesTheCoreAndIsUndoable() {
        model.posing().rotateBone(bone("head"), 0.5, false);
        Pose wave = new Pose("wave", Map.of("upper_arm_r", 40.0, "lower_arm_r", 95.0, "head", 84.0));
        model.posing().loadPose(wave);
        RiggedCharacter reference = RiggedCharacter.bind(model.picture(), model.rig(), model.settings(),
                model.settings().canvasFor(model.picture()), model.character().weights());
        reference.applyPose(wave);
        assertArrayEquals(reference.positions(), model.positions(), 1e-2f, "from the rest pose");
        assertEquals(95, deg(model.display().angle(bone("lower_arm_r"))), 1e-3);
        assertEquals("Undo Load pose wave", model.undoName());
        model.undo();
        assertEquals(0.5, model.pose().rotation(bone("head")), 1e-9);
        model.posing().resetPose();
        assertTrue(model.pose().isRest());
        assertEquals("Undo Reset to rest pose", model.undoName());
    }

    @Test
    void aPoseNamingAnUnknownBoneAppliesToTheBonesTheRigHas() {
        Pose odd = new Pose("odd", Map.of("tail", 10.0, "head", 70.0));
        model.posing().loadPose(odd);
        assertEquals(70, deg(model.display().angle(bone("head"))), 1e-6);
        String n = model.takeNotice();
        assertTrue(n != null && n.contains("tail"), n);
        assertEquals("Undo Load pose odd", model.undoName());
    }

    @Test
    void previewDoesNotChangeTheDocument() {
        double[] r = model.pose().toArray();
        r[bone("head")] = 1;
        model.previewRotations(r);
        assertTrue(model.isPreviewing());
        assertEquals(0, model.pose().rotation(bone("head")), 0);
        assertFalse(model.isDirty());
        model.endPreview();
        assertEquals(0, model.pose().rotation(bone("head")), 0);
    }

    @Test
    void addingABoneHangsItFromTheSelectedOne() {
        assertThrows(IllegalStateException.class, () -> model.rigOperations().addBone());
        int hand = bone("hand_l");
        model.selectBone(hand);
        model.rigOperations().addBone();
        SkeletonData r = model.rig();
        assertEquals(20, r.boneCount());
        BoneData added = r.bone(19);
        assertEquals(hand, added.parent());
        assertEquals(35, added.startX(), EPS);
        assertEquals(157, added.startY(), EPS);
        assertEquals(19, model.selectedBone());
        assertEquals(Mode.FIT, model.mode());
        assertEquals("Undo Add bone " + added.name() + " to hand_l", model.undoName());
        assertEquals(20, model.pose().boneCount());
        model.undo();
        assertEquals(19, model.rig().boneCount());
    }

    /** A listener (the status bar) reads the selected bone's drawn angle on every change, also the mode change. */
    @Test
    void listenersSeeAConsistentModelWhileBonesAreAddedAndDeletedInPoseMode() {
        List<String> seen = new ArrayList<>();
        model.addListener(c -> {
            int b = model.selectedBone();
            assertEquals(model.rig().boneCount(), model.pose().boneCount(), "rotations during " + c);
            if (b >= 0) {
                seen.add(c + " " + model.rig().bone(b).name() + " " + deg(model.display().angle(b)));
            }
        });
        model.posing().rotateBone(bone("head"), Math.toRadians(30), false);
        model.selectBone(bone("head"));
        model.rigOperations().addBone(); // pose mode -> fit mode, 19 -> 20 bones
        assertEquals(20, model.rig().boneCount());
        model.setMode(Mode.POSE);
        model.undo();
        model.redo();
        model.rigOperations().deleteBone(model.selectedBone());
        model.undo();
        assertEquals(20, model.rig().boneCount());
        assertFalse(seen.isEmpty());
    }

    @Test
    void deletingABoneReattachesItsChildren() {
        int upper = bone("upper_arm_l");
        model.posing().rotateBone(upper, Math.toRadians(20), false);
        double forearm = model.display().angle(bone("lower_arm_l"));
        model.rigOperations().deleteBone(upper);
        SkeletonData r = model.rig();
        assertEquals(18, r.boneCount());
        assertEquals(-1, r.indexOf("upper_arm_l"));
        assertEquals(r.indexOf("shoulder_l"), r.bone(r.indexOf("lower_arm_l")).parent());
        model.setMode(Mode.POSE);
        assertEquals(forearm, model.display().angle(r.indexOf("lower_arm_l")), 1e-6, "the forearm keeps its posed direction");
        assertEquals("Undo Delete bone upper_arm_l", model.undoName());
        model.undo();
        assertEquals(19, model.rig().boneCount());
        assertThrows(SkeletonException.class, () -> model.rigOperations().deleteBone(bone("spine")), "a root with four children");
    }

    @Test
    void renamingIsCheckedAndKeepsTheBinding() {
        int hand = bone("hand_l");
        assertThrows(SkeletonException.class, () -> model.rigOperations().renameBone(hand, "head"));
        assertThrows(SkeletonException.class, () -> model.rigOperations().renameBone(hand, "  "));
        model.rigOperations().renameBone(hand, "paw_l");
        assertEquals("paw_l", model.rig().bone(hand).name());
        assertTrue(model.isBound(), "same geometry, same weights, no new binding");
        assertFalse(model.binding().isBinding());
        assertEquals("Undo Rename bone hand_l to paw_l", model.undoName());
        model.undo();
        assertEquals("hand_l", model.rig().bone(hand).name());
    }

    @Test
    void fittingRebindsInTheBackgroundAndUndoUsesTheCache() {
        model.setMode(Mode.FIT);
        RiggedCharacter before = model.character();
        model.gestures().beginJointDrag(model.joints().jointOf(bone("hand_r"), true));
        model.gestures().dragJointTo(380, 190);
        model.gestures().endGesture();
        assertFalse(model.isBound());
        assertTrue(model.binding().isBinding());
        assertTrue(changes.contains(Change.BINDING));
        thread.awaitBinding(model);
        assertTrue(model.isBound());
        assertNotEquals(before, model.character());
        model.undo();
        assertTrue(model.isBound(), "weights of the rig before come from the cache");
        assertFalse(model.binding().isBinding());
        assertSame(before.weights(), model.character().weights());
    }

    @Test
    void skinningSettingsAreAnEdit() {
        BindSettings binary = model.settings().withMethod(SkinningMethod.BINARY);
        assertTrue(model.rigOperations().setSkinning(binary));
        assertEquals("Undo Auto skinning (binary)", model.undoName());
        thread.awaitBinding(model);
        assertTrue(model.isBound());
        assertEquals(SkinningMethod.BINARY, model.character().settings().method());
        float w = model.character().weights().get(0, model.character().weights().dominantBone(0));
        assertEquals(1f, w, 0f, "binary: one bone per vertex");
        assertTrue(model.rigOperations().setSkinning(model.settings().withMethod(SkinningMethod.GAUSSIAN).withSigma(12)));
        assertEquals("Undo Auto skinning (gaussian, sigma 12.0 px)", model.undoName());
        thread.awaitBinding(model);
        assertEquals(12, model.settings().effectiveSigma(model.mesh()), 0);
        assertFalse(model.rigOperations().setSkinning(model.settings()), "the same settings are no edit");
        model.undo();
        model.undo();
        assertEquals(SkinningMethod.GAUSSIAN, model.settings().method());
        assertTrue(Double.isNaN(model.settings().sigma()));
        assertTrue(model.isBound());
    }

    @Test
    void importingAPictureThatCannotBeFittedPlacesTheSkeletonOverItsOpaqueArea() throws Exception {
        // A plain rectangle (no biped to fit) at about half the figure's size, moved: the rig must follow.
        BufferedImage small = new BufferedImage(300, 300, BufferedImage.TYPE_INT_ARGB);
        java.awt.Graphics2D g = small.createGraphics();
        double[] box = PictureBounds.opaqueBox(model.picture());
        g.setColor(java.awt.Color.ORANGE);
        g.fillRect(50 + (int) box[0] / 2, 20 + (int) box[1] / 2, (int) (box[2] - box[0]) / 2, (int) (box[3] - box[1]) / 2);
        g.dispose();
        Path file = dir.resolve("small.png");
        ImageIO.write(small, "png", file.toFile());
        BoneData head = model.rig().bone(bone("head"));

        model.loader().importPicture(file);
        String notice = model.takeNotice();
        assertTrue(notice.startsWith("Could not fit the skeleton automatically (no recognisable biped"), notice);
        assertEquals(Mode.FIT, model.mode());
        assertEquals(300, model.picture().getWidth());
        assertEquals(file.toAbsolutePath(), model.document().picturePath());
        assertEquals("Undo Import picture small.png", model.undoName());
        double[] nb = PictureBounds.opaqueBox(model.picture());
        BoneData moved = model.rig().bone(bone("head"));
        double expectX = nb[0] + (head.endX() - box[0]) * (nb[2] - nb[0]) / (box[2] - box[0]);
        assertEquals(expectX, moved.endX(), 0.01);
        assertEquals(50 + head.endX() / 2, moved.endX(), 1.5, "about where the head went");
        assertEquals(20 + head.endY() / 2, moved.endY(), 1.5);
        thread.awaitBinding(model);
        assertTrue(model.isBound());

        model.undo();
        assertEquals(TestDocuments.W, model.picture().getWidth());
        assertEquals(head.endX(), model.rig().bone(bone("head")).endX(), EPS);
        assertEquals(Mode.POSE, model.mode());
    }

    @Test
    void badPicturesAreRefusedAndNothingChanges() throws Exception {
        Path corrupt = dir.resolve("corrupt.png");
        Files.write(corrupt, new byte[]{(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10, 0, 0, 0, 13, 'I', 'H'});
        InputException e = assertThrows(InputException.class, () -> model.loader().importPicture(corrupt));
        assertTrue(e.getMessage().contains("corrupt.png"), e.getMessage());
        Path clear = dir.resolve("clear.png");
        ImageIO.write(new BufferedImage(20, 20, BufferedImage.TYPE_INT_ARGB), "png", clear.toFile());
        e = assertThrows(InputException.class, () -> model.loader().importPicture(clear));
        assertTrue(e.getMessage().contains("fully transparent"), e.getMessage());
        assertThrows(InputException.class, () -> model.loader().importPicture(dir.resolve("missing.png")));
        assertFalse(model.canUndo());
        assertEquals(TestDocuments.W, model.picture().getWidth());
    }

    @Test
    void dirtyFollowsTheSavePointThroughUndoAndRedo() {
        Path project = dir.resolve("p.posegen");
        model.posing().rotateBone(bone("head"), 0.1, false);
        assertTrue(model.isDirty());
        model.loader().saveProject(project);
        assertFalse(model.isDirty());
        assertEquals(project.toAbsolutePath(), model.projectFile());
        model.undo();
        assertTrue(model.isDirty());
        model.redo();
        assertFalse(model.isDirty());
        model.posing().rotateBone(bone("head"), 0.1, true);
        model.posing().rotateBone(bone("head"), 0.1, true);
        model.undo();
        assertFalse(model.isDirty(), "keyboard turns do not merge into the saved edit");
    }

    @Test
    void replacingTheRigCarriesRotationsByName() {
        model.posing().rotateBone(bone("head"), 0.3, false);
        SkeletonData other = SkeletonEdits.rename(model.rig(), bone("neck"), "collar");
        model.rigOperations().replaceRig(other, "Load rig other.rig.json");
        assertEquals(0.3, model.pose().rotation(bone("head")), 1e-9);
        assertEquals("Undo Load rig other.rig.json", model.undoName());
        assertEquals(Mode.FIT, model.mode());
    }
}
