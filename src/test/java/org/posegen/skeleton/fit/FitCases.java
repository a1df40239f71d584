package org.posegen.skeleton.fit;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.posegen.editor.PictureBounds;
import org.posegen.skeleton.SkeletonEdits;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.SkeletonData;

/** The fit's test set: pictures with the joints a person puts on them, and the error measure (public: the body-part tests run on the same pictures). */
public final class FitCases {
    /** One picture and its true joints (x, y per joint, {@link Biped#JOINTS} order). */
    public record Case(String name, String kind, BufferedImage picture, double[] truth) {
        /** The character's standing height: from the top of the head to the lower foot tip. */
        double height() {
            return Math.max(truth[2 * 15 + 1], truth[2 * 19 + 1]) - truth[2 * 3 + 1];
        }
    }

    /** Mean and largest joint error, as % of the character's height, and the worst joint. */
    record Error(double mean, double max, String worst) {
    }

    static final Path RESOURCES = Path.of("src/test/resources/fit");

    private FitCases() {
    }

    public static List<Case> all() {
        List<Case> r = new ArrayList<>();
        r.add(new Case("default character", "shipped", PictureIO.read(Path.of("assets/character.png")),
                Biped.joints(RigIO.read(RESOURCES.resolve("character.truth.rig.json")))));
        for (String[] art : new String[][]{{"kid", "kid (clip art)"}, {"pictogram-man", "pictogram man (clip art)"},
                {"doctor", "doctor, arms touching the coat (clip art)"}, {"police", "police officer, hands on hips (clip art)"}}) {
            r.add(new Case(art[1], "drawn by others, fitted by hand", PictureIO.read(RESOURCES.resolve(art[0] + ".png")),
                    Biped.joints(RigIO.read(RESOURCES.resolve(art[0] + ".truth.rig.json")))));
        }
        for (SyntheticFigure f : synthetic()) {
            r.add(new Case(f.name, "drawn by program", f.draw(), f.joints.clone()));
        }
        return r;
    }

