package org.posegen.math;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;

/** Properties of the plane helpers over random inputs. */
class GeometryPropertiesTest {

    @Property(tries = 500)
    void segmentDistanceIsTheMinimumOverPointsOnTheSegment(
            @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double px, @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double py,
            @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double ax, @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double ay,
            @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double bx, @ForAll @DoubleRange(min = -500, max = 500) @net.jqwik.api.constraints.Scale(3) double by) {
        double d = Geometry.pointSegmentDistance(px, py, ax, ay, bx, by);
        double sampled = Double.MAX_VALUE;
        for (int i = 0; i <= 2000; i++) {
            double t = i / 2000.0;
            sampled = Math.min(sampled, Math.hypot(px - (ax + t * (bx - ax)), py - (ay + t * (by - ay))));
        }
        assertTrue(d <= sampled + 1e-9, "never farther than a sampled point");
        double step = Math.hypot(bx - ax, by - ay) / 2000;
        assertTrue(sampled - d <= step + 1e-9, "and no nearer than the samples allow: " + d + " vs " + sampled);
    }

    @Property(tries = 500)
    void shortestRotationLandsOnTheTargetWithinHalfATurn(
            @ForAll @DoubleRange(min = -20, max = 20) @net.jqwik.api.constraints.Scale(6) double from,
            @ForAll @DoubleRange(min = -20, max = 20) @net.jqwik.api.constraints.Scale(6) double to) {
        double r = Angles.shortestRotation(from, to);
        assertTrue(r > -Math.PI - 1e-12 && r <= Math.PI + 1e-12);
        assertEquals(0, Angles.shortestRotation(Angles.normalize(from + r), to), 1e-9);
    }

    @Property(tries = 300)
    void boneAngleInvertsTheDirectionVector(@ForAll @DoubleRange(min = 0, max = 6.28) @net.jqwik.api.constraints.Scale(6) double a,
                                            @ForAll @DoubleRange(min = 0.01, max = 1000) double length) {
        double ex = 5 + length * Math.cos(a), ey = 7 - length * Math.sin(a); // y down on screen
        double back = Angles.boneAngle(5, 7, ex, ey);
        assertEquals(0, Angles.shortestRotation(a, back), 1e-6);
    }
}
