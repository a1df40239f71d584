package org.posegen.skeleton.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.SkeletonData;

class BipedFitTest {
    static List<FitCases.Case> cases;
    static FitResult[] fits;

    @BeforeAll
    static void fitAll() {
        cases = FitCases.all();
        fits = new FitResult[cases.size()];
        for (int i = 0; i < fits.length; i++) {
            fits[i] = BipedFit.fit(cases.get(i).picture());
        }
    }

    /**
     * Mean <= 2.5 % and largest <= 8 % of the height on every picture, and on every picture a
     * joint more than 8 % off must be one the fit says it is unsure of. The doctor's hips and knees
     * lie under her coat and skirt: they are found at the top of the skirt that holds both legs
     * ({@link HiddenHips}), as on the drawn figure with a skirt under a long top.
     */
    @Test
    void everyPictureOfTheTestSetIsWithinTheTargets() {
        StringBuilder table = new StringBuilder();
        boolean ok = true;
        for (int i = 0; i < fits.length; i++) {
            FitCases.Case c = cases.get(i);
            double[] f = Biped.joints(fits[i].rig());
            FitCases.Error e = FitCases.error(f, c);
            FitCases.Error t = FitCases.error(FitCases.template(c.picture()), c);
            table.append(String.format(Locale.ROOT, "%-45s fit mean %.2f%% max %.2f%% (%s); template mean %.2f%% max %.2f%%%n",
                    c.name(), e.mean(), e.max(), e.worst(), t.mean(), t.max()));
            ok &= e.mean() <= 2.5 && e.max() <= 8;
            for (int j = 0; j < Biped.JOINT_COUNT; j++) {
                double d = Math.hypot(f[2 * j] - c.truth()[2 * j], f[2 * j + 1] - c.truth()[2 * j + 1]) / c.height();
                assertTrue(d <= 0.08 || fits[i].confidence(j) < FitResult.UNSURE, c.name() + ": " + Biped.JOINTS.get(j) + " is "
                        + String.format(Locale.ROOT, "%.1f", 100 * d) + "% off and not marked unsure");
            }
        }
        System.out.print(table);
        assertTrue(ok, "joint errors over the targets (mean <= 2.5%, largest <= 8% of the height):\n" + table);
        assertTrue(cases.size() >= 10, "the default character, two clip-art drawings and at least six drawn characters, got "
                + cases.size());
    }

    /**
     * The doctor's left forearm and hand lie over her coat, so the alpha shows no arm there; the
     * drawing's lines do: her wrist and hand tip are found within 2 % of her height. The same
     * silhouette in one flat colour (no lines) leaves the arm hanging along the coat as before, so
     * the lines, not the outline, found it.
     */
    @Test
    void aForearmDrawnOverTheBodyIsFoundFromTheDrawnLines() {
        int doctor = 3;
        FitCases.Case c = cases.get(doctor);
        double[] lines = Biped.joints(fits[doctor].rig()), none = Biped.joints(BipedFit.fit(flat(c.picture())).rig());
        for (int j : new int[]{10, 11}) { // lower_arm_r (the wrist), hand_r (the tip): her left, the picture's right
            double found = Math.hypot(lines[2 * j] - c.truth()[2 * j], lines[2 * j + 1] - c.truth()[2 * j + 1]) / c.height();
            double flatOff = Math.hypot(none[2 * j] - c.truth()[2 * j], none[2 * j + 1] - c.truth()[2 * j + 1]) / c.height();
            assertTrue(found <= 0.02, Biped.JOINTS.get(j) + " is " + 100 * found + "% off");
            assertTrue(flatOff > 0.05, Biped.JOINTS.get(j) + " without lines is " + 100 * flatOff + "% off: found from the outline?");
        }
    }

    /**
     * Hips a skirt hides (the doctor's, under her coat; the drawn figure's, under a long top) are
     * found at the top of the skirt, which holds both legs above where they part: the pelvis within
     * 3 % of the height. The same silhouettes in one flat colour show no garment, so the hips go
     * where a person's usual proportions put them, more than 4 % off: the colours, not the outline,
     * found them.
     */
    @Test
    void hipsASkirtHidesAreFoundAtTheSkirtsTop() {
        for (String name : List.of("doctor", "skirt under a long top")) {
            int i = java.util.stream.IntStream.range(0, cases.size()).filter(k -> cases.get(k).name().startsWith(name)).findFirst().orElseThrow();
            FitCases.Case c = cases.get(i);
            double[] seen = Biped.joints(fits[i].rig()), flat = Biped.joints(BipedFit.fit(flat(c.picture())).rig());
            double found = Math.hypot(seen[0] - c.truth()[0], seen[1] - c.truth()[1]) / c.height();
            double without = Math.hypot(flat[0] - c.truth()[0], flat[1] - c.truth()[1]) / c.height();
            assertTrue(found <= 0.03, name + ": the pelvis is " + 100 * found + "% off");
            assertTrue(without > 0.04, name + ": the pelvis in one flat colour is " + 100 * without + "% off: found from the outline?");
        }
    }

