package org.posegen.editor;

/**
 * The timeline ruler's view of time: which span of seconds the ruler shows, and where a second lies
 * on it. Unzoomed it shows the whole length (the clip and a second more); zooming in narrows the view
 * around a chosen time, scrolling moves it, and the view never leaves {@code [0, length]}. Times are
 * seconds, positions pixels from the ruler's left edge; a margin is kept free at both ends. Holds no
 * Swing; confined to the editor's thread.
 */
public final class TimeScale {
    /** The narrowest view, seconds (a few frames at any rate). */
    public static final double MIN_SPAN = 0.25;
    /** Screen pixels wanted at least between two labelled ticks. */
    public static final int LABEL_GAP = 80;
    private static final double[] STEPS = {0.05, 0.1, 0.25, 0.5, 1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 1800, 3600};

    private final int margin;
    private double length = 2;
    /** The view's span as a share of the length, 1 = whole. */
    private double zoom = 1;
    private double start;

    /** @param margin pixels kept free at the left and the right end */
    public TimeScale(int margin) {
        this.margin = margin;
    }

    /** Sets the length (seconds) the ruler can show; the view stays inside it. */
    public void setLength(double seconds) {
        length = Math.max(MIN_SPAN, seconds);
        clamp();
    }

    public double length() {
        return length;
    }

    /** The seconds the view spans. */
    public double span() {
        return Math.max(Math.min(MIN_SPAN, length), length * zoom);
    }

    /** The first second in view. */
    public double start() {
        return start;
    }

    /** Whether the view shows less than the whole length. */
    public boolean zoomed() {
        return span() < length - 1e-9;
    }

    /** The x of time {@code s} on a ruler {@code width} pixels wide. */
    public double x(double s, int width) {
        return margin + (s - start) / span() * usable(width);
    }

    /** The time at x on a ruler {@code width} pixels wide (not snapped, may lie outside the view). */
    public double time(double x, int width) {
        return start + (x - margin) / usable(width) * span();
    }

    /**
     * Zooms by {@code factor} (above 1 shows less, closer), keeping {@code around} (seconds) at the
     * same place on the ruler.
     */
    public void zoom(double factor, double around) {
        if (!(factor > 0) || Double.isInfinite(factor)) {
            return;
        }
        double oldSpan = span();
        double share = (around - start) / oldSpan;
        zoom = Math.max(MIN_SPAN / length, Math.min(1, zoom / factor));
        start = around - share * span();
        clamp();
    }

    /** Shows the whole length again. */
    public void reset() {
        zoom = 1;
        start = 0;
    }

    /** Moves the view by {@code seconds} (positive: later). */
    public void scroll(double seconds) {
        if (Double.isFinite(seconds)) {
            start += seconds;
            clamp();
        }
    }

    /** Scrolls just enough that {@code s} is in view (the playhead while playing). */
    public void reveal(double s) {
        double span = span();
        if (s < start) {
            start = s;
        } else if (s > start + span) {
            start = s - span;
        }
        clamp();
    }

    /** Seconds between labelled ticks on a ruler {@code width} pixels wide: at least {@link #LABEL_GAP} apart. */
    public double labelStep(int width) {
        double perSecond = usable(width) / span();
        for (double s : STEPS) {
            if (s * perSecond >= LABEL_GAP) {
                return s;
            }
        }
        return STEPS[STEPS.length - 1];
    }

    private double usable(int width) {
        return Math.max(1, width - 2 * margin);
    }

    private void clamp() {
        zoom = Math.max(MIN_SPAN / length, Math.min(1, zoom));
        start = Math.max(0, Math.min(start, length - span()));
    }
}
