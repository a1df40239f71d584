package org.posegen.cli;

import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.skeleton.fit.BipedFit;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** Times the automatic fit on the default character and on a 2048x2048 picture of it. */
@Command(name = "fit", mixinStandardHelpOptions = true,
        description = "Time the automatic biped fit on the default character (640x720) and on the same character "
                + "scaled into a 2048x2048 picture; prints one line per picture: wall-clock times and the median processor "
                + "time of the fitting thread (which a busy machine does not inflate).")
final class BenchFitCommand implements Callable<Integer> {
    @picocli.CommandLine.Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Option(names = "--runs", defaultValue = "15", description = "Timed runs per picture (default: ${DEFAULT-VALUE}).")
    int runs;

    @Option(names = "--warmup", defaultValue = "10", description = "Untimed warm-up runs per picture (default: ${DEFAULT-VALUE}).")
    int warmup;

    @Override
    public Integer call() {
        BenchCommand.checkRuns(spec, runs, warmup);
        BufferedImage character = PictureIO.read(Home.defaultPicture());
        for (BufferedImage p : new BufferedImage[]{character, square(character, 2048)}) {
            ThreadMXBean threads = ManagementFactory.getThreadMXBean();
            double[] cpu = new double[runs];
            double[] ms = Timing.measure(warmup, runs, () -> BipedFit.fit(p));
            for (int i = 0; i < runs; i++) { // the same runs again for the processor time alone (the fit is single-threaded)
                long t0 = threads.getCurrentThreadCpuTime();
                BipedFit.fit(p);
                cpu[i] = (threads.getCurrentThreadCpuTime() - t0) / 1e6;
            }
            double min = Arrays.stream(ms).min().orElse(0), max = Arrays.stream(ms).max().orElse(0);
            System.out.println(String.format(Locale.ROOT, "bench fit picture=%dx%d median_ms=%.1f min_ms=%.1f max_ms=%.1f cpu_median_ms=%.1f",
                    p.getWidth(), p.getHeight(), Timing.median(ms), min, max, Timing.median(cpu)));
            System.out.flush();
        }
        return 0;
    }

    /** The picture scaled to fill a side x side square, centred. */
    static BufferedImage square(BufferedImage p, int side) {
        BufferedImage out = new BufferedImage(side, side, BufferedImage.TYPE_INT_ARGB);
        double s = Math.min((double) side / p.getWidth(), (double) side / p.getHeight());
        int w = (int) Math.round(p.getWidth() * s), h = (int) Math.round(p.getHeight() * s);
        Graphics2D g = out.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(p, (side - w) / 2, (side - h) / 2, w, h, null);
        g.dispose();
        return out;
    }
}
