package org.posegen.assets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Checks the committed default character (assets/character.png) and its fitted rig. */
class DefaultCharacterTest {
    static final Path PNG = Path.of("assets/character.png");
    static final Path RIG = Path.of("assets/character.rig.json");

    /** The 19 bones and their parents. */
    static final Map<String, String> PARENTS = new LinkedHashMap<>();

    static {
        PARENTS.put("spine", null);
        PARENTS.put("neck", "spine");
        PARENTS.put("head", "neck");
        for (String s : new String[] {"_l", "_r"}) {
            PARENTS.put("shoulder" + s, "spine");
            PARENTS.put("upper_arm" + s, "shoulder" + s);
            PARENTS.put("lower_arm" + s, "upper_arm" + s);
            PARENTS.put("hand" + s, "lower_arm" + s);
            PARENTS.put("hip" + s, "spine");
            PARENTS.put("upper_leg" + s, "hip" + s);
            PARENTS.put("lower_leg" + s, "upper_leg" + s);
            PARENTS.put("foot" + s, "lower_leg" + s);
        }
    }

    record B(String name, String parent, int sx, int sy, int ex, int ey) {
    }

    static BufferedImage image;
    static JsonNode rigJson;
    static Map<String, B> bones;

    @BeforeAll
    static void load() throws IOException {
        image = ImageIO.read(PNG.toFile());
        assertNotNull(image, "assets/character.png is not a readable picture");
        rigJson = new ObjectMapper().readTree(RIG.toFile());
        bones = new LinkedHashMap<>();
        for (JsonNode b : rigJson.get("bones")) {
            for (String k : new String[] {"start", "end"}) {
                assertEquals(2, b.get(k).size(), b + " " + k);
                assertTrue(b.get(k).get(0).isInt() && b.get(k).get(1).isInt(), "integer coordinates: " + b);
            }
            JsonNode p = b.get("parent");
            B bone = new B(b.get("name").asText(), p == null || p.isNull() ? null : p.asText(),
                    b.get("start").get(0).asInt(), b.get("start").get(1).asInt(),
                    b.get("end").get(0).asInt(), b.get("end").get(1).asInt());
            assertNull(bones.put(bone.name(), bone), "duplicate bone " + bone.name());
        }
    }

