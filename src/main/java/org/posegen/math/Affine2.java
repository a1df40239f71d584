package org.posegen.math;

/**
 * A mutable 2D affine transform in picture pixels: x' = m00*x + m01*y + tx, y' = m10*x + m11*y + ty.
 * Rigid motions are the ones built by {@link #setRotationAbout}; mutators return {@code this}.
 */
public final class Affine2 {
    public double m00 = 1, m01, tx;
    public double m10, m11 = 1, ty;

    public Affine2() {
    }

    public Affine2(Affine2 other) {
        set(other);
    }

    public Affine2 set(Affine2 o) {
        m00 = o.m00; m01 = o.m01; tx = o.tx;
        m10 = o.m10; m11 = o.m11; ty = o.ty;
        return this;
    }

    public Affine2 idt() {
        m00 = 1; m01 = 0; tx = 0;
        m10 = 0; m11 = 1; ty = 0;
        return this;
    }

    public Affine2 copy() {
        return new Affine2(this);
    }

    /**
     * Sets this to the rotation by {@code angle} radians counter-clockwise on screen about pixel
     * (px, py). With y pointing down that is the matrix [[cos, sin], [-sin, cos]].
     */
    public Affine2 setRotationAbout(double px, double py, double angle) {
        double c = Math.cos(angle), s = Math.sin(angle);
        m00 = c; m01 = s;
        m10 = -s; m11 = c;
        tx = px - (c * px + s * py);
        ty = py - (-s * px + c * py);
        return this;
    }

    /** Sets this to the translation by (dx, dy). */
    public Affine2 setTranslation(double dx, double dy) {
        idt();
        tx = dx;
        ty = dy;
        return this;
    }

    /** Pre-multiplies: this = other * this, so {@code other} is applied after this transform. */
    public Affine2 preMul(Affine2 o) {
        double a00 = o.m00 * m00 + o.m01 * m10;
        double a01 = o.m00 * m01 + o.m01 * m11;
        double a02 = o.m00 * tx + o.m01 * ty + o.tx;
        double a10 = o.m10 * m00 + o.m11 * m10;
        double a11 = o.m10 * m01 + o.m11 * m11;
        double a12 = o.m10 * tx + o.m11 * ty + o.ty;
        m00 = a00; m01 = a01; tx = a02;
        m10 = a10; m11 = a11; ty = a12;
        return this;
    }

    /** Post-multiplies: this = this * other, so {@code other} is applied before this transform. */
    public Affine2 mul(Affine2 o) {
        double a00 = m00 * o.m00 + m01 * o.m10;
        double a01 = m00 * o.m01 + m01 * o.m11;
        double a02 = m00 * o.tx + m01 * o.ty + tx;
        double a10 = m10 * o.m00 + m11 * o.m10;
        double a11 = m10 * o.m01 + m11 * o.m11;
        double a12 = m10 * o.tx + m11 * o.ty + ty;
        m00 = a00; m01 = a01; tx = a02;
        m10 = a10; m11 = a11; ty = a12;
        return this;
    }

    /** Inverts this transform in place. @throws IllegalStateException when it is singular */
    public Affine2 inv() {
        double det = m00 * m11 - m01 * m10;
        if (det == 0) {
            throw new IllegalStateException("singular transform");
        }
        double i00 = m11 / det, i01 = -m01 / det;
        double i10 = -m10 / det, i11 = m00 / det;
        double itx = -(i00 * tx + i01 * ty);
        double ity = -(i10 * tx + i11 * ty);
        m00 = i00; m01 = i01; tx = itx;
        m10 = i10; m11 = i11; ty = ity;
        return this;
    }

    public double applyX(double x, double y) {
        return m00 * x + m01 * y + tx;
    }

    public double applyY(double x, double y) {
        return m10 * x + m11 * y + ty;
    }

    /** The rotation angle of the linear part, counter-clockwise on screen, in (-pi, pi]. */
    public double rotation() {
        return Math.atan2(m01, m00);
    }

    @Override
    public String toString() {
        return "[" + m00 + ", " + m01 + ", " + tx + "; " + m10 + ", " + m11 + ", " + ty + "]";
    }
}
