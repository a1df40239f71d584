package org.posegen.editor.document;

import java.util.Arrays;

import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.BindSettings;

/**
 * What a weight map depends on: the mesh (by identity), the picture's alpha (by identity, for
 * contour skinning), the bones' geometry and reach, the method and the sigma in use. The blend mode
 * and the bones' names and draw orders do not change weights and are left out. Computed weights are
 * cached by it, painted weights are kept by it.
 */
public record WeightKey(CanvasMesh mesh, byte[] alphaMask, double[] geometry, BindSettings settings, double sigma) {
    /** The key of a document's parts. */
    public static WeightKey of(CanvasMesh mesh, byte[] alphaMask, SkeletonData rig, BindSettings settings) {
        double[] g = new double[rig.boneCount() * 6];
        for (int b = 0; b < rig.boneCount(); b++) {
            BoneData d = rig.bone(b);
            g[6 * b] = d.parent();
            g[6 * b + 1] = d.startX();
            g[6 * b + 2] = d.startY();
            g[6 * b + 3] = d.endX();
            g[6 * b + 4] = d.endY();
            g[6 * b + 5] = d.reach();
        }
        BindSettings norm = new BindSettings(settings.method(), 0, settings.cell(), settings.trim());
        return new WeightKey(mesh, alphaMask, g, norm, settings.effectiveSigma(mesh));
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof WeightKey k && k.mesh == mesh && k.alphaMask == alphaMask && Arrays.equals(k.geometry, geometry)
                && k.settings.equals(settings) && Double.compare(k.sigma, sigma) == 0;
    }

    @Override
    public int hashCode() {
        return System.identityHashCode(mesh) * 31 + Arrays.hashCode(geometry) * 17 + settings.hashCode()
                + Double.hashCode(sigma);
    }
}
