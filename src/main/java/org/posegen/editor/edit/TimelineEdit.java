package org.posegen.editor.edit;

import java.util.Locale;

import org.posegen.animation.ClipKey;
import org.posegen.animation.Ease;
import org.posegen.animation.Timeline;
import org.posegen.editor.document.Document;

/**
 * A change of the clip on the timeline: the document's {@link Timeline} before and after. A key
 * added (or set again) at a time, deleted, moved, its ease changed; the clip's frame rate or loop
 * changed; a new clip started or one opened from a file. The mode and the selection stay. Made
 * through the named factories, one per operation, each against the document as it is now.
 */
public final class TimelineEdit extends DocumentEdit {
    private final String label;
    private final Timeline before;
    private final Timeline after;

    private TimelineEdit(Document document, String label, Timeline after) {
        super(document);
        this.label = label;
        this.before = document.timeline();
        this.after = after;
    }

    /** {@code key} put in at its time; it replaces a key already there ("Set key at ..."). */
    public static TimelineEdit addKey(Document d, ClipKey key) {
        boolean replaces = d.timeline().keyAt(key.time()) >= 0;
        return new TimelineEdit(d, (replaces ? "Set key at " : "Add key at ") + Timeline.seconds(key.time()),
                d.timeline().withKey(key));
    }

    /** Key {@code k} deleted. */
    public static TimelineEdit deleteKey(Document d, int k) {
        return new TimelineEdit(d, "Delete key at " + Timeline.seconds(d.timeline().key(k).time()), d.timeline().withoutKey(k));
    }

    /**
     * Key {@code k} moved to {@code time} seconds.
     *
     * @throws IllegalArgumentException when another key is at that time
     */
    public static TimelineEdit moveKey(Document d, int k, double time) {
        return new TimelineEdit(d, "Move key from " + Timeline.seconds(d.timeline().key(k).time()) + " to "
                + Timeline.seconds(time), d.timeline().withKeyMoved(k, time));
    }

    /** Key {@code k}'s ease (the way to the next key) set to {@code e}. */
    public static TimelineEdit setEase(Document d, int k, Ease e) {
        return new TimelineEdit(d, "Set ease of key at " + Timeline.seconds(d.timeline().key(k).time()) + " to " + e,
                d.timeline().withEase(k, e));
    }

    /** The clip's frame rate. */
    public static TimelineEdit setFps(Document d, double fps) {
        String f = fps == Math.rint(fps) ? String.valueOf((long) fps) : String.format(Locale.ROOT, "%.2f", fps);
        return new TimelineEdit(d, "Set clip rate to " + f + " fps", d.timeline().withFps(fps));
    }

    /** Whether the clip loops. */
    public static TimelineEdit setLoop(Document d, boolean loop) {
        return new TimelineEdit(d, loop ? "Loop the clip" : "Play the clip once", d.timeline().withLoop(loop));
    }

    /** A new clip without keys in place of the present one. */
    public static TimelineEdit newClip(Document d, String name) {
        return new TimelineEdit(d, "New clip", Timeline.empty(name));
    }

    /** A clip opened from a file in place of the present one ({@code fileName} for the name). */
    public static TimelineEdit openClip(Document d, String fileName, Timeline opened) {
        return new TimelineEdit(d, "Open clip " + fileName, opened);
    }

    /** The timeline after the edit. */
    public Timeline after() {
        return after;
    }

    @Override
    protected void apply(boolean toAfter) {
        document.setTimeline(toAfter ? after : before);
    }

    @Override
    public String name() {
        return label;
    }
}
