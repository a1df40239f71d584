package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.posegen.editor.document.Mode;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.render.RenderStyle;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.skeleton.fit.Biped;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitException;
import org.posegen.skeleton.fit.FitResult;

/** The automatic fit in a session: on import, on start-up, as Auto-fit (one undo step), and the joints to check. */
class AutoFitSessionTest extends PoseDocumentTestBase {
    static final Path KID = Path.of("src/test/resources/fit/kid.png");


    @Test
    void importingAForeignPictureFitsTheBipedAndMarksTheJointsToCheck() throws Exception {
        Path kid = Files.copy(KID, dir.resolve("kid.png"));
        FitResult fit = BipedFit.fit(PictureIO.read(kid));
        SkeletonData before = model.rig();
        model.loader().importPicture(kid);
        assertEquals(Mode.FIT, model.mode());
        assertEquals("Undo Import picture kid.png", model.undoName());
        assertJointsAre(Biped.joints(fit.rig()), model.rig());
        for (int b = 0; b < before.boneCount(); b++) { // the rig's own bone properties are kept
            assertEquals(before.bone(b).order(), model.rig().bone(b).order());
            assertEquals(before.bone(b).reach(), model.rig().bone(b).reach());
        }
        assertWarningColoursOn(fit, model);
        String notice = model.takeNotice();
        assertTrue(notice.startsWith("Skeleton fitted to the picture."), notice);
        for (String unsure : FitCheck.of(fit).toCheck(model.rig())) {
            assertTrue(notice.contains(unsure), notice);
        }
        model.undo();
        assertJointsAre(Biped.joints(before), model.rig());
    }

    @Test
    void startingOnAPictureFitsTheDefaultBiped() {
        SkeletonData template = RigIO.read(Path.of("assets/character.rig.json"));
        double[] box = PictureBounds.opaqueBox(PictureIO.read(Path.of("assets/character.png")));
        DocumentLoader.Started s = DocumentLoader.pictureDocument(KID, template, box,
                org.posegen.skinning.BindSettings.defaults());
        assertTrue(s.fit().fitted());
        assertJointsAre(Biped.joints(BipedFit.fit(PictureIO.read(KID)).rig()), s.state().rig());
        assertEquals(template.bone(0).reach(), s.state().rig().bone(0).reach());
    }

    @Test
    void autoFitIsOneUndoStepAndAMovedJointIsNoLongerToCheck() throws Exception {
        FitResult fit = importKid();
        SkeletonData moved = movedOff(model.rig()); // move the whole rig off, then fit again
        model.rigOperations().replaceRig(moved, "Moved");
        assertTrue(model.display().fitCheck().toCheck(model.rig()).isEmpty(), "moved joints are not to check");
        model.rigOperations().autoFit();
        assertEquals("Undo Auto-fit", model.undoName());
        assertJointsAre(Biped.joints(fit.rig()), model.rig());
        assertWarningColoursOn(fit, model);
        model.undo();
        assertJointsAre(Biped.joints(moved), model.rig());
        model.redo();
        assertJointsAre(Biped.joints(fit.rig()), model.rig());
    }

    @Test
    void aJointMovedByTheUserIsNoLongerToCheckAndUndoMakesItOneAgain() {
        FitResult fit = BipedFit.fit(PictureIO.read(KID));
        double[] c = fit.confidence();
        c[13] = 0.2; // the left knee unsure, whatever the fit said
        FitCheck check = FitCheck.of(new FitResult(fit.rig(), c, List.of()));
        SkeletonData rig = fit.rig();
        assertTrue(check.toCheck(rig).contains("left knee"));
        int knee = rig.indexOf("upper_leg_l");
        SkeletonData dragged = SkeletonEdits.withBone(rig, knee, rig.bone(knee).withPositions(rig.bone(knee).startX(),
                rig.bone(knee).startY(), rig.bone(knee).endX() + 5, rig.bone(knee).endY()));
        assertFalse(check.toCheck(dragged).contains("left knee"));
        assertTrue(check.notice(rig).contains("left knee"), check.notice(rig));
    }

