package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningMethod;

/** Where no seam is drawn (a sleeve of the shirt's colour), an arm leaves the body along the shortest way across it. */
class JointCutTest {
    static RiggedCharacter character(SeamlessSleeveFigure f) {
        return RiggedCharacter.bind(f.picture, f.rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    @ParameterizedTest
    @ValueSource(doubles = {30, 34})
    void aSeamlessSleeveIsCutStraightAcrossTheArmAtTheArmpit(double armpit) {
        SeamlessSleeveFigure f = SeamlessSleeveFigure.draw(armpit);
        PartMap map = Parts.map(character(f));
        PartGroups g = map.groups();
        SkeletonData rig = g.rig();
        int ua = g.partOf(rig.indexOf("upper_arm_r"));
        short[] l = map.labels();
        int w = map.width(), h = map.height();
        // the cut: upper-arm pixels with a torso pixel beside them
        int n = 0;
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        for (int y = 1; y < h - 1; y++) {
            for (int x = 1; x < w - 1; x++) {
                int i = y * w + x;
                if (l[i] == ua && (l[i - 1] == 0 || l[i + 1] == 0 || l[i - w] == 0 || l[i + w] == 0)) {
                    n++;
                    sx += x;
                    sy += y;
                    sxx += x * x;
                    syy += y * y;
                    sxy += x * y;
                }
            }
        }
        assertTrue(n > 0, "the upper arm touches the torso");
        double mx = sx / n, my = sy / n, cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
        double along = 0.5 * Math.atan2(2 * cxy, cxx - cyy); // the cut's main direction, radians from +x
        var bone = rig.bone(rig.indexOf("upper_arm_r"));
        double boneAngle = Math.atan2(bone.endY() - bone.startY(), bone.endX() - bone.startX());
        double between = Math.toDegrees(Math.abs(Math.atan2(Math.sin(along - boneAngle), Math.cos(along - boneAngle))));
        between = Math.min(between, 180 - between);
        assertTrue(n <= 1.5 * f.armWidth, "cut of " + n + " px for an arm " + f.armWidth + " px wide");
        assertTrue(between >= 70, "cut at " + between + " degrees to the upper arm bone");
        assertEquals(f.armpitY, my, 0.25 * f.armWidth, "the cut's height against the armpit's");
    }
}
