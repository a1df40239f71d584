package org.posegen.assets;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.AlphaComposite;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;

/**
 * Throwaway debug preview of stored poses, independent of the real renderer. Applies a pose to the
 * rig as the pose files define it (absolute screen angles in degrees, 0 = right, 90 = up; bones not
 * listed ride rigidly along with their parent; root to leaves) and writes a two-panel picture: left a
 * crude rigid cut-out deformation (every pixel follows its nearest bone, no skinning), right the
 * posed stick figure (colour) over a faint copy of the picture and the rest rig (grey).
 *
 * <pre>
 * PosePreview [--image assets/character.png] [--rig assets/character.rig.json] [--poses poses]
 *             [--out /tmp]
 * </pre>
 * writes OUT/rig-overlay.png and OUT/pose-NAME.png for every poses/NAME.json.
 */
public final class PosePreview {
    private PosePreview() {
    }

    /** A bone of the rig, in rest-pose pixels. */
    record Bone(String name, String parent, double sx, double sy, double ex, double ey, int order) {
    }

    public static void main(String[] args) throws IOException {
        Path image = Path.of("assets/character.png");
        Path rigFile = Path.of("assets/character.rig.json");
        Path poses = Path.of("poses");
        Path out = Path.of("/tmp");
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--image" -> image = Path.of(args[++i]);
                case "--rig" -> rigFile = Path.of(args[++i]);
                case "--poses" -> poses = Path.of(args[++i]);
                case "--out" -> out = Path.of(args[++i]);
                default -> throw new IllegalArgumentException("unknown option " + args[i]);
            }
        }
        ObjectMapper json = new ObjectMapper();
        List<Bone> rig = readRig(json.readTree(rigFile.toFile()));
        BufferedImage picture = ImageIO.read(image.toFile());
        ImageIO.write(overlay(picture, rig), "png", out.resolve("rig-overlay.png").toFile());
        System.out.println("rest angles:");
        for (Bone b : rig) {
            System.out.printf("  %-12s %6.1f%n", b.name(), angle(b.sx(), b.sy(), b.ex(), b.ey()));
        }
        if (Files.isDirectory(poses)) {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(poses, "*.json")) {
                for (Path p : ds) {
                    JsonNode pose = json.readTree(p.toFile());
                    Map<String, Double> angles = new LinkedHashMap<>();
                    for (Map.Entry<String, JsonNode> e : pose.get("angles").properties()) {
                        angles.put(e.getKey(), e.getValue().asDouble());
                    }
                    String name = pose.get("name").asText();
                    File f = out.resolve("pose-" + name + ".png").toFile();
                    ImageIO.write(posePanel(picture, rig, angles, name), "png", f);
                    System.out.println("wrote " + f);
                }
            }
        }
    }

    static List<Bone> readRig(JsonNode root) {
        List<Bone> bones = new ArrayList<>();
        for (JsonNode b : root.get("bones")) {
            JsonNode p = b.get("parent");
            bones.add(new Bone(b.get("name").asText(), p == null || p.isNull() ? null : p.asText(),
                    b.get("start").get(0).asDouble(), b.get("start").get(1).asDouble(),
                    b.get("end").get(0).asDouble(), b.get("end").get(1).asDouble(),
                    b.has("order") ? b.get("order").asInt() : 0));
        }
        return bones;
    }

    /** Screen angle in degrees of start to end (y down, so up is 90). */
    static double angle(double sx, double sy, double ex, double ey) {
        double a = Math.toDegrees(Math.atan2(-(ey - sy), ex - sx));
        return a < 0 ? a + 360 : a;
    }

    /**
     * Rest-to-posed transforms per bone. Root to leaves: a bone first takes its parent's
     * transform; if the pose lists it, it is then turned about its (posed) start until it points at
     * the listed absolute angle.
     */
    static Map<String, AffineTransform> solve(List<Bone> rig, Map<String, Double> angles) {
        Map<String, AffineTransform> t = new HashMap<>();
        for (Bone b : ordered(rig)) {
            AffineTransform tb = b.parent() == null ? new AffineTransform() : new AffineTransform(t.get(b.parent()));
            Double target = angles.get(b.name());
            if (target != null) {
                Point2D s = tb.transform(new Point2D.Double(b.sx(), b.sy()), null);
                Point2D e = tb.transform(new Point2D.Double(b.ex(), b.ey()), null);
                double delta = Math.toRadians(target - angle(s.getX(), s.getY(), e.getX(), e.getY()));
                // counter-clockwise on screen (y down) is a negative Java2D rotation
                AffineTransform rot = AffineTransform.getRotateInstance(-delta, s.getX(), s.getY());
                rot.concatenate(tb);
                tb = rot;
            }
            t.put(b.name(), tb);
        }
        return t;
    }

    private static List<Bone> ordered(List<Bone> rig) {
        List<Bone> out = new ArrayList<>();
        List<Bone> left = new ArrayList<>(rig);
        while (!left.isEmpty()) {
            boolean progress = false;
            for (Iterator<Bone> it = left.iterator(); it.hasNext(); ) {
                Bone b = it.next();
                if (b.parent() == null || out.stream().anyMatch(o -> o.name().equals(b.parent()))) {
                    out.add(b);
                    it.remove();
                    progress = true;
                }
            }
            if (!progress) {
                throw new IllegalArgumentException("rig has a cycle or a missing parent: " + left);
            }
        }
        return out;
    }

    static BufferedImage overlay(BufferedImage picture, List<Bone> rig) {
        BufferedImage img = new BufferedImage(picture.getWidth(), picture.getHeight(), BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = graphics(img);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, img.getWidth(), img.getHeight());
        g.drawImage(picture, 0, 0, null);
        g.setComposite(AlphaComposite.SrcOver);
        sticks(g, rig, Map.of(), new Color(0, 200, 60), true);
        g.dispose();
        return img;
    }

    static BufferedImage posePanel(BufferedImage picture, List<Bone> rig, Map<String, Double> angles, String name) {
        int w = picture.getWidth(), h = picture.getHeight();
        BufferedImage img = new BufferedImage(2 * w, h, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = graphics(img);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, 2 * w, h);
        Map<String, AffineTransform> t = solve(rig, angles);
        // left: rigid cut-out, pixels follow their nearest bone, drawn by order
        Map<String, BufferedImage> parts = cutout(picture, rig);
        List<Bone> byOrder = new ArrayList<>(rig);
        byOrder.sort(Comparator.comparingInt(Bone::order));
        for (Bone b : byOrder) {
            g.drawImage(parts.get(b.name()), t.get(b.name()), null);
        }
        g.setColor(new Color(0, 0, 0, 80));
        g.drawLine(w, 0, w, h);
        // right: faint picture, rest sticks, posed sticks
        Graphics2D r = (Graphics2D) g.create();
        r.translate(w, 0);
        r.setComposite(AlphaComposite.getInstance(AlphaComposite.SRC_OVER, 0.25f));
        r.drawImage(picture, 0, 0, null);
        r.setComposite(AlphaComposite.SrcOver);
        sticks(r, rig, Map.of(), new Color(150, 150, 150), false);
        sticks(r, rig, t, new Color(220, 30, 60), true);
        r.setColor(Color.BLACK);
        r.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 22));
        r.drawString(name, 12, 28);
        r.dispose();
        g.dispose();
        return img;
    }

    private static Map<String, BufferedImage> cutout(BufferedImage picture, List<Bone> rig) {
        int w = picture.getWidth(), h = picture.getHeight();
        Map<String, BufferedImage> parts = new HashMap<>();
        for (Bone b : rig) {
            parts.put(b.name(), new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB));
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int argb = picture.getRGB(x, y);
                if ((argb >>> 24) == 0) {
                    continue;
                }
                Bone best = null;
                double bestD = Double.MAX_VALUE;
                for (Bone b : rig) {
                    double d = Line2D.ptSegDistSq(b.sx(), b.sy(), b.ex(), b.ey(), x, y);
                    if (d < bestD) {
                        bestD = d;
                        best = b;
                    }
                }
                parts.get(best.name()).setRGB(x, y, argb);
            }
        }
        return parts;
    }

    private static void sticks(Graphics2D g, List<Bone> rig, Map<String, AffineTransform> t, Color c, boolean joints) {
        g.setStroke(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (Bone b : rig) {
            AffineTransform tb = t.getOrDefault(b.name(), new AffineTransform());
            Point2D s = tb.transform(new Point2D.Double(b.sx(), b.sy()), null);
            Point2D e = tb.transform(new Point2D.Double(b.ex(), b.ey()), null);
            g.setColor(b.name().endsWith("_l") ? c.darker() : c);
            g.draw(new Line2D.Double(s, e));
            if (joints) {
                g.setColor(Color.BLACK);
                g.fill(new Ellipse2D.Double(s.getX() - 4, s.getY() - 4, 8, 8));
                g.setColor(Color.YELLOW);
                g.fill(new Ellipse2D.Double(e.getX() - 3, e.getY() - 3, 6, 6));
            }
        }
    }

    private static Graphics2D graphics(BufferedImage img) {
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        return g;
    }
}
