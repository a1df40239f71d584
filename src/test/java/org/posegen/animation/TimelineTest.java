package org.posegen.animation;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.SkeletonData;
import org.posegen.testutil.TestRigs;

class TimelineTest {
    private static final SkeletonData RIG = TestRigs.biped();

    private static ClipKey key(double t, double head) {
        return ClipKey.inline(t, new Pose("k", Map.of("head", head)), Ease.LINEAR);
    }

    @Test
    void keysGoInInTimeOrderAndAKeyAtTheSameTimeIsReplacedKeepingItsTime() {
        Timeline t = Timeline.empty(null).withKey(key(1, 90)).withKey(key(0.25, 100)).withKey(key(0.5, 110));
        assertEquals(List.of(0.25, 0.5, 1.0), t.keys().stream().map(ClipKey::time).toList());
        Timeline replaced = t.withKey(key(0.5 + 1e-7, 45));
        assertEquals(3, replaced.keyCount());
        assertEquals(0.5, replaced.key(1).time(), 0);
        assertEquals(45, replaced.key(1).pose().anglesDegrees().get("head"), 0);
        assertEquals(Timeline.DEFAULT_NAME, t.name());
    }

    @Test
    void movingAKeyKeepsTheOrderAndRefusesAnotherKeysTime() {
        Timeline t = Timeline.empty("m").withKey(key(0, 90)).withKey(key(0.5, 100)).withKey(key(1, 110));
        Timeline moved = t.withKeyMoved(0, 0.75);
        assertEquals(List.of(0.5, 0.75, 1.0), moved.keys().stream().map(ClipKey::time).toList());
        assertEquals(90, moved.key(1).pose().anglesDegrees().get("head"), 0);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> t.withKeyMoved(0, 1));
        assertTrue(e.getMessage().contains("already a key at 1 s"), e.getMessage());
        assertThrows(ClipException.class, () -> t.withKeyMoved(0, -0.5));
    }

    @Test
    void neighboursAndTheFrameGrid() {
        Timeline t = Timeline.empty("n").withKey(key(0, 90)).withKey(key(0.5, 100)).withKey(key(1, 110));
        assertEquals(1, t.keyAt(0.5));
        assertEquals(-1, t.keyAt(0.4));
        assertEquals(0, t.keyBefore(0.5), "a key at the time is not before it");
        assertEquals(1, t.keyBefore(0.51));
        assertEquals(2, t.keyAfter(0.5));
        assertEquals(-1, t.keyAfter(1));
        assertEquals(-1, t.keyBefore(0));
        assertEquals(10 / 24.0, t.snap(0.43), 1e-12);
        assertEquals(0, t.snap(-3), 0);
    }

    @Test
    void theClipItPlaysAsHoldsTheFirstKeyFromTimeZero() {
        assertNull(Timeline.empty("e").toClip(), "no keys, no clip");
        Timeline t = Timeline.empty("h").withKey(key(0.5, 100)).withKey(key(1, 150)).withLoop(true);
        Clip c = t.toClip();
        assertEquals(3, c.keys().size());
        assertEquals(0, c.keys().get(0).time(), 0);
        assertTrue(c.loop());
        ResolvedClip r = ResolvedClip.of(c, RIG);
        assertArrayEquals(r.sample(0.5), r.sample(0.2), 1e-12, "held until the first key");
        assertArrayEquals(new Pose("p", Map.of("head", 100.0)).absoluteAngles(RIG), r.sample(0.3), 1e-9);

        Clip once = Timeline.empty("o").withKey(key(0, 100)).withLoop(true).toClip();
        assertFalse(once.loop(), "one key cannot loop: it plays once");
        assertEquals(1, once.frameCount());
    }

    @Test
    void badRatesAndTimesAreRefusedNamingTheKey() {
        assertThrows(ClipException.class, () -> Timeline.empty("r").withFps(0));
        assertThrows(ClipException.class, () -> Timeline.empty("r").withFps(241));
        ClipException e = assertThrows(ClipException.class,
                () -> new Timeline("x", 24, false, List.of(key(1, 90), key(0.5, 90))));
        assertEquals(1, e.keyIndex());
        assertThrows(ClipException.class, () -> Timeline.empty("l").withKey(key(Clip.MAX_DURATION + 1, 90)));
    }
}
