package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;

/**
 * Trouser legs drawn touching along their whole length, each in its outline, the shoes apart (a man
 * standing straight, as Open Clip Art's {@code groom1}): the line between the legs is dark on dark
 * cloth, too faint a colour step to part their flat regions. Each shin's part must keep its own shin.
 * Before, the shin whose flat region ran on into the other shin along its whole side was given to
 * it as a foreign piece (the other shin held most of its rim): one shin part took both shins and
 * both shoes, the other kept a sliver of outline.
 */
class TouchingShinsTest {
    static final double CX = 130, TY0 = 96, TY1 = 236, KNEE = TY1 + 150, ANKLE = TY1 + 300;

    static BufferedImage picture(Color trousers, Color ink) {
        BufferedImage p = new BufferedImage(260, (int) ANKLE + 30, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = p.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setStroke(new BasicStroke(3f));
        Color shirt = new Color(142, 68, 173), skin = new Color(244, 200, 160), shoe = new Color(30, 30, 30);
        for (double x : new double[]{CX - 24, CX + 24}) { // shoes apart
            HangingArmFigure.fill(g, new Ellipse2D.Double(x - 17, ANKLE - 4, 34, 16), shoe, ink);
        }
        g.setStroke(new BasicStroke(5f));
        HangingArmFigure.fill(g, new Rectangle2D.Double(CX - 38, TY1 - 14, 38, ANKLE - TY1 + 14), trousers, ink);
        HangingArmFigure.fill(g, new Rectangle2D.Double(CX, TY1 - 14, 38, ANKLE - TY1 + 14), trousers, ink);
        g.setStroke(new BasicStroke(3f));
        for (double x : new double[]{CX - 58, CX + 58}) { // arms hanging apart from the body
            HangingArmFigure.fill(g, new Rectangle2D.Double(x - 10, TY0 + 8, 20, 112), skin, ink);
        }
        HangingArmFigure.fill(g, new Rectangle2D.Double(CX - 42, TY0, 84, TY1 - TY0), shirt, ink);
        HangingArmFigure.fill(g, new Ellipse2D.Double(CX - 30, 24, 60, 66), skin, ink);
        g.dispose();
        return p;
    }

    /** {@link HangingArmFigure#rig}'s bones, with legs as long as these. */
    static SkeletonData rig() {
        List<BoneSpec> bones = new ArrayList<>();
        SkeletonData base = HangingArmFigure.rig(CX, TY0, TY1, new double[]{CX - 58, CX + 58}, TY0 + 12);
        for (BoneData b : base.bones()) {
            String n = b.name(), parent = b.parent() < 0 ? null : base.bone(b.parent()).name();
            double lx = n.endsWith("_l") ? CX - 19 : CX + 19;
            BoneSpec s = n.startsWith("upper_leg") ? HangingArmFigure.bone(n, parent, lx, TY1 + 2, lx, KNEE)
                    : n.startsWith("lower_leg") ? HangingArmFigure.bone(n, parent, lx, KNEE, lx, ANKLE)
                    : n.startsWith("foot") ? HangingArmFigure.bone(n, parent, lx, ANKLE, lx + (n.endsWith("_l") ? -14 : 14), ANKLE + 8)
                    : HangingArmFigure.bone(n, parent, b.startX(), b.startY(), b.endX(), b.endY());
            bones.add(s);
        }
        return SkeletonData.of("touching shins", HangingArmFigure.ordered(bones));
    }

    /** Navy trousers with a near-black line (the hostile tester's colours), and a lighter grey pair. */
    @ParameterizedTest
    @ValueSource(ints = {0, 1})
    void eachShinKeepsItsOwnShinWhenTheLegsTouchAlongTheirWholeLength(int colours) {
        Color trousers = colours == 0 ? new Color(52, 73, 94) : new Color(90, 90, 100);
        Color ink = colours == 0 ? new Color(40, 30, 35) : new Color(50, 50, 56);
        BufferedImage picture = picture(trousers, ink);
        PartMap map = Parts.map(RiggedCharacter.bind(picture, rig(), BindSettings.defaults()));
        PartGroups groups = map.groups();
        SkeletonData rig = groups.rig();
        short[] l = map.labels();
        int w = map.width();
        for (String side : new String[]{"l", "r"}) {
            int shin = groups.partOf(rig.indexOf("lower_leg_" + side));
            int x0 = (int) (side.equals("l") ? CX - 34 : CX + 4), x1 = x0 + 30; // inside the leg's outline
            int own = 0, all = 0;
            for (int y = (int) KNEE + 20; y < ANKLE - 10; y++) {
                for (int x = x0; x < x1; x++) {
                    all++;
                    own += l[y * w + x] == shin ? 1 : 0;
                }
            }
            assertTrue(own >= 0.9 * all, "lower_leg_" + side + "'s part holds " + own + " of its shin's " + all + " pixels");
        }
    }
}
