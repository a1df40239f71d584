package org.posegen.picking;

/**
 * A ray {@code origin + t * direction, t >= 0} in scene space: picture pixels in x and y (origin
 * top-left, y down) and z towards the viewer (the picture lies in z = 0). A small mutable value;
 * setters return {@code this}.
 */
public final class Ray {
    public double ox, oy, oz;
    public double dx, dy, dz;

    public Ray() {
    }

    public Ray set(double ox, double oy, double oz, double dx, double dy, double dz) {
        this.ox = ox;
        this.oy = oy;
        this.oz = oz;
        this.dx = dx;
        this.dy = dy;
        this.dz = dz;
        return this;
    }

    /** x of the point at parameter {@code t}. */
    public double x(double t) {
        return ox + t * dx;
    }

    /** y of the point at parameter {@code t}. */
    public double y(double t) {
        return oy + t * dy;
    }

    /** z of the point at parameter {@code t}. */
    public double z(double t) {
        return oz + t * dz;
    }

    @Override
    public String toString() {
        return "Ray[(" + ox + ", " + oy + ", " + oz + ") + t (" + dx + ", " + dy + ", " + dz + ")]";
    }
}
