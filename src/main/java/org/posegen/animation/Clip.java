package org.posegen.animation;

import java.util.List;

/**
 * A keyframed animation as a clip file holds it (before it is put on a rig, see
 * {@link ResolvedClip}): a name, a frame rate, whether it loops, and keys at strictly increasing
 * times from 0. The duration is the last key's time. Frames are evenly spaced, about 1/fps apart:
 * {@code round(duration * fps)} of them covering [0, duration) when looping (the first frame is not
 * repeated at the end), one more covering [0, duration] inclusive when not.
 */
public record Clip(String name, double fps, boolean loop, List<ClipKey> keys) {
    /** Fastest frame rate accepted. */
    public static final double MAX_FPS = 240;
    /**
     * Slowest frame rate accepted: one frame per 100 s (a GIF's frame delay holds at most 655 s, and
     * below this a rate is a mistake).
     */
    public static final double MIN_FPS = 0.01;
    /** Most keys accepted (more than one per frame of a 10-minute clip at 30 fps; more takes minutes to load). */
    public static final int MAX_KEYS = 20_000;
    /**
     * Least time between two keys, seconds: closer keys would fall on one time in the engine files
     * (their times are written to six decimals) and give a zero-length clip.
     */
    public static final double MIN_KEY_GAP = 1e-6;
    /** Longest duration accepted, seconds (10 minutes). */
    public static final double MAX_DURATION = 600;

    /** @throws ClipException naming the key at fault */
    public Clip {
        keys = List.copyOf(keys);
        if (!(fps >= MIN_FPS && fps <= MAX_FPS)) {
            throw new ClipException(-1, "fps must be more than 0 and at most " + (int) MAX_FPS + " (at least " + MIN_FPS + "), got " + fps);
        }
        if (keys.size() > MAX_KEYS) {
            throw new ClipException(-1, "a clip holds at most " + MAX_KEYS + " keys, got " + keys.size());
        }
        if (keys.isEmpty()) {
            throw new ClipException(-1, "a clip needs at least one key");
        }
        for (int k = 0; k < keys.size(); k++) {
            double t = keys.get(k).time();
            if (!Double.isFinite(t)) {
                throw new ClipException(k, "time must be a number of seconds, got " + t);
            }
            if (k == 0 && t != 0) {
                throw new ClipException(k, "the first key's time must be 0, got " + t);
            }
            if (k > 0 && !(t >= keys.get(k - 1).time() + MIN_KEY_GAP)) {
                throw new ClipException(k, "times must increase strictly (by at least " + MIN_KEY_GAP + " s): " + t
                        + " s is not after keys[" + (k - 1) + "]'s " + keys.get(k - 1).time() + " s");
            }
            if (t > MAX_DURATION) {
                throw new ClipException(k, "time " + t + " s makes the clip longer than " + (int) (MAX_DURATION / 60)
                        + " minutes");
            }
        }
        if (loop && keys.size() < 2) {
            throw new ClipException(-1, "a looping clip needs at least two keys (it lasts until its last key's time)");
        }
        if (loop && Math.round(keys.get(keys.size() - 1).time() * fps) < 1) {
            throw new ClipException(keys.size() - 1, "the looping clip is shorter than one frame at " + fps + " fps");
        }
    }

    /** Seconds: the last key's time. */
    public double duration() {
        return keys.get(keys.size() - 1).time();
    }

    /** {@code round(duration * fps)}, plus one when not looping (the last frame shows the last key). */
    public int frameCount() {
        return steps() + (loop ? 0 : 1);
    }

    /**
     * The time of frame {@code i} (0-based, below {@link #frameCount()}): {@code i * duration / round(duration * fps)},
     * which is i / fps whenever duration * fps is whole; 0 for the one frame of a clip of one key.
     */
    public double frameTime(int i) {
        if (i < 0 || i >= frameCount()) {
            throw new IndexOutOfBoundsException("frame " + i + " of " + frameCount());
        }
        int steps = steps();
        return steps == 0 ? 0 : i == steps ? duration() : i * duration() / steps;
    }

    /** The time between frames, seconds (1 / fps when duration * fps is whole). */
    public double frameInterval() {
        int steps = steps();
        return steps == 0 ? 1 / fps : duration() / steps;
    }

    private int steps() {
        return (int) Math.round(duration() * fps);
    }

    /** The same clip with other keys (validated again). */
    public Clip withKeys(List<ClipKey> newKeys) {
        return new Clip(name, fps, loop, newKeys);
    }
}