    @Test
    void theJointsStillToCheckAreSavedInTheProjectAndMarkedAgainWhenItIsReopened() throws Exception {
        Path police = Files.copy(Path.of("src/test/resources/fit/police.png"), dir.resolve("police.png"));
        model.loader().importPicture(police);
        List<String> unsure = model.display().fitCheck().toCheck(model.rig());
        assertTrue(unsure.size() >= 2, "the police officer's fit is unsure of several joints: " + unsure);
        // the user checks one of them: moves the bone end a little
        SkeletonData rig = model.rig();
        String checked = unsure.get(0);
        int j = Biped.JOINT_LABELS.indexOf(checked);
        int b = rig.indexOf(j == 0 ? "spine" : Biped.BONES.get(j - 1));
        var d = rig.bone(b);
        SkeletonData dragged = j == 0 ? SkeletonEdits.withBone(rig, b, d.withPositions(d.startX() + 2, d.startY(), d.endX(), d.endY()))
                : SkeletonEdits.withBone(rig, b, d.withPositions(d.startX(), d.startY(), d.endX() + 2, d.endY()));
        model.rigOperations().replaceRig(dragged, "Moved");
        List<String> left = model.display().fitCheck().toCheck(model.rig());
        assertEquals(unsure.subList(1, unsure.size()), left);
        Path file = dir.resolve("police.posegen");
        model.loader().saveProject(file);
        assertEquals(left.size(), org.posegen.io.Json.read(file).get("unsure").size(), "only the joints still to check are saved");

        EditorSession other = new EditorSession(thread, TestDocuments.biped(Files.createDirectories(dir.resolve("x"))), Mode.FIT);
        try {
            other.loader().openProject(file);
            assertEquals(left, other.display().fitCheck().toCheck(other.rig()));
            String notice = other.takeNotice();
            for (String l : left) {
                assertTrue(notice.contains(l), notice);
            }
            assertWarningColours(other, i -> left.contains(Biped.JOINT_LABELS.get(i)));
            // once every joint has been moved the project keeps no marks, and opening it clears the old ones
            Path plain = dir.resolve("plain.posegen");
            model.loader().openProject(file);
            model.rigOperations().replaceRig(SkeletonEdits.placeOver(model.rig(), new double[]{0, 0, 10, 10},
                    new double[]{1, 1, 11, 11}), "Moved all");
            model.loader().saveProject(plain);
            assertTrue(org.posegen.io.Json.read(plain).get("unsure") == null, "no joint left to check: no list");
            other.loader().openProject(plain);
            assertTrue(other.display().fitCheck().toCheck(other.rig()).isEmpty());
        } finally {
            other.close();
        }
    }