    static int alpha(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) >>> 24;
    }

    @Test
    void pictureIsLargeEnoughWithTransparentBackground() {
        assertTrue(image.getHeight() >= 600, "height " + image.getHeight());
        assertEquals(640, image.getWidth());
        assertEquals(720, image.getHeight());
        assertTrue(image.getColorModel().hasAlpha());
        int w = image.getWidth(), h = image.getHeight();
        for (int[] c : new int[][] {{0, 0}, {w - 1, 0}, {0, h - 1}, {w - 1, h - 1}, {w / 2, 2}, {5, h / 2}}) {
            assertEquals(0, alpha(image, c[0], c[1]), "background at " + c[0] + "," + c[1]);
        }
        long transparent = 0, opaque = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int a = alpha(image, x, y);
                transparent += a == 0 ? 1 : 0;
                opaque += a == 255 ? 1 : 0;
            }
        }
        double total = (double) w * h;
        assertTrue(transparent / total > 0.5, "mostly background, got " + transparent / total);
        assertTrue(opaque / total > 0.15, "a character is there, got " + opaque / total);
    }

    @Test
    void rigHasTheNineteenNamedBonesWithTheirParents() {
        assertEquals("biped", rigJson.get("name").asText());
        assertEquals(PARENTS.keySet(), bones.keySet().stream().collect(java.util.stream.Collectors.toSet()));
        assertEquals(19, bones.size());
        for (B b : bones.values()) {
            assertEquals(PARENTS.get(b.name()), b.parent(), "parent of " + b.name());
            assertTrue(b.sx() != b.ex() || b.sy() != b.ey(), "zero-length bone " + b.name());
        }
        // parents come before children in the file
        List<String> order = List.copyOf(bones.keySet());
        for (B b : bones.values()) {
            if (b.parent() != null) {
                assertTrue(order.indexOf(b.parent()) < order.indexOf(b.name()), b.name() + " before its parent");
            }
        }
    }

    @Test
    void bonesAreConnected() {
        B spine = bones.get("spine");
        for (B b : bones.values()) {
            if (b.parent() == null) {
                continue;
            }
            B p = bones.get(b.parent());
            if (b.name().startsWith("shoulder")) {
                assertEquals(List.of(spine.ex(), spine.ey()), List.of(b.sx(), b.sy()), b.name() + " starts at spine end");
            } else if (b.name().startsWith("hip")) {
                assertEquals(List.of(spine.sx(), spine.sy()), List.of(b.sx(), b.sy()), b.name() + " starts at spine start");
            } else {
                assertEquals(List.of(p.ex(), p.ey()), List.of(b.sx(), b.sy()), b.name() + " starts at its parent's end");
            }
        }
        // spine runs up from the pelvis to the shoulders; the head is on top
        assertTrue(spine.ey() < spine.sy());
        assertTrue(bones.get("head").ey() < bones.get("head").sy());
        assertTrue(bones.get("neck").ey() < bones.get("neck").sy());
    }

    @Test
    void leftMeansSmallerX() {
        int cx = bones.get("spine").sx();
        for (String n : PARENTS.keySet()) {
            if (n.endsWith("_l")) {
                B l = bones.get(n), r = bones.get(n.substring(0, n.length() - 2) + "_r");
                assertTrue(l.ex() < cx && r.ex() > cx, n + " on the left, its twin on the right");
                assertTrue(l.ex() < r.ex(), n);
            }
        }
    }

    @Test
    void everyBoneLiesOnThePicture() {
        for (B b : bones.values()) {
            int mx = Math.round((b.sx() + b.ex()) / 2f), my = Math.round((b.sy() + b.ey()) / 2f);
            for (int[] p : new int[][] {{b.sx(), b.sy()}, {mx, my}, {b.ex(), b.ey()}}) {
                assertTrue(alpha(image, p[0], p[1]) > 128,
                        b.name() + " point " + p[0] + "," + p[1] + " is not on the character");
            }
            // and every point along it, in steps of 2 pixels
            double len = Math.hypot(b.ex() - b.sx(), b.ey() - b.sy());
            for (double t = 0; t <= len; t += 2) {
                int x = (int) Math.round(b.sx() + (b.ex() - b.sx()) * t / len);
                int y = (int) Math.round(b.sy() + (b.ey() - b.sy()) * t / len);
                assertTrue(alpha(image, x, y) > 128, b.name() + " passes off the character at " + x + "," + y);
            }
        }
    }

    @Test
    void legsAreSeparatedAtKneeHeight() {
        B kl = bones.get("lower_leg_l"), kr = bones.get("lower_leg_r");
        for (int y : new int[] {kl.sy(), (kl.sy() + kl.ey()) / 2, (bones.get("upper_leg_l").sy() + kl.sy()) / 2}) {
            assertTrue(gap(y, kl.sx(), kr.sx()) >= 16, "transparent gap between the legs at y=" + y);
        }
    }

    @Test
    void armsAreSeparatedFromTheTorso() {
        int cx = bones.get("spine").sx();
        for (String s : new String[] {"_l", "_r"}) {
            B wrist = bones.get("hand" + s);
            // on the wrist's row: arm (opaque), then background, then torso (opaque)
            assertTrue(alpha(image, cx, wrist.sy()) > 128, "torso at the wrist's height");
            assertTrue(gap(wrist.sy(), wrist.sx(), cx) >= 40, "background between arm and torso" + s);
            B fore = bones.get("lower_arm" + s);
            int my = (fore.sy() + fore.ey()) / 2, mx = (fore.sx() + fore.ex()) / 2;
            assertTrue(gap(my, mx, cx) >= 40, "background between forearm and torso" + s);
            // below the elbow there is only background
            for (int y = fore.sy() + 30; y < image.getHeight(); y++) {
                assertEquals(0, alpha(image, fore.sx(), y), "below the elbow" + s + " at y=" + y);
            }
        }
    }

    /** The longest run of fully transparent pixels on row y between x0 and x1 (either order). */
    static int gap(int y, int x0, int x1) {
        int best = 0, run = 0;
        for (int x = Math.min(x0, x1); x <= Math.max(x0, x1); x++) {
            run = alpha(image, x, y) == 0 ? run + 1 : 0;
            best = Math.max(best, run);
        }
        return best;
    }

    @Test
    void committedRigIsWhatThePainterWrites() throws IOException {
        String committed = Files.readString(RIG, StandardCharsets.UTF_8);
        assertEquals(DefaultCharacterPainter.rigJson(DefaultCharacterPainter.rig(640, 720)), committed,
                "assets/character.rig.json is stale: re-run DefaultCharacterPainter");
    }

    @Test
    void scaledCharacterStaysFitted() {
        BufferedImage small = DefaultCharacterPainter.paint(400, 600);
        Map<String, DefaultCharacterPainter.Bone> rig = new HashMap<>();
        for (DefaultCharacterPainter.Bone b : DefaultCharacterPainter.rig(400, 600)) {
            rig.put(b.name(), b);
            int mx = Math.round((b.sx() + b.ex()) / 2f), my = Math.round((b.sy() + b.ey()) / 2f);
            for (int[] p : new int[][] {{b.sx(), b.sy()}, {mx, my}, {b.ex(), b.ey()}}) {
                assertTrue(alpha(small, p[0], p[1]) > 128, "scaled " + b.name() + " at " + p[0] + "," + p[1]);
            }
        }
        assertEquals(19, rig.size());
        assertEquals(0, alpha(small, 0, 0));
    }
}