    /** The picture's alpha with one flat colour: the outline without its lines and colours. */
    static BufferedImage flat(BufferedImage p) {
        BufferedImage flat = blank(p.getWidth(), p.getHeight());
        for (int y = 0; y < flat.getHeight(); y++) {
            for (int x = 0; x < flat.getWidth(); x++) {
                flat.setRGB(x, y, (p.getRGB(x, y) & 0xFF000000) | 0xE0C0A0);
            }
        }
        return flat;
    }

    /**
     * The joints the fit says it is unsure of are the ones that are off: over the whole test set,
     * the share of unsure joints more than 3 % of the height off is at least three times the share
     * of the sure ones (measured: 17 of 108 against 11 of 272; before the knees on straight legs,
     * the shoulders of arms hanging against the side and the ankles below a cut between the legs
     * were told apart, 13 of 147 against 15 of 233), and at most a third of all joints are unsure.
     */
    @Test
    void theUnsureJointsAreTheOnesFarOff() {
        int unsure = 0, unsureFar = 0, sure = 0, sureFar = 0;
        for (int i = 0; i < fits.length; i++) {
            double[] f = Biped.joints(fits[i].rig()), t = cases.get(i).truth();
            for (int j = 0; j < Biped.JOINT_COUNT; j++) {
                boolean far = Math.hypot(f[2 * j] - t[2 * j], f[2 * j + 1] - t[2 * j + 1]) > 0.03 * cases.get(i).height();
                if (fits[i].confidence(j) < FitResult.UNSURE) {
                    unsure++;
                    unsureFar += far ? 1 : 0;
                } else {
                    sure++;
                    sureFar += far ? 1 : 0;
                }
            }
        }
        String counts = unsureFar + " of " + unsure + " unsure joints and " + sureFar + " of " + sure + " sure ones are over 3 % off";
        assertTrue((double) unsureFar / unsure >= 3.0 * sureFar / sure, counts);
        assertTrue(unsure <= (unsure + sure) / 3, counts);
    }

    @Test
    void leftAndRightAreNeverSwapped() {
        for (int i = 0; i < fits.length; i++) {
            double[] f = Biped.joints(fits[i].rig()), t = cases.get(i).truth();
            for (int j = 4; j < Biped.JOINT_COUNT; j++) {
                int o = Biped.mirrorJoint(j);
                double own = Math.hypot(f[2 * j] - t[2 * j], f[2 * j + 1] - t[2 * j + 1]);
                double other = Math.hypot(f[2 * j] - t[2 * o], f[2 * j + 1] - t[2 * o + 1]);
                assertTrue(own < other, cases.get(i).name() + ": " + Biped.JOINTS.get(j) + " is nearer the other side's joint");
            }
            assertTrue(f[2 * 7] < f[2 * 11] && f[2 * 15] < f[2 * 19], cases.get(i).name() + ": _l must be on the picture's left");
        }
    }

    @Test
    void theFittedRigValidatesAndHasNoCrossedOrZeroLengthBones(@TempDir Path dir) {
        for (int i = 0; i < fits.length; i++) {
            SkeletonData rig = fits[i].rig();
            Path file = dir.resolve(i + ".rig.json");
            RigIO.write(file, rig);
            SkeletonData back = RigIO.read(file);
            assertEquals(Biped.BONES.size(), back.boneCount());
            assertEquals(RigIO.read(Path.of("assets/character.rig.json")).bone(4).parent(), back.bone(4).parent());
            for (var b : back.bones()) {
                assertTrue(b.length() >= 1, cases.get(i).name() + ": bone " + b.name() + " is " + b.length() + " px long");
            }
            assertNull(Crossings.find(back), cases.get(i).name());
            assertEquals(Biped.JOINT_COUNT, fits[i].confidence().length);
            for (double c : fits[i].confidence()) {
                assertTrue(c >= 0 && c <= 1);
            }
        }
    }