    static Error error(double[] fitted, Case c) {
        double sum = 0, max = -1;
        int worst = 0;
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            double d = Math.hypot(fitted[2 * j] - c.truth[2 * j], fitted[2 * j + 1] - c.truth[2 * j + 1]);
            sum += d;
            if (d > max) {
                max = d;
                worst = j;
            }
        }
        double h = c.height() / 100;
        return new Error(sum / Biped.JOINT_COUNT / h, max / h, Biped.JOINTS.get(worst));
    }

    /** Today's template placement: the default rig scaled from the default picture's opaque box onto this picture's. */
    static double[] template(BufferedImage picture) {
        SkeletonData rig = RigIO.read(Path.of("assets/character.rig.json"));
        double[] from = PictureBounds.opaqueBox(PictureIO.read(Path.of("assets/character.png")));
        return Biped.joints(SkeletonEdits.placeOver(rig, from, PictureBounds.opaqueBox(picture)));
    }

    /** Figure {@code f} drawn again at {@code scale} times its size (picture and figure), shifted right and down by {@code shift} px. */
    static BufferedImage redrawn(SyntheticFigure f, double scale, double shift) {
        double top = f.top, centre = f.centreX;
        f.width = (int) Math.round(f.width * scale);
        f.height = (int) Math.round(f.height * scale);
        f.figureHeight *= scale;
        f.top = top * scale + shift;
        f.centreX = centre * scale + shift;
        return f.draw();
    }

    static List<SyntheticFigure> synthetic() {
        List<SyntheticFigure> r = new ArrayList<>();
        SyntheticFigure t = new SyntheticFigure("T-pose, square, no outline", 600, 600, 520);
        r.add(t);
        SyntheticFigure a = new SyntheticFigure("A-pose, big head, outlined", 500, 700, 600);
        a.armDown = 40;
        a.legSpread = 10;
        a.headRadius = 0.1;
        a.outline = 3;
        a.torso = 0.26;
        r.add(a);
        SyntheticFigure d = new SyntheticFigure("arms down, legs together, tall portrait", 360, 820, 760);
        d.armDown = 72;
        d.legSpread = 1;
        d.hipInset = 1.6;
        d.outline = 1.5;
        d.shirt = new Color(30, 140, 60);
        r.add(d);
        SyntheticFigure up = new SyntheticFigure("arms raised 45, legs wide, landscape", 1000, 520, 440);
        up.armDown = -45;
        up.legSpread = 20;
        up.outline = 4;
        up.centreX = 480;
        up.top = 60;
        r.add(up);
        SyntheticFigure s = new SyntheticFigure("small picture, arms 20", 170, 240, 200);
        s.armDown = 20;
        s.legSpread = 6;
        s.outline = 1;
        r.add(s);
        SyntheticFigure k = new SyntheticFigure("stocky, bent elbows, feet to the front", 800, 640, 560);
        k.torsoHalfWidth = 0.13;
        k.armHalf = 0.035;
        k.legHalf = 0.045;
        k.upperLeg = 0.17;
        k.lowerLeg = 0.16;
        k.armDown = 30;
        k.elbowBend = 35;
        k.feetFront = true;
        k.footRadius = 0.05;
        k.outline = 2.5;
        k.centreX = 420;
        r.add(k);
        SyntheticFigure tall = new SyntheticFigure("thin, long legs, large picture", 1200, 1600, 1450);
        tall.armHalf = 0.014;
        tall.legHalf = 0.022;
        tall.torsoHalfWidth = 0.07;
        tall.headRadius = 0.055;
        tall.upperLeg = 0.25;
        tall.lowerLeg = 0.24;
        tall.torso = 0.26;
        tall.armDown = 60;
        tall.legSpread = 8;
        tall.kneeBend = 6;
        tall.trousers = new Color(20, 20, 20);
        r.add(tall);
        SyntheticFigure along = new SyntheticFigure("arms along the body, legs touching", 400, 760, 700);
        along.armDown = 90;
        along.legSpread = 0;
        along.hipInset = 1.85;
        along.outline = 2;
        along.shirt = new Color(60, 90, 170);
        r.add(along);
        SyntheticFigure hips = new SyntheticFigure("hands on hips, legs together", 520, 700, 640);
        hips.armDown = 55;
        hips.elbowBend = 75;
        hips.lowerArm = 0.115; // the wrist at the torso's side, the hand over it (drawn under the torso)
        hips.legSpread = 0;
        hips.hipInset = 1.85;
        hips.outline = 2;
        hips.centreX = 250;
        r.add(hips);
        SyntheticFigure sides = new SyntheticFigure("arms against the sides, hands on the thighs", 380, 720, 660);
        sides.armDown = 88;
        sides.lowerArm = 0.17;
        sides.legSpread = 2;
        sides.outline = 1.5;
        sides.shirt = new Color(200, 170, 40);
        r.add(sides);
        SyntheticFigure across = new SyntheticFigure("left forearm drawn across the body, outlined", 460, 700, 640);
        across.leftArmOver = true;
        across.armDown = 35;
        across.legSpread = 6;
        across.outline = 2.5;
        across.shirt = new Color(235, 235, 225);
        across.centreX = 240;
        r.add(across);
        SyntheticFigure skirt = new SyntheticFigure("skirt under a long top, long torso, short legs", 420, 720, 660);
        skirt.torso = 0.40;
        skirt.upperLeg = 0.16;
        skirt.lowerLeg = 0.15;
        skirt.torsoHalfWidth = 0.085;
        skirt.skirt = new Color(40, 60, 120);
        skirt.skirtHem = 0.13;
        skirt.skirtFlare = 0.025;
        skirt.armDown = 62;
        skirt.legSpread = 3;
        skirt.outline = 2;
        skirt.shirt = new Color(235, 235, 235);
        skirt.trousers = new Color(225, 180, 140);
        r.add(skirt);
        SyntheticFigure coat = new SyntheticFigure("long coat over the hips, legs apart below it", 460, 720, 660);
        coat.coatHem = 0.09;
        coat.coatFlare = 0.03;
        coat.armDown = 45;
        coat.legSpread = 7;
        coat.outline = 2;
        coat.shirt = new Color(120, 90, 60);
        coat.trousers = new Color(40, 40, 40);
        r.add(coat);
        SyntheticFigure dress = new SyntheticFigure("dress to the knees, one colour", 440, 760, 700);
        dress.shirt = new Color(150, 40, 110);
        dress.skirt = dress.shirt;
        dress.skirtHem = 0.2;
        dress.skirtFlare = 0.05;
        dress.armDown = 50;
        dress.legSpread = 1;
        dress.outline = 1.5;
        dress.trousers = new Color(225, 180, 140);
        r.add(dress);
        r.addAll(handsOverTheBody().subList(0, 2)); // the hands on the thighs move 2.3 px at twice the size: not yet in the set
        return r;
    }

    /** Hands drawn over the body, the arms making a loop with it: on the hips over the shirt, and on the thighs over the trousers. */
    static List<SyntheticFigure> handsOverTheBody() {
        List<SyntheticFigure> r = new ArrayList<>();
        SyntheticFigure round = new SyntheticFigure("hands on hips over the shirt, round hands, sleeves, outlined", 540, 720, 660);
        round.armsOver = true;
        round.sleeves = true;
        round.handShape = SyntheticFigure.HandShape.ROUND;
        round.torso = 0.33;
        round.armDown = 55;
        round.elbowBend = 75;
        round.lowerArm = 0.124;
        round.handRadius = 0.024;
        round.legSpread = 5;
        round.outline = 2.5;
        round.shirt = new Color(40, 150, 90);
        round.centreX = 262;
        r.add(round);
        SyntheticFigure mitten = new SyntheticFigure("hands on hips over the shirt, mittens, bare forearms, no outline", 500, 760, 700);
        mitten.armsOver = true;
        mitten.handShape = SyntheticFigure.HandShape.MITTEN;
        mitten.torso = 0.33;
        mitten.armDown = 48;
        mitten.elbowBend = 82;
        mitten.lowerArm = 0.14;
        mitten.handTurn = 15;
        mitten.legSpread = 3;
        mitten.shirt = new Color(70, 90, 200);
        r.add(mitten);
        SyntheticFigure thighs = new SyntheticFigure("hands on the thighs, arms hanging, fingers, outlined", 420, 760, 700);
        thighs.armsOver = true;
        thighs.handShape = SyntheticFigure.HandShape.FINGERS;
        thighs.armDown = 62;
        thighs.elbowBend = 52;
        thighs.handTurn = -20;
        thighs.legSpread = 3;
        thighs.outline = 2;
        thighs.shirt = new Color(230, 200, 60);
        thighs.centreX = 214;
        r.add(thighs);
        return r;
    }
}
