package org.posegen.parts;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitCases;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.SkinningMethod;

/**
 * Every figure the project ships, each bound (contour skinning) to the rig its parts are checked
 * with: the default character with its own rig and with a rig of other bones; the hanging-arm figures (all variants) and the seamless sleeve with their drawn rigs; the
 * real drawings with the hand-placed and the automatic fit's rigs; the fit set's other pictures (kid,
 * pictogram man, the synthetic figures) with the automatic fit's rigs. The fit set's doctor and
 * police officer are the real drawings' pictures without their margin, so they are taken once, as
 * real drawings. A figure is drawn and bound only when asked for.
 */
final class PartFigures {
    /** A named figure; {@link #character()} draws and binds it afresh. */
    record Figure(String name, Supplier<RiggedCharacter> binder) {
        RiggedCharacter character() {
            return binder.get();
        }

        @Override
        public String toString() {
            return name;
        }
    }

    private PartFigures() {
    }

    static RiggedCharacter bind(BufferedImage picture, SkeletonData rig) {
        return RiggedCharacter.bind(picture, rig, BindSettings.defaults().withMethod(SkinningMethod.CONTOUR));
    }

    /** The picture bound to the automatic fit's rig of it. */
    static RiggedCharacter fitted(BufferedImage picture) {
        return bind(picture, BipedFit.fit(picture).rig());
    }

    static List<Figure> all() {
        List<Figure> out = new ArrayList<>();
        out.add(new Figure("default character", PartMapTest::defaultCharacter));
        out.add(new Figure("default character, other bones", () -> {
            RiggedCharacter c = PartMapTest.defaultCharacter();
            return bind(c.picture(), otherBones(c.rig()));
        }));
        for (int v = 0; v < 4; v++) {
            int variant = v;
            out.add(new Figure("hanging arms " + v, () -> PartMapTest.figure(HangingArmFigure.draw(variant))));
        }
        out.add(new Figure("seamless sleeve", () -> JointCutTest.character(SeamlessSleeveFigure.draw(30))));
        for (LegFigure.Kind kind : LegFigure.Kind.values()) {
            out.add(LegFigure.figure(kind));
        }
        for (double seam : new double[]{1, 0.5}) {
            out.add(new Figure("flat shoulders 20 px low, seam " + seam,
                    () -> FlatShoulderTest.character(FlatShoulderFigure.draw(seam, 20))));
        }
        for (boolean across : new boolean[]{false, true}) {
            out.add(new Figure("flat sleeves" + (across ? ", arm across" : ""),
                    () -> FlatSleeveTest.character(FlatSleeveFigure.draw(28, 6, 6, across))));
        }
        for (RealDrawings.Case k : RealDrawings.CASES) {
            String name = k.file().replace(".png", "");
            out.add(new Figure(name + ", rig by hand", () -> RealDrawings.character(k)));
            out.add(new Figure(name + ", fitted", () -> fitted(RealDrawings.character(k).picture())));
        }
        for (FitCases.Case k : FitCases.all()) {
            if (k.kind().equals("shipped") || k.name().startsWith("doctor") || k.name().startsWith("police")) {
                continue;
            }
            out.add(new Figure(k.name() + ", fitted", () -> fitted(k.picture())));
        }
        return out;
    }

    /**
     * A rig over the same picture whose bones the biped naming does not know, split differently:
     * the spine in two (root, chest), shoulders and hips as collar and pelvis bones (trunk words, so
     * they stay in the body), each upper arm in two bones, every other limb bone renamed; so each arm
     * is three parts, each leg two, the neck and head one (one part per bone chain).
     */
    static SkeletonData otherBones(SkeletonData biped) {
        Map<String, String> rename = Map.ofEntries(Map.entry("neck", "stalk"), Map.entry("head", "top"),
                Map.entry("shoulder", "collar"), Map.entry("lower_arm", "wing_tip"), Map.entry("hand", "claw"),
                Map.entry("hip", "pelvis"), Map.entry("upper_leg", "stilt"), Map.entry("lower_leg", "stilt_low"),
                Map.entry("foot", "pad"));
        List<BoneSpec> out = new ArrayList<>();
        for (BoneData b : biped.bones()) {
            String name = b.name(), side = name.endsWith("_l") || name.endsWith("_r") ? name.substring(name.length() - 2) : "";
            String stem = name.substring(0, name.length() - side.length());
            String parent = b.parent() < 0 ? null : biped.bone(b.parent()).name();
            if (stem.equals("spine")) {
                double mx = (b.startX() + b.endX()) / 2, my = (b.startY() + b.endY()) / 2;
                out.add(new BoneSpec("root", null, b.startX(), b.startY(), mx, my, Double.NaN, b.order()));
                out.add(new BoneSpec("chest", "root", mx, my, b.endX(), b.endY(), Double.NaN, b.order()));
            } else if (stem.equals("upper_arm")) {
                double mx = (b.startX() + b.endX()) / 2, my = (b.startY() + b.endY()) / 2;
                out.add(new BoneSpec("wing" + side, "collar" + side, b.startX(), b.startY(), mx, my, Double.NaN, b.order()));
                out.add(new BoneSpec("wing_mid" + side, "wing" + side, mx, my, b.endX(), b.endY(), Double.NaN, b.order()));
            } else {
                String p = parent.equals("spine") ? (stem.equals("hip") ? "root" : "chest") : renamed(parent, rename);
                out.add(new BoneSpec(rename.get(stem) + side, p, b.startX(), b.startY(), b.endX(), b.endY(), Double.NaN, b.order()));
            }
        }
        return SkeletonData.of("other bones", out);
    }

    /** The new name of a biped limb bone that is a parent (an upper arm's child hangs off its second half). */
    private static String renamed(String parent, Map<String, String> rename) {
        String side = parent.endsWith("_l") || parent.endsWith("_r") ? parent.substring(parent.length() - 2) : "";
        String stem = parent.substring(0, parent.length() - side.length());
        return stem.equals("upper_arm") ? "wing_mid" + side : rename.get(stem) + side;
    }
}
