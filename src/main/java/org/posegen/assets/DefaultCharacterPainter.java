package org.posegen.assets;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Shape;
import java.awt.geom.AffineTransform;
import java.awt.geom.Arc2D;
import java.awt.geom.Area;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.QuadCurve2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.imageio.ImageIO;

/**
 * Paints the project's default character, a flat cartoon biped standing in an A-pose (arms spread
 * sideways and slightly down, legs apart, feet pointing outwards) on a transparent background, and
 * writes it together with its fitted rig.
 *
 * <p>Every limb is drawn around a straight line that is exactly the corresponding rig bone, with
 * round joints, so the rig fits the picture by construction. The design is laid out on a 640 x 720
 * canvas; {@code --size W H} scales it uniformly (and centres it) and the rig is scaled with it.
 *
 * <pre>
 * java -cp CLASSES org.posegen.assets.DefaultCharacterPainter [--out DIR] [--size W H]
 * </pre>
 * writes {@code DIR/character.png} and {@code DIR/character.rig.json} ({@code DIR} defaults to
 * {@code assets}). Only the JDK is used (Java2D and ImageIO); the output is deterministic.
 */
public final class DefaultCharacterPainter {
    /** Size of the design canvas; the committed asset uses exactly this size. */
    public static final int DESIGN_WIDTH = 640;
    public static final int DESIGN_HEIGHT = 720;
    static final int CX = DESIGN_WIDTH / 2;

    // ---- joints of the rest pose (design pixels); the right side mirrors the left about x = 320 ----
    static final int[] PELVIS = {CX, 400};       // spine start, hips start here
    static final int[] NECK_BASE = {CX, 215};    // spine end, shoulders start here
    static final int[] CHIN = {CX, 172};         // neck end
    static final int[] HEAD_TOP = {CX, 58};      // head end, near the top of the head
    static final int[] SHOULDER_L = {258, 222};
    static final int[] ELBOW_L = {172, 250};
    static final int[] WRIST_L = {92, 276};
    static final int[] HAND_TIP_L = {56, 288};
    static final int[] HIP_L = {290, 428};
    static final int[] KNEE_L = {278, 548};
    static final int[] ANKLE_L = {270, 662};
    static final int[] TOE_L = {226, 686};

    // ---- palette ----

    /**
     * One rig bone in picture pixels, with its draw order (larger in front) and its skinning reach
     * (a multiplier of the Gaussian sigma; null leaves the field out, which means 1).
     */
    public record Bone(String name, String parent, int sx, int sy, int ex, int ey, int order, Double reach) {
    }

    /**
     * Skinning reach of the spine. The torso is wide (about 60 px either side of the spine) and
     * the arms start at its top corners, so with the default reach the shirt's sides near the
     * armpits follow the upper arms and bulge or pinch when the arms turn; a wider spine keeps
     * them with the body.
     */
    static final double SPINE_REACH = 1.5;

    private DefaultCharacterPainter() {
    }

