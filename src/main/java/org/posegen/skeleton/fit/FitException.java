package org.posegen.skeleton.fit;

/**
 * The picture's silhouette cannot be fitted: no opaque pixels, no recognisable biped, or several
 * characters. The message says why in one line, fit to show a user (the caller names the file).
 * {@link #shape()} tells a silhouette the fit could not read as a biped (the user can still place the
 * bones by hand) from a picture with no one character in it.
 */
public final class FitException extends IllegalArgumentException {
    private final boolean shape;

    /** A silhouette that is not read as a biped. */
    public FitException(String message) {
        this(message, true);
    }

    /**
     * @param shape true when the picture shows one character whose shape the fit cannot read, false
     *              when it shows none or several (no opaque pixels, no transparent background)
     */
    public FitException(String message, boolean shape) {
        super(message);
        this.shape = shape;
    }

    /** True when one character was seen and only its shape was not read as a biped. */
    public boolean shape() {
        return shape;
    }
}
