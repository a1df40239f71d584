package org.posegen.skinning;

import java.util.stream.IntStream;

import org.posegen.math.Bounds;
import org.posegen.math.Geometry;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.SkeletonData;

/**
 * Binds canvas vertices to bones (thesis 5.4). Distances are measured from each vertex's rest
 * position to each bone's rest segment. Work is split over the available cores.
 */
public final class SkinningService {
    /** Default sigma as a fraction of the diagonal of the character's box (its canvas mesh's). */
    public static final double DEFAULT_SIGMA_FRACTION = 0.03;
    /** Vertices per parallel task. */
    private static final int CHUNK = 4096;
    /** A Gaussian term this many natural-log units below the largest one is below 1e-26 of it: 0. */
    static final double LOG_CUTOFF = 60;

    private SkinningService() {
    }

    /**
     * The default sigma in pixels: {@value #DEFAULT_SIGMA_FRACTION} of the diagonal of the box
     * around the canvas mesh, at least 1 px. The canvas trims fully transparent squares (by
     * default), so this is the character's opaque area to a cell, whatever the bones do: a joint
     * dragged far away does not change every weight. (Before, the box was the bones'.)
     */
    public static double defaultSigma(CanvasMesh mesh) {
        float[] p = mesh.restPositions();
        if (p.length == 0) {
            return 1.0;
        }
        double[] b = Bounds.of(p);
        return Math.max(1.0, DEFAULT_SIGMA_FRACTION * Math.hypot(b[2] - b[0], b[3] - b[1]));
    }

    /**
     * Computes weights with the given method; {@code sigma} (pixels) is used by gaussian and contour.
     * Contour without a picture treats the whole picture as opaque; prefer the overload with the mask.
     */
    public static Weights compute(CanvasMesh mesh, SkeletonData skeleton, SkinningMethod method, double sigma) {
        return compute(mesh, skeleton, method, sigma, null);
    }

    /**
     * Computes weights with the given method; {@code sigma} (pixels) is used by gaussian and contour,
     * {@code alphaMask} (the picture's alpha, row by row, as {@code AlphaMask.of} gives it; null
     * = all opaque) by contour only.
     */
    public static Weights compute(CanvasMesh mesh, SkeletonData skeleton, SkinningMethod method, double sigma,
                                  byte[] alphaMask) {
        return switch (method) {
            case BINARY -> binary(mesh, skeleton);
            case GAUSSIAN -> gaussian(mesh, skeleton, sigma);
            case CONTOUR -> contour(mesh, skeleton, sigma, alphaMask);
        };
    }

    /**
     * The contour variant: the Gaussian of {@link #gaussian} (same sigma, same reach) of the distance
     * from each bone measured along paths inside the picture's opaque area, on the picture's pixels.
     * A vertex no path reaches from a bone gets 0 for it; one reached by no bone goes to its nearest
     * bone by straight distance.
     *
     * @param alphaMask the picture's alpha, {@code pictureWidth * pictureHeight} values row by row, or
     *                  null to treat every pixel as opaque (then it equals gaussian up to the grid)
     */
    public static Weights contour(CanvasMesh mesh, SkeletonData skeleton, double sigma, byte[] alphaMask) {
        return ContourSkinning.compute(mesh, skeleton, sigma, alphaMask);
    }

    /** Variant A: every vertex fully bound to its nearest bone (the first in rig order on a tie). */
    public static Weights binary(CanvasMesh mesh, SkeletonData skeleton) {
        int n = mesh.vertexCount();
        int nb = skeleton.boneCount();
        double[] seg = segments(skeleton);
        float[] rest = mesh.restPositions();
        float[] out = Weights.allocate(n, nb);
        forChunks(n, (from, to) -> {
            for (int v = from; v < to; v++) {
                out[v * nb + nearestBone(rest[2 * v], rest[2 * v + 1], seg, -1)] = 1;
            }
        });
        return new Weights(n, nb, out);
    }

