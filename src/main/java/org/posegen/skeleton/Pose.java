package org.posegen.skeleton;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * A stored pose: absolute screen angles in degrees by bone name (0 = right, 90 = up, 180 = left,
 * 270 = down). Bones it does not list are not turned themselves and ride along with their parent.
 */
public record Pose(String name, Map<String, Double> anglesDegrees) {

    public Pose {
        anglesDegrees = Collections.unmodifiableMap(new LinkedHashMap<>(anglesDegrees));
    }

    /**
     * Angles in radians by bone index of {@code skeleton}, NaN for bones not listed.
     *
     * @throws SkeletonException when the pose names a bone the skeleton lacks
     */
    public double[] resolve(SkeletonData skeleton) {
        double[] r = new double[skeleton.boneCount()];
        java.util.Arrays.fill(r, Double.NaN);
        for (Map.Entry<String, Double> e : anglesDegrees.entrySet()) {
            int b = skeleton.indexOf(e.getKey());
            if (b < 0) {
                throw new SkeletonException(e.getKey(), "the pose names a bone that skeleton '"
                        + skeleton.name() + "' does not have");
            }
            r[b] = Math.toRadians(e.getValue());
        }
        return r;
    }

    /** The current pose of a skeleton, every bone listed. */
    public static Pose capture(String name, Skeleton skeleton) {
        Map<String, Double> m = new LinkedHashMap<>();
        SkeletonData d = skeleton.data();
        for (int b = 0; b < d.boneCount(); b++) {
            double deg = Math.toDegrees(skeleton.angle(b));
            m.put(d.bone(b).name(), Math.round(deg * 1000) / 1000.0);
        }
        return new Pose(name, m);
    }
}
