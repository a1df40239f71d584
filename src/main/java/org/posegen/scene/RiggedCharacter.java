package org.posegen.scene;

import java.awt.image.BufferedImage;

import org.posegen.io.PictureIO;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.Pose;
import org.posegen.skeleton.Skeleton;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.Deformer;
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
    private final BindSettings settings;
    private final double sigma;
    private final CanvasMesh mesh;
    private final Skeleton skeleton;
    private final Deformer deformer;
    private Weights weights;
    private Influences influences;

    private RiggedCharacter(BufferedImage picture, SkeletonData rig, BindSettings settings, CanvasMesh mesh, Weights weights) {
        this.picture = picture;
        this.rig = rig;
        this.settings = settings;
        this.sigma = Double.isNaN(settings.sigma()) ? SkinningService.defaultSigma(rig) : settings.sigma();
        this.mesh = mesh;
        this.skeleton = new Skeleton(rig);
        this.deformer = new Deformer(rig.boneCount());
        setWeights(weights != null ? weights : SkinningService.compute(mesh, rig, settings.method(), sigma));
    }

    /** Meshes {@code picture} and binds it to {@code rig}, in the rest pose. */
    public static RiggedCharacter bind(BufferedImage picture, SkeletonData rig, BindSettings settings) {
        BufferedImage argb = PictureIO.toArgb(picture);
        byte[] mask = settings.trim() ? PictureIO.alphaMask(argb) : null;
        CanvasMesh mesh = CanvasBuilder.build(argb.getWidth(), argb.getHeight(), settings.cell(), mask);
        if (mesh.vertexCount() == 0) {
            throw new IllegalArgumentException("the picture is fully transparent: nothing to mesh");
        }
        return new RiggedCharacter(argb, rig, settings, mesh, null);
    }

    /** Binds with given weights instead of computing them (for restoring edited weights). */
    public static RiggedCharacter bind(BufferedImage picture, SkeletonData rig, BindSettings settings, CanvasMesh mesh, Weights weights) {
        return new RiggedCharacter(PictureIO.toArgb(picture), rig, settings, mesh, weights);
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

    /** The sigma in pixels in use (the rig's default when the settings left it open). */
    public double sigma() {
        return sigma;
    }

    public CanvasMesh mesh() {
        return mesh;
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
        deform();
    }

    public Influences influences() {
        return influences;
    }

    /** Applies a stored pose (root to leaves, shortest rotations) and deforms. */
    public void applyPose(Pose pose) {
        skeleton.setAngles(pose.resolve(rig));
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
        mesh.resetToRest();
    }

    /** Recomputes the deformed mesh from the current skeleton pose. */
    public void deform() {
        deformer.deform(mesh, influences, skeleton);
    }
}