    public static void main(String[] args) throws IOException {
        Path out = Path.of("assets");
        int width = DESIGN_WIDTH;
        int height = DESIGN_HEIGHT;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--out" -> out = Path.of(args[++i]);
                case "--size" -> {
                    width = Integer.parseInt(args[++i]);
                    height = Integer.parseInt(args[++i]);
                }
                case "-h", "--help" -> {
                    System.out.println("usage: DefaultCharacterPainter [--out DIR] [--size W H]");
                    return;
                }
                default -> throw new IllegalArgumentException("unknown option " + args[i]);
            }
        }
        if (width < 64 || height < 64) {
            throw new IllegalArgumentException("size must be at least 64 x 64");
        }
        Files.createDirectories(out);
        BufferedImage image = paint(width, height);
        ImageIO.write(image, "png", out.resolve("character.png").toFile());
        try (Writer w = Files.newBufferedWriter(out.resolve("character.rig.json"), StandardCharsets.UTF_8)) {
            w.write(rigJson(rig(width, height)));
        }
        System.out.println("wrote " + out.resolve("character.png") + " (" + width + "x" + height + ") and "
                + out.resolve("character.rig.json"));
    }

    // =====================================================================================
    // rig
    // =====================================================================================

    /** The rig in design coordinates (640 x 720), root first, every parent before its children. */
    public static List<Bone> designRig() {
        List<Bone> bones = new ArrayList<>();
        // order: larger is drawn in front. Legs at the back, body, head, arms in front.
        bones.add(new Bone("spine", null, PELVIS[0], PELVIS[1], NECK_BASE[0], NECK_BASE[1], 1, SPINE_REACH));
        bones.add(bone("neck", "spine", NECK_BASE, CHIN, 1));
        bones.add(bone("head", "neck", CHIN, HEAD_TOP, 2));
        for (int side = 0; side < 2; side++) {
            String s = side == 0 ? "_l" : "_r";
            boolean m = side == 1;
            bones.add(bone("shoulder" + s, "spine", NECK_BASE, mirror(SHOULDER_L, m), 1));
            bones.add(bone("upper_arm" + s, "shoulder" + s, mirror(SHOULDER_L, m), mirror(ELBOW_L, m), 3));
            bones.add(bone("lower_arm" + s, "upper_arm" + s, mirror(ELBOW_L, m), mirror(WRIST_L, m), 3));
            bones.add(bone("hand" + s, "lower_arm" + s, mirror(WRIST_L, m), mirror(HAND_TIP_L, m), 3));
        }
        for (int side = 0; side < 2; side++) {
            String s = side == 0 ? "_l" : "_r";
            boolean m = side == 1;
            bones.add(bone("hip" + s, "spine", PELVIS, mirror(HIP_L, m), 0));
            bones.add(bone("upper_leg" + s, "hip" + s, mirror(HIP_L, m), mirror(KNEE_L, m), 0));
            bones.add(bone("lower_leg" + s, "upper_leg" + s, mirror(KNEE_L, m), mirror(ANKLE_L, m), 0));
            bones.add(bone("foot" + s, "lower_leg" + s, mirror(ANKLE_L, m), mirror(TOE_L, m), 0));
        }
        return bones;
    }

    /** The rig for a picture of the given size: the design rig scaled like the painting, rounded. */
    public static List<Bone> rig(int width, int height) {
        AffineTransform t = designToPicture(width, height);
        List<Bone> out = new ArrayList<>();
        for (Bone b : designRig()) {
            Point2D s = t.transform(new Point2D.Double(b.sx(), b.sy()), null);
            Point2D e = t.transform(new Point2D.Double(b.ex(), b.ey()), null);
            out.add(new Bone(b.name(), b.parent(), (int) Math.round(s.getX()), (int) Math.round(s.getY()),
                    (int) Math.round(e.getX()), (int) Math.round(e.getY()), b.order(), b.reach()));
        }
        return out;
    }

    /** The rig as indented JSON, one bone per line. */
    public static String rigJson(List<Bone> bones) {
        StringBuilder sb = new StringBuilder("{\n  \"name\": \"biped\",\n  \"bones\": [\n");
        for (int i = 0; i < bones.size(); i++) {
            Bone b = bones.get(i);
            String parent = b.parent() == null ? "null" : "\"" + b.parent() + "\"";
            sb.append(String.format(Locale.ROOT,
                    "    {\"name\": %-14s \"parent\": %-14s \"start\": [%d, %d], \"end\": [%d, %d], \"order\": %d%s}%s%n",
                    "\"" + b.name() + "\",", parent + ",", b.sx(), b.sy(), b.ex(), b.ey(), b.order(),
                    b.reach() == null ? "" : String.format(Locale.ROOT, ", \"reach\": %.1f", b.reach()),
                    i + 1 < bones.size() ? "," : ""));
        }
        return sb.append("  ]\n}\n").toString().replace("\r\n", "\n");
    }

    private static Bone bone(String name, String parent, int[] s, int[] e, int order) {
        return new Bone(name, parent, s[0], s[1], e[0], e[1], order, null);
    }

    static int[] mirror(int[] p, boolean m) {
        return m ? new int[] {DESIGN_WIDTH - p[0], p[1]} : p;
    }

    private static AffineTransform designToPicture(int width, int height) {
        double s = Math.min(width / (double) DESIGN_WIDTH, height / (double) DESIGN_HEIGHT);
        AffineTransform t = new AffineTransform();
        t.translate((width - DESIGN_WIDTH * s) / 2, (height - DESIGN_HEIGHT * s) / 2);
        t.scale(s, s);
        return t;
    }

    // =====================================================================================
    // painting
    // =====================================================================================

    /** Paints the character on a transparent picture of the given size. */
    public static BufferedImage paint(int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
        g.setRenderingHint(RenderingHints.KEY_RENDERING, RenderingHints.VALUE_RENDER_QUALITY);
        g.transform(designToPicture(width, height));
        new CharacterDrawing(g).paint();
        g.dispose();
        return img;
    }

}
