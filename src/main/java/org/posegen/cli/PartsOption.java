package org.posegen.cli;

import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;
import picocli.CommandLine.Option;

/** The --parts option: cut the picture into body parts (auto) or keep it one piece (none). */
public final class PartsOption {
    @Option(names = "--parts", paramLabel = "auto|none", converter = ModeConverter.class, defaultValue = "none",
            description = "auto: cut the picture into body parts along the rig, each skinned by its own bones, and fill "
                    + "what a moved part uncovers; none: one mesh as before (default: ${DEFAULT-VALUE}).")
    Mode mode;

    /** The values of --parts. */
    enum Mode { AUTO, NONE }

    /** True for --parts auto. */
    boolean auto() {
        return mode == Mode.AUTO;
    }

    /** The parted character when --parts auto, else null; a progress line on stderr when cutting takes a while. */
    PartedCharacter apply(RiggedCharacter c) {
        if (!auto()) {
            return null;
        }
        int n = org.posegen.parts.PartGroups.of(c.rig()).partCount();
        try (StderrProgress p = StderrProgress.start("cutting " + c.picture().getWidth() + "x" + c.picture().getHeight()
                + " picture into " + Counted.of(n, "body part"), 0)) {
            return PartedCharacter.of(c);
        }
    }

    /** Parses auto|none. */
    static final class ModeConverter implements picocli.CommandLine.ITypeConverter<Mode> {
        @Override
        public Mode convert(String value) {
            return switch (value.toLowerCase(java.util.Locale.ROOT)) {
                case "auto" -> Mode.AUTO;
                case "none" -> Mode.NONE;
                default -> throw new picocli.CommandLine.TypeConversionException(
                        "expected auto or none, got '" + value + "'");
            };
        }
    }
}
