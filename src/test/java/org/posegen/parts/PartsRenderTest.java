package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;
import org.posegen.testutil.SharedRenderer;

/**
 * Raising a hanging arm with body parts through a real offscreen OpenGL context, on all four
 * hanging-arm figures (the rest pose on every figure: {@link PartStructureTest}).
 */
class PartsRenderTest {
    @RegisterExtension
    static final SharedRenderer GL = new SharedRenderer();

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3})
    void raisingAHangingArmTearsNothing(int variant) {
        HangingArmFigure f = HangingArmFigure.draw(variant);
        for (SkinningMethod m : SkinningMethod.values()) {
            for (BlendMode b : BlendMode.values()) {
                BindSettings s = BindSettings.defaults().withMethod(m).withBlend(b);
                for (double angle : new double[]{290, 330}) {
                    ArmRaise.Result r = ArmRaise.measure(GL.get(), f, s, true, angle);
                    String what = "variant " + variant + " " + m + " " + b + " arm to " + angle + ": ";
                    assertTrue(r.strayShare() <= 0.05, what + "stray " + r.strayShare());
                    assertTrue(r.torsoDiff() <= 6, what + "torso changed by " + r.torsoDiff());
                    assertTrue(r.coveredOpaque() >= 0.95, what + "uncovered torso opaque " + r.coveredOpaque());
                    assertTrue(r.coveredColourDiff() <= 40, what + "uncovered torso colour off by " + r.coveredColourDiff());
                    assertTrue(r.torn() <= 0.05, what + "body torn open by " + r.torn() + " of the arm's area");
                }
            }
        }
    }
}