    @Test
    void aPictureWithNoOpaquePixelsFails() {
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(new BufferedImage(200, 300, BufferedImage.TYPE_INT_ARGB)));
        assertTrue(e.getMessage().contains("no opaque pixels"), e.getMessage());
    }

    @Test
    void aDiscAndASquareAreNoBipeds() {
        BufferedImage disc = blank(400, 400), square = blank(400, 400);
        Graphics2D g = disc.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(Color.RED);
        g.fill(new Ellipse2D.Double(50, 50, 300, 300));
        g.dispose();
        g = square.createGraphics();
        g.setColor(Color.BLUE);
        g.fillRect(80, 80, 240, 240);
        g.dispose();
        for (BufferedImage p : new BufferedImage[]{disc, square}) {
            FitException e = assertThrows(FitException.class, () -> BipedFit.fit(p));
            assertTrue(e.getMessage().startsWith("no recognisable biped"), e.getMessage());
        }
    }

    /** A line or a thin bar (a 1 x 10000 picture) has nothing to fit limbs to: refused, never an index error. */
    @Test
    void aHairThinPictureIsNoBiped() {
        for (int[] size : new int[][]{{1, 10000}, {10000, 1}, {3, 10000}}) {
            BufferedImage p = blank(size[0] + 4, size[1] + 4); // a transparent margin: else it has no background at all
            Graphics2D g = p.createGraphics();
            g.setColor(Color.RED);
            g.fillRect(2, 2, size[0], size[1]);
            g.dispose();
            FitException e = assertThrows(FitException.class, () -> BipedFit.fit(p), size[0] + "x" + size[1]);
            assertTrue(e.getMessage().startsWith("no recognisable biped"), e.getMessage());
        }
    }

    /** A character on an opaque white background (a JPEG) is refused for what it is, not as "no biped". */
    @Test
    void aPictureWithoutTransparencyIsSaidToHaveNone() {
        BufferedImage figure = FitCases.synthetic().get(0).draw();
        BufferedImage flat = new BufferedImage(figure.getWidth(), figure.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = flat.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, flat.getWidth(), flat.getHeight());
        g.drawImage(figure, 0, 0, null);
        g.dispose();
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(flat));
        assertTrue(e.getMessage().contains("no transparent background"), e.getMessage());
    }

    @Test
    void severalCharactersFail() {
        SyntheticFigure f = FitCases.synthetic().get(0);
        BufferedImage one = f.draw();
        BufferedImage two = blank(2 * one.getWidth(), one.getHeight());
        Graphics2D g = two.createGraphics();
        g.drawImage(one, 0, 0, null);
        g.drawImage(one, one.getWidth(), 0, null);
        g.dispose();
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(two));
        assertTrue(e.getMessage().contains("2 separate figures"), e.getMessage());
    }

    /**
     * A field of random pixels, half of them opaque, is one 8-connected figure of the picture's size;
     * it is refused as all edge (the user may still place bones on it by hand), not fitted as a biped. A character drawn in a field of specks at a
     * 25th of the noise's density (specks touching it) is still fitted.
     */
    @Test
    void aNoiseFieldIsRefusedAsAllEdge() {
        java.util.Random random = new java.util.Random(12);
        BufferedImage noise = blank(600, 600);
        for (int y = 0; y < 600; y++) {
            for (int x = 0; x < 600; x++) {
                if (random.nextBoolean()) {
                    noise.setRGB(x, y, 0xff000000 | random.nextInt(0x1000000));
                }
            }
        }
        FitException e = assertThrows(FitException.class, () -> BipedFit.fit(noise));
        assertTrue(e.getMessage().startsWith("no recognisable biped: the figure is all edge"), e.getMessage());

        BufferedImage specked = FitCases.synthetic().get(0).draw();
        for (int y = 0; y < specked.getHeight(); y++) {
            for (int x = 0; x < specked.getWidth(); x++) {
                if ((specked.getRGB(x, y) >>> 24) == 0 && random.nextInt(50) == 0) {
                    specked.setRGB(x, y, 0xff202020);
                }
            }
        }
        FitResult fit = BipedFit.fit(specked);
        assertEquals(BipedFit.fit(FitCases.synthetic().get(0).draw()).rig().bones().size(), fit.rig().bones().size(),
                "the specked character is fitted");
    }

    @Test
    void aSmallSpeckBesideTheCharacterIsIgnoredAndReported() {
        BufferedImage p = FitCases.synthetic().get(0).draw();
        Graphics2D g = p.createGraphics();
        g.setColor(Color.BLACK);
        g.fillRect(5, 5, 12, 12);
        g.dispose();
        FitResult r = BipedFit.fit(p);
        assertTrue(r.notes().get(0).contains("small separate opaque part"), r.notes().toString());
    }

    @Test
    void aMirroredPictureGivesTheMirroredRigWithinOnePixel() {
        for (int i = 0; i < cases.size(); i++) {
            BufferedImage p = cases.get(i).picture();
            int w = p.getWidth();
            BufferedImage m = blank(w, p.getHeight());
            for (int y = 0; y < p.getHeight(); y++) {
                for (int x = 0; x < w; x++) {
                    m.setRGB(w - 1 - x, y, p.getRGB(x, y));
                }
            }
            double[] a = Biped.joints(fits[i].rig()), b = Biped.joints(BipedFit.fit(m).rig());
            for (int j = 0; j < Biped.JOINT_COUNT; j++) {
                int o = Biped.mirrorJoint(j);
                double d = Math.hypot(b[2 * j] - (w - a[2 * o]), b[2 * j + 1] - a[2 * o + 1]);
                assertTrue(d <= 1, cases.get(i).name() + " mirrored: " + Biped.JOINTS.get(j) + " off by " + d + " px");
            }
        }
    }

    /**
     * Every picture drawn at twice its size (bilinear) gives twice the joints within 2 px: the
     * joints are placed from measures between cells (the torso's exit, the half widths), so a cell
     * of the mask that flips in the resampled outline moves them by part of a cell, not a whole one.
     */
    @Test
    void twiceTheScaleGivesTwiceTheJointsWithinTwoPixels() {
        for (int i = 0; i < cases.size(); i++) {
            assertTwiceTheJointsAtTwiceTheSize(cases.get(i).name(), cases.get(i).picture(), fits[i]);
        }
    }

    /**
     * Regressions at twice the size on figures drawn a little larger, smaller or shifted: an ankle
     * whose move onto the shin's centre line switched off when the chord's far end crossed its limit
     * by a fraction of a cell (15.6 px at 2x), and hips that switched between the leg path's point and
     * the leg's middle below the crotch as the torso's exit crossed the crotch's height (8.0 and 8.8 px).
     */
    @Test
    void scaledAndShiftedFiguresGiveTwiceTheJointsAtTwiceTheSize() {
        List<SyntheticFigure> all = FitCases.synthetic();
        Object[][] variants = {{"arms raised 45", 1.25, 0.37}, {"small picture", 1.0, 0.37}, {"small picture", 1.25, 0.0}};
        for (Object[] v : variants) {
            SyntheticFigure f = all.stream().filter(s -> s.name.startsWith((String) v[0])).findFirst().orElseThrow();
            BufferedImage p = FitCases.redrawn(f, (Double) v[1], (Double) v[2]);
            assertTwiceTheJointsAtTwiceTheSize(f.name + " x" + v[1] + " +" + v[2], p, BipedFit.fit(p));
        }
    }

    /**
     * Regression: the arms of a figure whose arms lie inside the torso's outline, drawn at 0.8 times
     * its size and shifted 0.37 px, are cut free along the body; the wrist, placed a hand's length up
     * from the arm path's end, moved 25.7 px at twice the size, because the path's last cells curl
     * along the cut's turn out to the outline into one corner of the strip's end or the other. The
     * path now ends where it comes within a half width of the cut's last row ({@link Cuts#armEnd}):
     * elbows and wrists within 2 px. (Its ankles still move up to 7 px there: the foot's corner.)
     */
    @Test
    void anArmCutFreeAlongTheBodyHasTheSameWristAtTwiceTheSize() {
        SyntheticFigure f = FitCases.synthetic().stream().filter(s -> s.name.startsWith("arms along the body")).findFirst().orElseThrow();
        BufferedImage p = FitCases.redrawn(f, 0.8, 0.37);
        double[] a = Biped.joints(BipedFit.fit(p).rig()), b = Biped.joints(BipedFit.fit(twice(p)).rig());
        for (int j : new int[]{5, 6, 9, 10}) {
            double d = Math.hypot(b[2 * j] - 2 * a[2 * j], b[2 * j + 1] - 2 * a[2 * j + 1]);
            assertTrue(d <= 2, Biped.JOINTS.get(j) + " at 2x off by " + d + " px");
        }
    }

    private static BufferedImage twice(BufferedImage p) {
        BufferedImage big = blank(2 * p.getWidth(), 2 * p.getHeight());
        Graphics2D g = big.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(p, 0, 0, big.getWidth(), big.getHeight(), null);
        g.dispose();
        return big;
    }

    private static void assertTwiceTheJointsAtTwiceTheSize(String name, BufferedImage p, FitResult fit) {
        double[] a = Biped.joints(fit.rig()), b = Biped.joints(BipedFit.fit(twice(p)).rig());
        for (int j = 0; j < Biped.JOINT_COUNT; j++) {
            double d = Math.hypot(b[2 * j] - 2 * a[2 * j], b[2 * j + 1] - 2 * a[2 * j + 1]);
            assertTrue(d <= 2, name + " at 2x: " + Biped.JOINTS.get(j) + " off by " + d + " px");
        }
    }

    /**
     * Every joint lies inside the silhouette (the tips of the hands, the feet and the head on its
     * outline, within 1.5 px), and the elbows, wrists and knees on the limb's centre line: across
     * the limb (perpendicular to the line between the joint's neighbours) the outline is as far on
     * both sides, within 1.5 px or a sixth of the limb's width; except the joints the fit made up
     * where the outline shows no limb (an arm over the body, legs drawn as one: confidence 0.35 or
     * less), which lie inside the body, and the wrists of hands on hips, which lie where the arm
     * rejoins the body or in the hand drawn over it (there the chord runs into the body on one side).
     */
    @Test
    void everyJointLiesInsideTheSilhouetteAndOnTheLimbsCentreLine() {
        java.util.Set<Integer> tips = java.util.Set.of(3, 7, 11, 15, 19);
        for (int i = 0; i < fits.length; i++) {
            BufferedImage p = cases.get(i).picture();
            double[] f = Biped.joints(fits[i].rig());
            String name = cases.get(i).name();
            for (int j = 0; j < Biped.JOINT_COUNT; j++) {
                double reach = tips.contains(j) ? 1.5 : 0;
                assertTrue(opaqueNear(p, f[2 * j], f[2 * j + 1], reach), name + ": " + Biped.JOINTS.get(j) + " at ("
                        + f[2 * j] + ", " + f[2 * j + 1] + ") is outside the silhouette");
            }
            for (int j : new int[]{5, 6, 9, 10, 13, 17}) {
                if (fits[i].confidence(j) <= 0.35 || (name.contains("hands on hips") && (j == 6 || j == 10))) {
                    continue;
                }
                double dx = f[2 * (j + 1)] - f[2 * (j - 1)], dy = f[2 * (j + 1) + 1] - f[2 * (j - 1) + 1], len = Math.hypot(dx, dy);
                double nx = -dy / len, ny = dx / len;
                double one = toOutline(p, f[2 * j], f[2 * j + 1], nx, ny), other = toOutline(p, f[2 * j], f[2 * j + 1], -nx, -ny);
                assertTrue(Math.abs(one - other) <= Math.max(1.5, (one + other) / 6), String.format(Locale.ROOT,
                        "%s: %s is %.1f px from one side of the limb and %.1f px from the other", name, Biped.JOINTS.get(j), one, other));
            }
        }
    }

    private static boolean opaqueNear(BufferedImage p, double x, double y, double reach) {
        for (double dy = -reach; dy <= reach; dy += 0.5) {
            for (double dx = -reach; dx <= reach; dx += 0.5) {
                int px = (int) Math.floor(x + dx), py = (int) Math.floor(y + dy);
                if (dx * dx + dy * dy <= reach * reach && px >= 0 && py >= 0 && px < p.getWidth() && py < p.getHeight()
                        && (p.getRGB(px, py) >>> 24) >= 128) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The distance from (x, y) along (ux, uy) to the first pixel less than half opaque. */
    private static double toOutline(BufferedImage p, double x, double y, double ux, double uy) {
        for (double t = 0; ; t += 0.25) {
            int px = (int) Math.floor(x + t * ux), py = (int) Math.floor(y + t * uy);
            if (px < 0 || py < 0 || px >= p.getWidth() || py >= p.getHeight() || (p.getRGB(px, py) >>> 24) < 128) {
                return t;
            }
        }
    }

    @Test
    void theReportListsEveryJointWithItsConfidenceAndTheUnsureOnes() {
        FitResult r = fits[3];
        String report = r.report();
        for (String j : Biped.JOINTS) {
            assertTrue(report.contains(j + " "), j);
        }
        assertTrue(report.contains("confidence"));
        assertTrue(report.contains(r.unsure().isEmpty() ? "unsure: none" : "unsure: " + r.unsure().get(0)));
    }

    static BufferedImage blank(int w, int h) {
        return new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
    }
}
