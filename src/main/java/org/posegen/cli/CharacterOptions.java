package org.posegen.cli;

import java.nio.file.Path;

import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.skinning.BindSettings;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindLimits;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;
import org.posegen.skinning.SkinningService;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** The options every command that binds a picture to a rig shares. */
public final class CharacterOptions {
    @Spec(Spec.Target.MIXEE)
    CommandSpec command;

    @Option(names = "--image", paramLabel = "IMG", description = "Character picture (PNG, JPEG, GIF, BMP or TIFF). Default: the default character.")
    Path image;

    @Option(names = "--rig", paramLabel = "RIG.json", description = "Rig fitted to the picture. Default: the default character's rig for the default picture; "
                    + "with --image, the biped fitted to that picture automatically (as the fit command does).")
    Path rig;

    @Option(names = "--skinning", paramLabel = "METHOD", converter = SkinningConverter.class,
            description = "binary, gaussian or contour (gaussian of the distance inside the picture's opaque area) "
                    + "(default: ${DEFAULT-VALUE}).", defaultValue = "gaussian")
    SkinningMethod skinning;

    @Option(names = "--blend", paramLabel = "MODE", converter = BlendConverter.class,
            description = "linear (blend positions) or rigid (blend the bones' rotations and translations, "
                    + "so bent joints do not collapse) (default: ${DEFAULT-VALUE}).", defaultValue = "linear")
    BlendMode blend;

    @Option(names = "--sigma", paramLabel = "PX", description = "Gaussian sigma in pixels (default: 3%% of the diagonal of the box around the character's opaque area).")
    Double sigma;

    @Option(names = "--cell", paramLabel = "PX", description = "Canvas square size in pixels (default: ${DEFAULT-VALUE}).",
            defaultValue = "" + CanvasBuilder.DEFAULT_CELL)
    double cell;

    @Option(names = "--no-trim", description = "Keep canvas squares over fully transparent parts of the picture.")
    boolean noTrim;

    BindSettings settings() {
        return new BindSettings(skinning, sigma == null ? Double.NaN : sigma, cell, !noTrim, blend);
    }

    Path imagePath() {
        return image != null ? image : Home.defaultPicture();
    }

    Path rigPath() {
        return rig != null ? rig : Home.defaultRig();
    }

    /** The files this command reads (the picture and the rig), for {@link org.posegen.io.OutputTarget}'s checks. */
    Path[] inputs() {
        return new Path[]{imagePath(), rigPath()};
    }

    /** Loads the picture and rig and binds them. @throws org.posegen.io.InputException for bad files */
    RiggedCharacter load() {
        validate();
        var picture = PictureIO.read(imagePath());
        try {
            CanvasBuilder.checkGrid(picture.getWidth(), picture.getHeight(), cell);
        } catch (IllegalArgumentException e) {
            throw new ParameterException(command.commandLine(), "--cell: " + e.getMessage());
        }
        org.posegen.skeleton.SkeletonData skeleton;
        if (rig == null && image != null) {
            skeleton = FitCommand.fitNoting(image, picture, command.commandLine().getErr()).rig();
        } else {
            skeleton = RigIO.read(rigPath());
        }
        if (skeleton.boneCount() > org.posegen.skinning.Weights.MAX_BONES) { // the rig's fault, not the picture's
            throw new org.posegen.io.InputException(rigPath(), "has " + skeleton.boneCount() + " bones; skinning binds at most "
                    + org.posegen.skinning.Weights.MAX_BONES);
        }
        if (rig != null) {
            String note = org.posegen.skeleton.BonesOffPicture.note(org.posegen.skeleton.BonesOffPicture.of(skeleton,
                    org.posegen.mesh.AlphaMask.of(picture), picture.getWidth(), picture.getHeight()), skeleton.boneCount(),
                    rigPath().toString(), imagePath().getFileName().toString());
            if (note != null) {
                command.commandLine().getErr().println("posegen: note: " + note);
            }
        }
        try (StderrProgress p = StderrProgress.start("binding " + imagePath().getFileName() + " to " + skeleton.boneCount()
                + " bones (" + skinning.id() + " skinning)", 0)) {
            return RiggedCharacter.bind(picture, skeleton, settings());
        } catch (IllegalArgumentException e) {
            throw new org.posegen.io.InputException(imagePath(), e.getMessage(), e);
        }
    }

    /** Checks the option values alone (usage errors come before any file is looked at). */
    void validate() {
        String cellProblem = BindLimits.cellProblem(cell);
        if (cellProblem != null) {
            throw new ParameterException(command.commandLine(), "--cell " + cellProblem);
        }
        String sigmaProblem = sigma == null ? null : BindLimits.sigmaProblem(sigma);
        if (sigmaProblem != null) {
            throw new ParameterException(command.commandLine(), "--sigma " + sigmaProblem);
        }
    }

    /** Parses --skinning values. */
    static final class SkinningConverter implements picocli.CommandLine.ITypeConverter<SkinningMethod> {
        @Override
        public SkinningMethod convert(String value) {
            try {
                return SkinningMethod.parse(value);
            } catch (IllegalArgumentException e) {
                throw new picocli.CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    /** Parses --blend values. */
    static final class BlendConverter implements picocli.CommandLine.ITypeConverter<BlendMode> {
        @Override
        public BlendMode convert(String value) {
            try {
                return BlendMode.parse(value);
            } catch (IllegalArgumentException e) {
                throw new picocli.CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}
