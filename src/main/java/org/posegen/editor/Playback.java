package org.posegen.editor;

import java.util.List;
import java.util.function.LongSupplier;

import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.animation.Timeline;
import org.posegen.editor.document.Mode;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;

/**
 * The timeline's playhead and playback clock. The playhead is a time in seconds; moving it (or
 * playing) shows the character posed as the document's clip is at that time, exactly as
 * {@code animate} renders it ({@link ResolvedClip} of {@link Timeline#toClip()}), through the
 * session's preview, so the document does not change. Playing runs in real time by a clock (nanoseconds,
 * {@code System::nanoTime} in the editor, a fake one in tests): each {@link #tick()} shows the
 * frame the clock has reached at the clip's rate, wrapping at the duration when the clip loops and
 * stopping at its end when not. Keys naming bones the rig lacks apply to the bones it has;
 * {@link #takeNotice()} names the others once. Confined to the editor's thread.
 */
public final class Playback {
    private final EditorSession session;
    private final LongSupplier clock;
    private double time;
    private boolean playing;
    private long startNanos;
    private double startTime;
    private Timeline resolvedTimeline;
    private SkeletonData resolvedRig;
    private ResolvedClip resolved;
    private Skeleton skeleton;
    private double[] scratch;
    private double[] rotations;
    private List<String> reported = List.of();
    private String notice;

    /** @param clock nanoseconds, monotonic ({@code System::nanoTime}) */
    public Playback(EditorSession session, LongSupplier clock) {
        this.session = session;
        this.clock = clock;
    }

    /** The playhead, seconds. */
    public double time() {
        return time;
    }

    public boolean isPlaying() {
        return playing;
    }

    /**
     * The document's clip on the current rig, resolved again only when the clip or the rig changed;
     * null while the clip has no keys.
     */
    public ResolvedClip clip() {
        Timeline t = session.document().timeline();
        SkeletonData rig = session.rig();
        if (t != resolvedTimeline || rig != resolvedRig) {
            resolvedTimeline = t;
            resolvedRig = rig;
            Clip c = t.toClip();
            resolved = c == null ? null : ResolvedClip.of(c, rig, true);
            List<String> missing = resolved == null ? List.of() : resolved.missingBones();
            if (!missing.isEmpty() && !missing.equals(reported)) {
                notice = "The clip's keys name " + Pose.listed(missing) + ", which this skeleton lacks; "
                        + "they apply to the bones it has";
            }
            reported = missing;
        }
        return resolved;
    }

    /** A message about the clip for the user (bones its keys name that the rig lacks), then null until the next. */
    public String takeNotice() {
        clip();
        String n = notice;
        notice = null;
        return n;
    }

    /**
     * Moves the playhead to {@code t} seconds (clamped to 0 .. {@link Clip#MAX_DURATION}) and shows the
     * clip's pose there; while playing, playing goes on from there.
     */
    public void seek(double t) {
        time = Double.isFinite(t) ? Math.max(0, Math.min(Clip.MAX_DURATION, t)) : 0;
        if (playing) {
            startTime = time;
            startNanos = clock.getAsLong();
        }
        session.batch(() -> {
            show();
            session.fire(Change.TIMELINE);
        });
    }

    /** Shows the clip's pose at the playhead (nothing while the clip has no keys). */
    public void show() {
        ResolvedClip c = clip();
        if (c == null) {
            return;
        }
        int bones = c.rig().boneCount();
        if (skeleton == null || skeleton.data() != c.rig()) {
            skeleton = new Skeleton(c.rig());
            scratch = new double[bones];
            rotations = new double[bones];
        }
        c.pose(time, skeleton, scratch);
        LocalPose.capture(skeleton, rotations);
        session.batch(() -> {
            if (session.mode() != Mode.POSE) {
                session.setMode(Mode.POSE);
            }
            session.display().preview(rotations, true); // edits start from the pose shown here
            session.redraw();
        });
    }

    /**
     * Starts playing from the playhead (from 0 when a clip that does not loop is at its end); nothing
     * while the clip has no keys.
     */
    public void play() {
        ResolvedClip c = clip();
        if (c == null || playing) {
            return;
        }
        if (!c.clip().loop() && time >= c.clip().duration() - Timeline.SAME_TIME) {
            time = 0;
        }
        playing = true;
        startTime = time;
        startNanos = clock.getAsLong();
        seek(time);
    }

    /** Stops playing; the playhead stays where it is. */
    public void pause() {
        if (playing) {
            playing = false;
            session.fire(Change.TIMELINE);
        }
    }

    /** Play or pause (Space). */
    public void toggle() {
        if (playing) {
            pause();
        } else {
            play();
        }
    }

    /**
     * Shows the frame the clock has reached: {@code startTime + floor(elapsed * fps) / fps}, wrapped
     * at the duration when the clip loops; a clip that does not loop stops at its end.
     *
     * @return whether it is still playing
     */
    public boolean tick() {
        ResolvedClip c = clip();
        if (!playing) {
            return false;
        }
        if (c == null) {
            pause();
            return false;
        }
        Clip clip = c.clip();
        double elapsed = Math.max(0, (clock.getAsLong() - startNanos) / 1e9);
        double t = startTime + Math.floor(elapsed * clip.fps() + 1e-9) / clip.fps();
        double d = clip.duration();
        if (clip.loop() && d > 0) {
            t %= d;
        } else if (t >= d) {
            t = d;
            playing = false;
        }
        if (t != time || !playing) {
            time = t;
            session.batch(() -> {
                show();
                session.fire(Change.TIMELINE);
            });
        }
        return playing;
    }

    /** The playhead to the key before it (nothing when there is none). */
    public void previousKey() {
        int k = session.document().timeline().keyBefore(time);
        if (k >= 0) {
            seek(session.document().timeline().key(k).time());
        }
    }

    /** The playhead to the key after it (nothing when there is none). */
    public void nextKey() {
        int k = session.document().timeline().keyAfter(time);
        if (k >= 0) {
            seek(session.document().timeline().key(k).time());
        }
    }

    /**
     * Absolute angles of every bone at key {@code k} of the document's timeline (radians, by bone
     * index of the rig), as a new array; what the onion skin draws.
     */
    public double[] keyAngles(int k) {
        ResolvedClip c = clip();
        int offset = c.keyCount() - session.document().timeline().keyCount(); // the hold toClip put in front
        return c.keyAngles(k + offset);
    }
}
