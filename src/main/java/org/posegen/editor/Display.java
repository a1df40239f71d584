package org.posegen.editor;

import org.posegen.math.Angles;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.Joints;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;

/**
 * What the view draws, in preallocated arrays rewritten after every change without allocating
 * during a drag: bone segments ({@code x0 y0 x1 y1} per bone), control points ({@code x y} per
 * joint, with a colour each: joints an automatic fit is unsure of in a warning colour, see
 * {@link FitCheck}) and the vertex positions ({@code x y} per vertex, the mesh's rest positions or a bound
 * character's deformed ones), all in picture pixels. Also the pose preview (a tween shown without
 * changing the document). Confined to the editor's thread.
 */
public final class Display {
    private float[] segments = new float[0];
    private float[] controlPoints = new float[0];
    private int[] controlPointColors = new int[0];
    private boolean[] toCheck = new boolean[0];
    private FitCheck check = FitCheck.NONE;
    private float[] positions = new float[0];
    private boolean previewing;
    private boolean previewAdoptable;
    private double[] preview = new double[0];

    /** Fits the arrays to a rig and its joints (allocates only when the counts change). */
    void resize(SkeletonData rig, Joints joints) {
        if (segments.length != 4 * rig.boneCount()) {
            segments = new float[4 * rig.boneCount()];
        }
        if (controlPoints.length != 2 * joints.count()) {
            controlPoints = new float[2 * joints.count()];
            controlPointColors = new int[joints.count()];
            toCheck = new boolean[joints.count()];
        }
    }

    /** The joints of the last automatic fit to check, from now on; colours them for {@code rig}. */
    void check(FitCheck c, SkeletonData rig, Joints joints) {
        check = c;
        writeColors(rig, joints);
    }

    /** The joints of the last automatic fit to check (none when nothing was fitted). */
    public FitCheck fitCheck() {
        return check;
    }

    /**
     * A colour per control point (the live array, do not modify): {@link RenderStyle#WARNING_CONTROL_POINT_COLOR}
     * for joints still to check, else {@link RenderStyle#DEFAULT_CONTROL_POINT_COLOR}.
     */
    public int[] controlPointColors() {
        return controlPointColors;
    }

    /** Bone segments as drawn; the live array, do not modify. */
    public float[] segments() {
        return segments;
    }

    /** Control points as drawn; the live array, do not modify. */
    public float[] controlPoints() {
        return controlPoints;
    }

    /** Vertex positions as drawn; the live array (the mesh's or a character's), do not modify. */
    public float[] positions() {
        return positions;
    }

    /** The screen angle of a bone as drawn, radians in [0, 2pi). */
    public double angle(int bone) {
        int s = 4 * bone;
        return Angles.boneAngle(segments[s], segments[s + 1], segments[s + 2], segments[s + 3]);
    }

    /** Shows a rig being dragged ({@link FitDrag#work()}) over the picture at rest. */
    void showDrag(double[] work, Joints joints, CanvasMesh mesh) {
        for (int i = 0; i < segments.length; i++) {
            segments[i] = (float) work[i];
        }
        for (int j = 0; j < joints.count(); j++) {
            int e = joints.firstEnd(j);
            int o = 4 * (e / 2) + ((e & 1) == 1 ? 2 : 0);
            controlPoints[2 * j] = (float) work[o];
            controlPoints[2 * j + 1] = (float) work[o + 1];
        }
        positions = mesh.restPositions();
    }

    /** Shows the rest skeleton and its control points over the picture at rest (fit mode). */
    void showRest(SkeletonData rig, Joints joints, CanvasMesh mesh) {
        for (int b = 0; b < rig.boneCount(); b++) {
            BoneData d = rig.bone(b);
            segments[4 * b] = (float) d.startX();
            segments[4 * b + 1] = (float) d.startY();
            segments[4 * b + 2] = (float) d.endX();
            segments[4 * b + 3] = (float) d.endY();
        }
        joints.writePositions(controlPoints);
        writeColors(rig, joints);
        positions = mesh.restPositions();
    }

    private void writeColors(SkeletonData rig, Joints joints) {
        check.mark(rig, joints, toCheck);
        for (int j = 0; j < toCheck.length; j++) {
            controlPointColors[j] = toCheck[j] ? RenderStyle.WARNING_CONTROL_POINT_COLOR : RenderStyle.DEFAULT_CONTROL_POINT_COLOR;
        }
    }

    /**
     * Shows a posed skeleton (pose mode) and, when {@code bound} is its character, the picture
     * deformed by it; else the picture at rest.
     */
    void showPose(Skeleton posed, RiggedCharacter bound, CanvasMesh mesh) {
        posed.writeSegments(segments);
        if (bound != null) {
            bound.deform();
            positions = bound.positions();
        } else {
            positions = mesh.restPositions();
        }
    }

    /** Starts or continues showing {@code rotations} instead of the document's pose (a tween: edits start from the document's). */
    void preview(double[] rotations) {
        preview(rotations, false);
    }

    /**
     * Starts or continues showing {@code rotations} instead of the document's pose.
     *
     * @param adoptable whether edits start from the pose shown (the timeline's playhead) rather than
     *                  the document's (a tween on its way to the document's pose)
     */
    void preview(double[] rotations, boolean adoptable) {
        if (preview.length != rotations.length) {
            preview = new double[rotations.length];
        }
        System.arraycopy(rotations, 0, preview, 0, rotations.length);
        previewing = true;
        previewAdoptable = adoptable;
    }

    /** Whether a preview is shown that edits start from (see {@link #preview(double[], boolean)}). */
    boolean isPreviewAdoptable() {
        return previewing && previewAdoptable;
    }

    /** Stops the preview; returns whether one was shown. */
    boolean endPreview() {
        boolean was = previewing;
        previewing = false;
        return was;
    }

    public boolean isPreviewing() {
        return previewing;
    }

    /** The previewed rotations; the live array. */
    double[] previewRotations() {
        return preview;
    }
}