    /**
     * Variant B: the weight of bone b is the Gaussian f(x) = 1/(s*sqrt(2pi)) * exp(-x^2 / (2 s^2))
     * of the distance x, with s = sigma * reach(b), divided by the sum over all bones. It is
     * computed in log space relative to the largest term, so it never underflows to 0/0: where all
     * terms are tiny the result tends to the nearest bone, as the exact formula does.
     */
    public static Weights gaussian(CanvasMesh mesh, SkeletonData skeleton, double sigma) {
        checkSigma(sigma);
        int n = mesh.vertexCount();
        int nb = skeleton.boneCount();
        double[] seg = segments(skeleton);
        double[] logNorm = new double[nb];
        double[] inv2s2 = new double[nb];
        for (int b = 0; b < nb; b++) {
            double s = sigma * skeleton.bone(b).reach();
            logNorm[b] = -Math.log(s);
            inv2s2[b] = 1.0 / (2 * s * s);
        }
        float[] rest = mesh.restPositions();
        float[] out = Weights.allocate(n, nb);
        forChunks(n, (from, to) -> {
            double[] logs = new double[nb];
            for (int v = from; v < to; v++) {
                double px = rest[2 * v], py = rest[2 * v + 1];
                for (int b = 0; b < nb; b++) {
                    double d2 = Geometry.pointSegmentDistanceSq(px, py, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3]);
                    logs[b] = logNorm[b] - d2 * inv2s2[b];
                }
                writeNormalized(logs, out, v * nb, px, py, seg);
            }
        });
        return new Weights(n, nb, out);
    }

    /** Smallest and largest sigma accepted, in pixels. */
    public static final double MIN_SIGMA = 1e-3, MAX_SIGMA = 1e6;

    /** @throws IllegalArgumentException unless sigma is a number of pixels in [MIN_SIGMA, MAX_SIGMA] */
    static void checkSigma(double sigma) {
        if (!(sigma >= MIN_SIGMA && sigma <= MAX_SIGMA)) {
            throw new IllegalArgumentException("sigma must be between " + MIN_SIGMA + " and " + (long) MAX_SIGMA
                    + " pixels, got " + sigma);
        }
    }

    /**
     * Turns one vertex's log-weights ({@code nb} values, -Inf for "no weight") into normalised weights
     * at {@code out[o..o+nb)}, relative to the largest term so nothing underflows to 0/0. A vertex with
     * no finite log-weight goes wholly to its nearest bone by straight distance. Overwrites {@code logs}.
     */
    static void writeNormalized(double[] logs, float[] out, int o, double px, double py, double[] seg) {
        int nb = seg.length / 4;
        double max = Double.NEGATIVE_INFINITY;
        for (int b = 0; b < nb; b++) {
            if (logs[b] > max) {
                max = logs[b];
            }
        }
        if (max == Double.NEGATIVE_INFINITY || Double.isNaN(max) || max == Double.POSITIVE_INFINITY) {
            for (int b = 0; b < nb; b++) {
                out[o + b] = 0;
            }
            out[o + nearestBone(px, py, seg, -1)] = 1;
            return;
        }
        double sum = 0;
        for (int b = 0; b < nb; b++) {
            double e = logs[b] - max;
            double w = e < -LOG_CUTOFF || Double.isNaN(e) ? 0 : Math.exp(e);
            logs[b] = w;
            sum += w;
        }
        double inv = 1.0 / sum; // sum >= 1: the largest term is exp(0)
        for (int b = 0; b < nb; b++) {
            out[o + b] = (float) (logs[b] * inv);
        }
    }

    /**
     * The bone whose rest segment (x0 y0 x1 y1 per bone in {@code seg}) is nearest to (px, py), the
     * first in rig order on a tie, leaving out bone {@code exclude} (-1 for none); 0 if none compares.
     */
    static int nearestBone(double px, double py, double[] seg, int exclude) {
        int best = -1;
        double bestD = Double.POSITIVE_INFINITY;
        for (int b = 0, nb = seg.length / 4; b < nb; b++) {
            if (b == exclude) {
                continue;
            }
            double d = Geometry.pointSegmentDistanceSq(px, py, seg[4 * b], seg[4 * b + 1], seg[4 * b + 2], seg[4 * b + 3]);
            if (d < bestD) {
                bestD = d;
                best = b;
            }
        }
        return Math.max(best, 0);
    }

    /** Rest segments of all bones, x0 y0 x1 y1 per bone, in a new array. */
    static double[] segments(SkeletonData skeleton) {
        return skeleton.restSegments(new double[4 * skeleton.boneCount()]);
    }

    interface RangeTask {
        void run(int from, int to);
    }

    /** Runs {@code task} over [0, n) in chunks, in parallel when there is enough work. */
    static void forChunks(int n, RangeTask task) {
        int chunks = (n + CHUNK - 1) / CHUNK;
        if (chunks <= 1) {
            task.run(0, n);
            return;
        }
        IntStream.range(0, chunks).parallel().forEach(c -> task.run(c * CHUNK, Math.min(n, (c + 1) * CHUNK)));
    }
}
