package org.posegen.cli;

import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;
import picocli.CommandLine.Option;

/** What the rendered pictures show. */
public final class OutputOptions {
    @Option(names = "--bones", description = "Draw the bones over the picture.")
    boolean bones;

    @Option(names = "--wireframe", description = "Draw the mesh wireframe over the picture.")
    boolean wireframe;

    @Option(names = "--scale", paramLabel = "FACTOR", defaultValue = "1",
            description = "Output size as a multiple of the picture's (default: ${DEFAULT-VALUE}).")
    double scale;

    /** The style for the character's current pose (bone segments refreshed on each call). */
    RenderStyle style(RiggedCharacter c, float[] segments) {
        c.skeleton().writeSegments(segments);
        return new RenderStyle().showBones(bones).showWireframe(wireframe).boneSegments(segments);
    }

    /** Most output pixels per side. */
    static final int MAX_OUTPUT_SIDE = 16384;

    /** Checks that the picture at --scale gives an output of 1 to {@value #MAX_OUTPUT_SIDE} pixels per side. */
    void checkOutputSize(picocli.CommandLine.Model.CommandSpec spec, int width, int height) {
        long w = Math.round(width * scale), h = Math.round(height * scale);
        if (w < 1 || h < 1 || w > MAX_OUTPUT_SIDE || h > MAX_OUTPUT_SIDE) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), "--scale " + scale + " makes a "
                    + w + "x" + h + " picture of the " + width + "x" + height + " one; each side must be 1 to "
                    + MAX_OUTPUT_SIDE + " pixels");
        }
    }

    void validate(picocli.CommandLine.Model.CommandSpec spec) {
        if (!(scale > 0) || scale > 16) {
            throw new picocli.CommandLine.ParameterException(spec.commandLine(), "--scale must be in (0, 16], got " + scale);
        }
    }
}
