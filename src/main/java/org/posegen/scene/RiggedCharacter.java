package org.posegen.scene;

import java.awt.image.BufferedImage;

import org.posegen.mesh.AlphaMask;
import org.posegen.skinning.BindSettings;
import org.posegen.io.PictureIO;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.Deformer;
import org.posegen.skinning.DrawOrder;
import org.posegen.skinning.Influences;
import org.posegen.skinning.SkinningService;
import org.posegen.skinning.Weights;

/**
 * A picture bound to a rig: its canvas mesh, the weight map, and a posed skeleton that deforms the
 * mesh. The core object the command line, the benchmark and the editor work on. Not thread-safe.
 */
public final class RiggedCharacter {
    private final BufferedImage picture;
    private final SkeletonData rig;
    private BindSettings settings;
    private final double sigma;
    private final byte[] alphaMask;
    private final CanvasMesh mesh;
    private final Skeleton skeleton;
    private final Deformer deformer;
    private final float[] positions;
    private Weights weights;
    private Influences influences;
    private int[] triangleOrder;

    private RiggedCharacter(BufferedImage picture, byte[] alphaMask, SkeletonData rig, BindSettings settings,
                            CanvasMesh mesh, Weights weights) {
        this.picture = picture;
        this.alphaMask = alphaMask != null ? alphaMask : AlphaMask.of(picture);
        this.rig = rig;
        this.settings = settings;
        this.sigma = settings.effectiveSigma(mesh);
        this.mesh = mesh;
        this.skeleton = new Skeleton(rig);
        this.deformer = new Deformer(rig.boneCount(), settings.blend());
        this.positions = mesh.restPositions().clone();
        setWeights(weights != null ? weights : SkinningService.compute(mesh, rig, settings.method(), sigma, this.alphaMask));
    }

    /** Meshes {@code picture} and binds it to {@code rig}, in the rest pose. */
    public static RiggedCharacter bind(BufferedImage picture, SkeletonData rig, BindSettings settings) {
        BufferedImage argb = PictureIO.toArgb(picture);
        byte[] mask = AlphaMask.of(argb);
        CanvasMesh mesh = CanvasBuilder.forPicture(argb, mask, settings.cell(), settings.trim());
        return new RiggedCharacter(argb, mask, rig, settings, mesh, null);
    }

    /** Binds with given weights instead of computing them (for restoring edited weights). */
    public static RiggedCharacter bind(BufferedImage picture, SkeletonData rig, BindSettings settings, CanvasMesh mesh, Weights weights) {
        return new RiggedCharacter(PictureIO.toArgb(picture), null, rig, settings, mesh, weights);
    }

    public BufferedImage picture() {
        return picture;
    }

    public SkeletonData rig() {
        return rig;
    }

    public BindSettings settings() {
        return settings;
    }

    /** The picture's alpha, one byte per pixel row by row (what contour skinning measures in); do not modify. */
    public byte[] alphaMask() {
        return alphaMask;
    }

    /** Switches how bone motions are blended (the settings follow) and re-deforms. */
    public void setBlendMode(BlendMode mode) {
        settings = settings.withBlend(mode);
        deformer.setMode(mode);
        deform();
    }

    /** The sigma in pixels in use (the rig's default when the settings left it open). */
    public double sigma() {
        return sigma;
    }

    public CanvasMesh mesh() {
        return mesh;
    }

    /**
     * The deformed positions, x y per vertex in picture pixels: this character's own array (the
     * mesh stays at rest), rewritten by {@link #deform()}; do not modify.
     */
    public float[] positions() {
        return positions;
    }

    /** The posed skeleton; after changing it call {@link #deform()}. */
    public Skeleton skeleton() {
        return skeleton;
    }

    public Weights weights() {
        return weights;
    }

    /** Replaces the weight map (normalised) and re-deforms. */
    public void setWeights(Weights w) {
        if (w.vertexCount() != mesh.vertexCount() || w.boneCount() != rig.boneCount()) {
            throw new IllegalArgumentException("weights are " + w.vertexCount() + "x" + w.boneCount()
                    + ", need " + mesh.vertexCount() + "x" + rig.boneCount());
        }
        this.weights = w;
        this.influences = Influences.of(w);
        this.triangleOrder = DrawOrder.triangleOrder(mesh.triangles(), w, rig);
        deform();
    }

    /**
     * Triangle numbers in drawing order by the rig's bone draw orders (see {@link DrawOrder}), for
     * the renderer's {@code setTriangleOrder}; recomputed by {@link #setWeights}. Do not modify.
     */
    public int[] triangleOrder() {
        return triangleOrder;
    }

    public Influences influences() {
        return influences;
    }

    /** Applies a stored pose (angles root to leaves, shortest rotations, then its IK targets) and deforms. */
    public void applyPose(Pose pose) {
        pose.applyTo(skeleton);
        deform();
    }

    /** Sets absolute angles (radians, NaN = unturned) and deforms. */
    public void setAngles(double[] radians) {
        skeleton.setAngles(radians);
        deform();
    }

    /** Back to the rest pose. */
    public void setToRest() {
        skeleton.setToRest();
        System.arraycopy(mesh.restPositions(), 0, positions, 0, positions.length);
    }

    /** Recomputes the deformed mesh from the current skeleton pose. */
    public void deform() {
        deformer.deform(mesh, influences, skeleton, positions);
    }
}
