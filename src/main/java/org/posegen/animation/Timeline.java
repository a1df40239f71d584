package org.posegen.animation;

import java.util.ArrayList;
import java.util.List;

/**
 * A clip as the editor holds it while it is being made, an immutable value: a name, a frame rate
 * (frames per second), whether it loops, and keys at strictly increasing times in seconds, which
 * may be none and need not start at 0. {@link #toClip()} makes the {@link Clip} it plays as (and is
 * saved as): the first key is held from time 0 until its own time. Methods returning a timeline
 * allocate a new one.
 */
public record Timeline(String name, double fps, boolean loop, List<ClipKey> keys) {
    /** Name of a new clip. */
    public static final String DEFAULT_NAME = "clip";
    /** Frame rate of a new clip. */
    public static final double DEFAULT_FPS = 24;
    /** Two keys closer than this, seconds, are at the same time. */
    public static final double SAME_TIME = Clip.MIN_KEY_GAP;

    /** @throws ClipException naming the key at fault: times not increasing, negative or too late; a bad rate */
    public Timeline {
        name = name == null || name.isBlank() ? DEFAULT_NAME : name;
        keys = List.copyOf(keys);
        if (!(fps >= Clip.MIN_FPS && fps <= Clip.MAX_FPS)) {
            throw new ClipException(-1, "fps must be more than 0 and at most " + (int) Clip.MAX_FPS + ", got " + fps);
        }
        if (keys.size() > Clip.MAX_KEYS) {
            throw new ClipException(-1, "a clip holds at most " + Clip.MAX_KEYS + " keys, got " + keys.size());
        }
        for (int k = 0; k < keys.size(); k++) {
            double t = keys.get(k).time();
            if (!(t >= 0 && t <= Clip.MAX_DURATION)) {
                throw new ClipException(k, "time must be 0 to " + (int) Clip.MAX_DURATION + " seconds, got " + t);
            }
            if (k > 0 && !(t > keys.get(k - 1).time())) {
                throw new ClipException(k, "times must increase strictly: " + t + " s is not after keys[" + (k - 1)
                        + "]'s " + keys.get(k - 1).time() + " s");
            }
        }
    }

    /** A new clip without keys: {@value #DEFAULT_FPS} fps, not looping. */
    public static Timeline empty(String name) {
        return new Timeline(name, DEFAULT_FPS, false, List.of());
    }

    /** The timeline of a clip (read from a file). */
    public static Timeline of(Clip c) {
        return new Timeline(c.name(), c.fps(), c.loop(), c.keys());
    }

    public int keyCount() {
        return keys.size();
    }

    public ClipKey key(int k) {
        return keys.get(k);
    }

    /** The last key's time, seconds; 0 without keys. */
    public double duration() {
        return keys.isEmpty() ? 0 : keys.get(keys.size() - 1).time();
    }

    /** The key at {@code time} (within {@link #SAME_TIME}), or -1. */
    public int keyAt(double time) {
        for (int k = 0; k < keys.size(); k++) {
            if (Math.abs(keys.get(k).time() - time) <= SAME_TIME) {
                return k;
            }
        }
        return -1;
    }

    /** The last key before {@code time} (by more than {@link #SAME_TIME}), or -1. */
    public int keyBefore(double time) {
        int r = -1;
        for (int k = 0; k < keys.size() && keys.get(k).time() < time - SAME_TIME; k++) {
            r = k;
        }
        return r;
    }

    /** The first key after {@code time} (by more than {@link #SAME_TIME}), or -1. */
    public int keyAfter(double time) {
        for (int k = 0; k < keys.size(); k++) {
            if (keys.get(k).time() > time + SAME_TIME) {
                return k;
            }
        }
        return -1;
    }

    /** {@code time} on the frame grid (a whole number of 1/fps), at least 0. */
    public double snap(double time) {
        return Math.max(0, Math.round(time * fps) / fps);
    }

    /** This timeline with {@code key} put in at its time, in place of a key at the same time if there is one. */
    public Timeline withKey(ClipKey key) {
        List<ClipKey> r = new ArrayList<>(keys);
        int same = keyAt(key.time());
        if (same >= 0) {
            r.set(same, key.atTime(keys.get(same).time()));
        } else {
            int at = 0;
            while (at < r.size() && r.get(at).time() < key.time()) {
                at++;
            }
            r.add(at, key);
        }
        return new Timeline(name, fps, loop, r);
    }

    /** This timeline without key {@code k}. */
    public Timeline withoutKey(int k) {
        List<ClipKey> r = new ArrayList<>(keys);
        r.remove(k);
        return new Timeline(name, fps, loop, r);
    }

    /**
     * This timeline with key {@code k} moved to {@code time}.
     *
     * @throws IllegalArgumentException when another key is at that time
     */
    public Timeline withKeyMoved(int k, double time) {
        int other = keyAt(time);
        if (other >= 0 && other != k) {
            throw new IllegalArgumentException("there is already a key at " + seconds(time));
        }
        return withoutKey(k).withKey(keys.get(k).atTime(time));
    }

    /** This timeline with key {@code k}'s ease (the way to the next key) set to {@code e}. */
    public Timeline withEase(int k, Ease e) {
        List<ClipKey> r = new ArrayList<>(keys);
        r.set(k, keys.get(k).withEase(e));
        return new Timeline(name, fps, loop, r);
    }

    public Timeline withFps(double f) {
        return new Timeline(name, f, loop, keys);
    }

    public Timeline withLoop(boolean l) {
        return new Timeline(name, fps, l, keys);
    }

    public Timeline withName(String n) {
        return new Timeline(n, fps, loop, keys);
    }

    /**
     * The clip this timeline plays as, or null without keys: the keys as they are, with a copy of the
     * first key at time 0 in front when the first key is later (so the clip holds it until then). A
     * looping timeline plays once while it is too short to loop (fewer than two keys, or shorter than
     * one frame).
     */
    public Clip toClip() {
        if (keys.isEmpty()) {
            return null;
        }
        List<ClipKey> r = new ArrayList<>(keys);
        if (r.get(0).time() > 0) {
            r.add(0, r.get(0).atTime(0).withEase(Ease.STEP));
        }
        boolean canLoop = loop && r.size() >= 2 && Math.round(r.get(r.size() - 1).time() * fps) >= 1;
        return new Clip(name, fps, canLoop, r);
    }

    /** "0.5 s", "1.25 s": a time for names and messages. */
    public static String seconds(double t) {
        double r = Math.round(t * 1000) / 1000.0;
        return (r == Math.rint(r) ? String.valueOf((long) r) : String.valueOf(r)) + " s";
    }
}
