package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skinning.BindSettings;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningMethod;

/**
 * The automatic part map on the default character and on figures whose arms hang over the torso (the
 * structural properties on every figure: {@link PartStructureTest}).
 */
class PartMapTest {
    static RiggedCharacter defaultCharacter() {
        BufferedImage pic = PictureIO.read(java.nio.file.Path.of("assets/character.png"));
        SkeletonData rig = RigIO.read(java.nio.file.Path.of("assets/character.rig.json"));
        return RiggedCharacter.bind(pic, rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    static RiggedCharacter figure(HangingArmFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    @Test
    void defaultBipedGroupsBonesIntoTheTenBodyParts() {
        PartGroups g = PartGroups.of(defaultCharacter().rig());
        assertEquals(10, g.partCount());
        SkeletonData rig = g.rig();
        assertEquals(0, g.partOf(rig.indexOf("shoulder_l")));
        assertEquals(0, g.partOf(rig.indexOf("hip_r")));
        assertEquals(g.partOf(rig.indexOf("neck")), g.partOf(rig.indexOf("head")));
        assertEquals(g.partOf(rig.indexOf("lower_arm_l")), g.partOf(rig.indexOf("hand_l")));
        assertEquals(g.partOf(rig.indexOf("lower_leg_r")), g.partOf(rig.indexOf("foot_r")));
        assertTrue(g.partOf(rig.indexOf("upper_arm_l")) != g.partOf(rig.indexOf("lower_arm_l")));
        // arms (order 3) in front of the torso (1), legs (0) behind it
        assertTrue(g.drawRank(g.partOf(rig.indexOf("upper_arm_l"))) > g.drawRank(0));
        assertTrue(g.drawRank(g.partOf(rig.indexOf("upper_leg_l"))) < g.drawRank(0));
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2})
    void theHangingArmIsCutFromTheTorsoAlongItsOutline(int variant) {
        HangingArmFigure f = HangingArmFigure.draw(variant);
        PartMap map = Parts.map(figure(f));
        PartGroups g = map.groups();
        int ua = g.partOf(f.rig.indexOf("upper_arm_r")), fa = g.partOf(f.rig.indexOf("lower_arm_r"));
        int armPixels = 0, armRight = 0, torsoPixels = 0, torsoRight = 0;
        for (int i = 0; i < f.armR.length; i++) {
            int l = map.labels()[i];
            if (l < 0) {
                continue;
            }
            if (f.armR[i]) {
                armPixels++;
                armRight += l == ua || l == fa ? 1 : 0;
            } else if (f.torso[i] && i % f.width > f.width / 2) { // the right half: the left arm covers the other
                torsoPixels++;
                torsoRight += l == 0 ? 1 : 0;
            }
        }
        assertTrue(armRight >= 0.95 * armPixels, "arm pixels in the arm's parts: " + armRight + " of " + armPixels);
        assertTrue(torsoRight >= 0.95 * torsoPixels, "torso pixels in the torso: " + torsoRight + " of " + torsoPixels);
    }
}
