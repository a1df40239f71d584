package org.posegen.skeleton.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A fitted biped: the rig, a confidence 0..1 per joint (how clearly the silhouette shows it; see
 * {@link Biped#JOINTS} for the order) and what was noticed on the way.
 */
public record FitResult(org.posegen.skeleton.SkeletonData rig, double[] confidence, List<String> notes) {
    /** Joints below this confidence are listed as unsure. */
    public static final double UNSURE = 0.5;

    public FitResult {
        confidence = confidence.clone();
        notes = List.copyOf(notes);
    }

    @Override
    public double[] confidence() {
        return confidence.clone();
    }

    /** The confidence of joint {@code j}. */
    public double confidence(int j) {
        return confidence[j];
    }

    /** The names of the joints whose confidence is below {@link #UNSURE}. */
    public List<String> unsure() {
        return unsure(Biped.JOINTS);
    }

    /** What a person calls the joints whose confidence is below {@link #UNSURE} ("left knee", ...). */
    public List<String> unsureLabels() {
        return unsure(Biped.JOINT_LABELS);
    }

    private List<String> unsure(List<String> names) {
        List<String> r = new ArrayList<>();
        for (int j = 0; j < confidence.length; j++) {
            if (confidence[j] < UNSURE) {
                r.add(names.get(j));
            }
        }
        return r;
    }

    /** A report: one line per joint with its position and confidence, then the unsure joints and the notes. */
    public String report() {
        StringBuilder b = new StringBuilder();
        double[] j = Biped.joints(rig);
        for (int i = 0; i < Biped.JOINT_COUNT; i++) {
            b.append(String.format(Locale.ROOT, "%-12s %-24s %7.1f %7.1f  confidence %.2f%s%n", Biped.JOINTS.get(i),
                    Biped.JOINT_LABELS.get(i), j[2 * i], j[2 * i + 1], Math.floor(confidence[i] * 100 + 1e-9) / 100, // floored: 0.499 is no "0.50 (unsure)"
                    confidence[i] < UNSURE ? "  (unsure)" : ""));
        }
        List<String> u = unsure();
        b.append(u.isEmpty() ? "unsure: none" : "unsure: " + String.join(", ", u)).append(System.lineSeparator());
        for (String n : notes) {
            b.append("note: ").append(n).append(System.lineSeparator());
        }
        return b.toString();
    }
}