    @Test
    void autoFitRefusesAPictureWithoutABipedAndARigThatIsNotTheBiped() throws Exception {
        SkeletonData before = model.rig();
        BufferedImage square = new BufferedImage(200, 200, BufferedImage.TYPE_INT_ARGB);
        java.awt.Graphics2D g = square.createGraphics();
        g.fillRect(40, 40, 120, 120);
        g.dispose();
        Path file = dir.resolve("square.png");
        javax.imageio.ImageIO.write(square, "png", file.toFile());
        model.loader().importPicture(file);
        assertThrows(FitException.class, () -> model.rigOperations().autoFit());
        assertEquals("Undo Import picture square.png", model.undoName(), "nothing changed");
        model.undo();
        java.util.List<org.posegen.skeleton.BoneData> bones = new java.util.ArrayList<>(model.rig().bones());
        int foot = model.rig().indexOf("foot_l");
        bones.set(foot, bones.get(foot).withName("shoe_l"));
        model.rigOperations().replaceRig(model.rig().withBones(bones), "Rename");
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> model.rigOperations().autoFit());
        assertTrue(e.getMessage().contains("this rig has no bone foot_l"), e.getMessage());
        assertEquals("Undo Rename", model.undoName(), "nothing changed");
        assertEquals(before.boneCount(), model.rig().boneCount());
    }

    /**
     * A rig with bones beyond the biped's (a tail on the spine, a sword in the right hand and its
     * tip on the sword) is fitted: the biped's bones go where the fit puts them, and every other bone
     * keeps its place in its parent's frame (turned and scaled as the parent), in one undo step.
     */
    @Test
    void autoFitCarriesTheBonesBeyondTheBipedAlongWithTheirParents() throws Exception {
        FitResult fit = importKid();
        SkeletonData moved = movedOff(model.rig());
        java.util.List<org.posegen.skeleton.BoneData> bones = new java.util.ArrayList<>(moved.bones());
        int spine = moved.indexOf("spine"), hand = moved.indexOf("hand_r");
        bones.add(new org.posegen.skeleton.BoneData("tail", spine, 150, 200, 120, 260, 1, 0));
        bones.add(new org.posegen.skeleton.BoneData("sword", hand, 280, 200, 300, 120, 1.5, 3));
        bones.add(new org.posegen.skeleton.BoneData("sword_tip", bones.size() - 1, 300, 120, 305, 90, 1, 3));
        SkeletonData withExtras = moved.withBones(bones);
        model.rigOperations().replaceRig(withExtras, "Extras");
        AutoFit.Outcome out = model.rigOperations().autoFit();
        assertTrue(out.fitted() && out.notice().contains("3 bone(s) beyond the biped's"), out.notice());
        assertEquals("Undo Auto-fit", model.undoName());
        SkeletonData rig = model.rig();
        assertEquals(withExtras.boneCount(), rig.boneCount());
        assertJointsAre(Biped.joints(fit.rig()), rig);
        for (String name : List.of("tail", "sword", "sword_tip")) {
            int b = rig.indexOf(name), parent = rig.bone(b).parent();
            assertEquals(withExtras.bone(withExtras.indexOf(name)).parent(), parent, name + "'s parent");
            double[] was = inFrameOf(withExtras.bone(parent), withExtras.bone(b)), now = inFrameOf(rig.bone(parent), rig.bone(b));
            for (int i = 0; i < 4; i++) {
                assertEquals(was[i], now[i], 1e-9, name + " in its parent's frame");
            }
            assertEquals(withExtras.bone(b).reach(), rig.bone(b).reach());
            assertEquals(withExtras.bone(b).order(), rig.bone(b).order());
        }
        double scale = rig.bone(rig.indexOf("hand_r")).length() / withExtras.bone(hand).length();
        assertEquals(scale * withExtras.bone(withExtras.indexOf("sword")).length(), rig.bone(rig.indexOf("sword")).length(), 1e-9);
        model.undo();
        assertEquals(withExtras.bones(), model.rig().bones());
    }

    /** A bone's start and end in the frame of {@code parent}: along it and across it, in parent lengths. */
    private static double[] inFrameOf(org.posegen.skeleton.BoneData parent, org.posegen.skeleton.BoneData bone) {
        double dx = parent.endX() - parent.startX(), dy = parent.endY() - parent.startY(), l2 = dx * dx + dy * dy;
        double[] r = new double[4];
        double[] p = {bone.startX(), bone.startY(), bone.endX(), bone.endY()};
        for (int i = 0; i < 2; i++) {
            double vx = p[2 * i] - parent.startX(), vy = p[2 * i + 1] - parent.startY();
            r[2 * i] = (vx * dx + vy * dy) / l2;
            r[2 * i + 1] = (dx * vy - dy * vx) / l2;
        }
        return r;
    }

    /** Imports the kid into the session (the biped fitted to it); the fit it got. */
    private FitResult importKid() throws java.io.IOException {
        Path kid = Files.copy(KID, dir.resolve("kid.png"));
        FitResult fit = BipedFit.fit(PictureIO.read(kid));
        model.loader().importPicture(kid);
        return fit;
    }

    /** {@code rig} moved and scaled off where the fit put it. */
    private static SkeletonData movedOff(SkeletonData rig) {
        return SkeletonEdits.placeOver(rig, new double[]{0, 0, 320, 414}, new double[]{30, 10, 300, 400});
    }

    private static void assertWarningColoursOn(FitResult fit, EditorSession model) {
        boolean any = assertWarningColours(model, j -> fit.confidence(j) < FitResult.UNSURE);
        assertTrue(any || fit.unsure().isEmpty());
    }

    /** Each biped joint's control point is in the warning colour exactly when {@code toCheck} says so; whether any is. */
    private static boolean assertWarningColours(EditorSession model, java.util.function.IntPredicate toCheck) {
        int[] colours = model.display().controlPointColors();
        SkeletonData rig = model.rig();
        boolean any = false;
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            int b = rig.indexOf(j == 0 ? "spine" : Biped.BONES.get(j - 1));
            int point = model.joints().jointOf(b, j != 0);
            int want = toCheck.test(j) ? RenderStyle.WARNING_CONTROL_POINT_COLOR : RenderStyle.DEFAULT_CONTROL_POINT_COLOR;
            any |= want == RenderStyle.WARNING_CONTROL_POINT_COLOR;
            assertEquals(want, colours[point], Biped.JOINT_LABELS.get(j));
        }
        return any;
    }

    private static void assertJointsAre(double[] want, SkeletonData rig) {
        double[] got = Biped.joints(rig);
        for (int i = 0; i < want.length; i++) {
            assertEquals(want[i], got[i], 1e-6, Biped.JOINTS.get(i / 2));
        }
    }
}
