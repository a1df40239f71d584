package org.posegen.cli;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

import org.posegen.mesh.AlphaMask;
import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.GlSupport;
import org.posegen.render.OffscreenRenderer;
import org.posegen.render.RenderStyle;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.Deformer;
import org.posegen.skinning.Influences;
import org.posegen.skinning.SkinningService;
import org.posegen.skinning.Weights;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** Times the core operations on the thesis's canvas sizes. */
@Command(name = "bench", mixinStandardHelpOptions = true, subcommands = BenchFitCommand.class,
        description = {"Time canvas creation, skinning, posing and rendering on 640x480 canvases of 10,004 and "
                + "153,600 triangles with the default 19-bone biped; prints one line per measurement.",
                "bench fit times the automatic biped fit instead."})
final class BenchCommand implements Callable<Integer> {
    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    /** Most timed or warm-up runs per operation (a larger count only takes hours, it measures nothing new). */
    static final int MAX_RUNS = 10000;
    static final int WIDTH = 640;
    static final int HEIGHT = 480;
    static final int[][] GRIDS = {{82, 61}, {320, 240}};

    @Option(names = "--runs", defaultValue = "15", description = "Timed runs per operation (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--warmup", defaultValue = "30", description = "Untimed warm-up runs per operation (default: ${DEFAULT-VALUE}).")
    int warmup;

    @Option(names = "--no-render", description = "Skip the render measurement.")
    boolean noRender;

    @picocli.CommandLine.Parameters(arity = "0..1", paramLabel = "WHAT",
            description = "parts: time only the body-part map and the filling of hidden pixels (default character and 2048x2048).")
    String what;

    /** Refuses run counts below 1 (warm-up below 0) or above {@link #MAX_RUNS}: a usage error of {@code spec}. */
    static void checkRuns(picocli.CommandLine.Model.CommandSpec spec, int runs, int warmup) {
        if (runs < 1 || runs > MAX_RUNS || warmup < 0 || warmup > MAX_RUNS) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), "--runs must be 1 to " + MAX_RUNS
                    + " and --warmup 0 to " + MAX_RUNS + ", got --runs " + runs + " --warmup " + warmup);
        }
    }

    @Override
    public Integer call() {
        checkRuns(spec, runs, warmup);
        if (what != null) {
            if (!what.equals("parts")) {
                throw new picocli.CommandLine.ParameterException(spec.commandLine(), "unknown benchmark '" + what + "'; known: parts");
            }
            PartsBench.run(warmup, runs);
            return 0;
        }
        BufferedImage source = PictureIO.read(Home.defaultPicture());
        SkeletonData rig = fitted(RigIO.read(Home.defaultRig()), source.getWidth(), source.getHeight());
        BufferedImage picture = fittedPicture(source);
        int nb = rig.boneCount();
        byte[] mask = AlphaMask.of(picture);
        Pose a = new Pose("a", Map.of("upper_arm_r", 60.0, "lower_arm_r", 100.0, "upper_arm_l", 200.0, "upper_leg_l", 250.0));
        Pose b = new Pose("b", Map.of("upper_arm_r", 300.0, "lower_arm_r", 330.0, "upper_arm_l", 120.0, "upper_leg_l", 290.0));
        double[] pa = a.resolve(rig), pb = b.resolve(rig);
        OffscreenRenderer renderer = !noRender && GlSupport.isAvailable() ? new OffscreenRenderer() : null;
        try {
            for (int[] g : GRIDS) {
                int tris = 2 * g[0] * g[1];
                emit(Timing.line("canvas", tris, nb, Timing.measure(warmup, runs,
                        () -> CanvasBuilder.build(WIDTH, HEIGHT, g[0], g[1], null))));
                CanvasMesh mesh = CanvasBuilder.build(WIDTH, HEIGHT, g[0], g[1], null);
                emit(Timing.line("skin-binary", tris, nb, Timing.measure(warmup, runs,
                        () -> SkinningService.binary(mesh, rig))));
                double sigma = SkinningService.defaultSigma(mesh);
                emit(Timing.line("skin-gaussian", tris, nb, Timing.measure(warmup, runs,
                        () -> SkinningService.gaussian(mesh, rig, sigma))));
                emit(Timing.line("skin-contour", tris, nb, Timing.measure(warmup, runs,
                        () -> SkinningService.contour(mesh, rig, sigma, mask))));
                Weights w = SkinningService.gaussian(mesh, rig, sigma);
                Influences inf = Influences.of(w);
                Skeleton sk = new Skeleton(rig);
                Deformer def = new Deformer(nb);
                float[] posed = mesh.restPositions().clone();
                boolean[] flip = {false};
                emit(Timing.line("pose", tris, nb, Timing.measure(warmup, runs, () -> {
                    sk.setAngles(flip[0] ? pa : pb);
                    flip[0] = !flip[0];
                    def.deform(mesh, inf, sk, posed);
                })));
                if (renderer != null) {
                    RenderStyle style = new RenderStyle();
                    emit(Timing.line("render", tris, nb, Timing.measure(warmup, runs, () -> {
                        sk.setAngles(flip[0] ? pa : pb);
                        flip[0] = !flip[0];
                        def.deform(mesh, inf, sk, posed);
                        renderer.render(mesh, posed, picture, style, 1.0, null);
                    })));
                }
            }
            AnimationBench.run(warmup, runs, renderer, BenchCommand::emit);
        } finally {
            if (renderer != null) {
                renderer.close();
            }
        }
        if (renderer == null && !noRender) {
            System.out.println("# render skipped: " + GlSupport.unavailableReason());
        }
        emit(ExportBench.run(Math.min(warmup, 5), runs));
        return 0;
    }

    private static void emit(String line) {
        System.out.println(line);
        System.out.flush();
    }

    /** The rig moved with its picture when that is scaled into the 640x480 bench canvas (as {@link #fittedPicture}). */
    static SkeletonData fitted(SkeletonData rig, int pictureWidth, int pictureHeight) {
        double s = Math.min((double) WIDTH / pictureWidth, (double) HEIGHT / pictureHeight);
        double ox = (WIDTH - (int) Math.round(pictureWidth * s)) / 2;
        double oy = (HEIGHT - (int) Math.round(pictureHeight * s)) / 2;
        List<BoneData> bones = new ArrayList<>();
        for (BoneData b : rig.bones()) {
            bones.add(b.withPositions(ox + s * b.startX(), oy + s * b.startY(), ox + s * b.endX(), oy + s * b.endY()));
        }
        return rig.withBones(bones);
    }

    /** The picture scaled into 640x480, letterboxed. */
    static BufferedImage fittedPicture(BufferedImage p) {
        BufferedImage out = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_ARGB);
        double s = Math.min((double) WIDTH / p.getWidth(), (double) HEIGHT / p.getHeight());
        int w = (int) Math.round(p.getWidth() * s), h = (int) Math.round(p.getHeight() * s);
        Graphics2D g = out.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(p, (WIDTH - w) / 2, (HEIGHT - h) / 2, w, h, null); // same offset as fitted()
        g.dispose();
        return out;
    }
}
