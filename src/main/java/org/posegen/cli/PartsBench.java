package org.posegen.cli;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.parts.PartGroups;
import org.posegen.parts.PartLayers;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapper;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningService;

/**
 * {@code bench parts}: the part map and the inpainting of what parts hide, on the default character
 * and on it scaled to a 2048 x 2048 picture (target 500 ms each).
 */
final class PartsBench {
    private PartsBench() {
    }

    static void run(int warmup, int runs) {
        BufferedImage source = PictureIO.toArgb(PictureIO.read(Home.defaultPicture()));
        SkeletonData rig = RigIO.read(Home.defaultRig());
        bench("default", source, rig, warmup, runs);
        int side = 2048;
        double s = Math.min((double) side / source.getWidth(), (double) side / source.getHeight());
        double ox = (side - source.getWidth() * s) / 2, oy = (side - source.getHeight() * s) / 2;
        BufferedImage big = new BufferedImage(side, side, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = big.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(source, (int) Math.round(ox), (int) Math.round(oy), (int) Math.round(source.getWidth() * s),
                (int) Math.round(source.getHeight() * s), null);
        g.dispose();
        List<BoneData> bones = new ArrayList<>();
        for (BoneData b : rig.bones()) {
            bones.add(b.withPositions(ox + s * b.startX(), oy + s * b.startY(), ox + s * b.endX(), oy + s * b.endY()));
        }
        bench("2048", big, rig.withBones(bones), Math.min(warmup, 5), runs);
    }

    private static void bench(String name, BufferedImage picture, SkeletonData rig, int warmup, int runs) {
        int w = picture.getWidth(), h = picture.getHeight();
        int[] argb = picture.getRGB(0, 0, w, h, null, 0, w);
        PartGroups groups = PartGroups.of(rig);
        double sigma = SkinningService.defaultSigma(org.posegen.skinning.BindSettings.defaults().canvasFor(picture));
        PartMap[] map = {PartMapper.compute(argb, w, h, groups, sigma)};
        line("parts-map", name, w, h, rig, Timing.measure(warmup, runs, () -> map[0] = PartMapper.compute(argb, w, h, groups, sigma)));
        line("parts-fill", name, w, h, rig, Timing.measure(warmup, runs, () -> PartLayers.compute(map[0], argb)));
    }

    private static void line(String op, String name, int w, int h, SkeletonData rig, double[] ms) {
        double min = java.util.Arrays.stream(ms).min().orElse(0), max = java.util.Arrays.stream(ms).max().orElse(0);
        System.out.println(String.format(Locale.ROOT, "bench %s picture=%s size=%dx%d bones=%d median_ms=%.3f min_ms=%.3f max_ms=%.3f",
                op, name, w, h, rig.boneCount(), Timing.median(ms), min, max));
        System.out.flush();
    }
}
