package org.posegen.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.frames.FrameRenderer;
import org.posegen.frames.FrameSource;
import org.posegen.frames.FrameView;
import org.posegen.frames.FrameWriters;
import org.posegen.frames.Progress;
import org.posegen.frames.SpriteSheet;
import org.posegen.io.ClipIO;
import org.posegen.io.Home;
import org.posegen.io.InputException;
import org.posegen.io.OutputTarget;
import org.posegen.io.PoseIO;
import org.posegen.parts.PartedCharacter;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** Renders an animation: a clip, or the in-between frames from one pose to another. */
@Command(name = "animate", mixinStandardHelpOptions = true,
        description = {"Render an animation: a clip (--clip), or an even in-between from one pose to another "
                + "(--from/--to/--frames: frame 1 the start pose, frame N the target).",
                "OUT decides what is written: a folder gets PREFIX_0001.png ...; OUT.gif one animated GIF (transparent, "
                        + "looping forever when the clip loops, else once); OUT.png with --sheet a sprite sheet and "
                        + "beside it OUT.json, a TexturePacker JSON-hash atlas (Phaser, PixiJS)."})
final class AnimateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    CharacterOptions character;

    @Mixin
    OutputOptions output;

    @Mixin
    BoundsOptions bounds;

    @Mixin
    PartsOption parts;

    @Option(names = "--clip", paramLabel = "CLIP.json|NAME", description = "Clip file, or the name of a stored clip in poses/clips.")
    String clip;

    @Option(names = "--from", paramLabel = "POSE", description = "Start pose (file or stored name; default: the rest pose).")
    String from;

    @Option(names = "--to", paramLabel = "POSE", description = "Target pose (file or stored name), without --clip.")
    String to;

    @Option(names = "--frames", paramLabel = "N", description = "Number of frames (at least 2), with --to.")
    Integer frames;

    @Option(names = "--fps", paramLabel = "FPS", description = "Frame rate of the --to form's GIF or atlas (default: 24).")
    Double fps;

    @Option(names = "--out", required = true, paramLabel = "DIR|OUT.gif|OUT.png",
            description = "Output folder (created if missing), .gif file, or .png sprite sheet with --sheet.")
    Path out;

    @Option(names = "--sheet", description = "Write OUT.png as a sprite sheet with its atlas OUT.json.")
    boolean sheet;

    @Option(names = "--columns", paramLabel = "N", description = "Sprite sheet columns (default: a near-square grid).")
    Integer columns;

    @Option(names = "--prefix", paramLabel = "NAME",
            description = "Frame file and atlas frame name prefix (default: the clip's name, or 'frame').")
    String prefix;

    @Option(names = "--partial", description = "A pose or clip naming bones the rig lacks applies to the bones it has (else refused).")
    boolean partial;

    private enum Kind { FOLDER, GIF, SHEET, PNG_WITHOUT_SHEET }

    @Override
    public Integer call() {
        output.validate(spec);
        bounds.parse(spec);
        Kind kind = kind();
        Clip c = null;
        Path clipFile = null;
        if (clip != null) {
            if (from != null || to != null || frames != null || fps != null) {
                throw new ParameterException(spec.commandLine(), "--clip takes its poses, frames and rate from the clip: "
                        + "leave out --from, --to, --frames and --fps");
            }
            clipFile = ClipIO.locate(clip);
        } else {
            if (to == null || frames == null) {
                throw new ParameterException(spec.commandLine(), "give --clip CLIP, or --to POSE with --frames N");
            }
            if (frames < 2 || frames > 100000) {
                throw new ParameterException(spec.commandLine(), "--frames must be between 2 and 100000, got " + frames);
            }
            if (fps != null && !(fps >= Clip.MIN_FPS && fps <= Clip.MAX_FPS)) {
                throw new ParameterException(spec.commandLine(), "--fps must be more than 0 and at most 240 (at least "
                        + Clip.MIN_FPS + "), got " + fps);
            }
        }
        character.validate();
        Path fromFile = from == null ? null : PoseIO.locate(from, Home.poseFolders());
        Path toFile = to == null ? null : PoseIO.locate(to, Home.poseFolders());
        Path[] inputs = OutputTarget.inputs(character.imagePath(), character.rigPath(), clipFile, fromFile, toFile);
        if (clipFile != null) {
            c = ClipIO.read(clipFile);
            List<Path> all = new java.util.ArrayList<>(List.of(inputs));
            all.addAll(ClipIO.poseFiles(clipFile, Home.poseFolders())); // the stored poses its keys read
            inputs = all.toArray(Path[]::new);
        } else {
            PoseIO.read(toFile); // a malformed pose is reported before the character is bound
            if (fromFile != null) {
                PoseIO.read(fromFile);
            }
        }
        String name = prefix != null ? prefix : c != null ? fileSafe(c.name()) : "frame";
        if (name.isBlank() || name.contains("/") || name.contains("\\")) {
            throw new ParameterException(spec.commandLine(), "--prefix must be a plain file name part, got '" + name + "'");
        }
        switch (kind) { // the one output check, before any work
            case PNG_WITHOUT_SHEET -> {
                OutputTarget.notAnInput(out, inputs);
                throw new ParameterException(spec.commandLine(), "--out " + out + " is a .png file: add --sheet for a "
                        + "sprite sheet, or give a folder for single frames");
            }
            case FOLDER -> OutputTarget.frames(out, name, "png", inputs);
            case GIF -> OutputTarget.file(out, ".gif", inputs);
            case SHEET -> {
                OutputTarget.file(out, ".png", inputs);
                OutputTarget.file(SpriteSheet.atlasPath(out), ".json", inputs);
            }
            default -> throw new IllegalStateException();
        }
        RiggedCharacter ch = character.load();
        FrameSource source;
        if (c != null) {
            ResolvedClip rc = ClipIO.resolve(clipFile, c, ch.rig(), partial);
            if (!rc.missingBones().isEmpty()) {
                PoseArgs.notice(spec.commandLine().getErr(), clipFile.toString(), rc.missingBones());
            }
            source = FrameSource.of(rc);
        } else {
            if (from != null) {
                PoseArgs.apply(PoseArgs.forRig(from, ch.rig(), partial, spec.commandLine().getErr()), ch.skeleton(), from);
            }
            Pose target = PoseArgs.forRig(to, ch.rig(), partial, spec.commandLine().getErr());
            source = FrameSource.tween(ch.skeleton(), absoluteTarget(ch, target, to), frames, fps == null ? 24 : fps);
        }
        PartedCharacter pc = parts.apply(ch);
        FrameView view = bounds.view(spec, ch, pc, source);
        output.checkOutputSize(spec, (int) view.width(), (int) view.height());
        int n = source.frameCount();
        float[] segments = new float[4 * ch.rig().boneCount()];
        Progress progress = Progress.line(spec.commandLine().getErr(), out.getFileName().toString(), 30);
        try (OffscreenRenderer r = Rendering.open()) {
            FrameRenderer fr = new FrameRenderer(r, ch, pc, source, view, output.scale, () -> output.style(ch, segments));
            int[] size = fr.outputSize();
            switch (kind) {
                case FOLDER -> {
                    FrameWriters.pngFolder(fr, out, name, progress);
                    System.out.println("wrote " + n + " frames of " + size[0] + "x" + size[1] + " to " + out);
                }
                case GIF -> {
                    FrameWriters.gif(fr, out, progress);
                    System.out.println("wrote " + out + " (" + n + " frames of " + size[0] + "x" + size[1]
                            + (source.loop() ? ", looping" : ", once") + ")");
                }
                case SHEET -> {
                    SpriteSheet s;
                    try {
                        s = FrameWriters.spriteSheet(fr, out, name, columns == null ? 0 : columns, progress);
                    } catch (IllegalArgumentException e) {
                        throw new InputException(out, e.getMessage(), e);
                    }
                    System.out.println("wrote " + out + " (" + s.width() + "x" + s.height() + ", " + n + " frames of "
                            + size[0] + "x" + size[1] + ") and " + SpriteSheet.atlasPath(out));
                }
                default -> throw new IllegalStateException();
            }
        }
        return 0;
    }

    /** What OUT is, by its extension and --sheet. */
    private Kind kind() {
        String f = out.getFileName() == null ? "" : out.getFileName().toString().toLowerCase(Locale.ROOT);
        if (columns != null && (columns < 1 || columns > 10000)) {
            throw new ParameterException(spec.commandLine(), "--columns must be 1 to 10000, got " + columns);
        }
        if (sheet) {
            if (!f.endsWith(".png")) {
                throw new ParameterException(spec.commandLine(), "--sheet writes a .png sprite sheet; --out must end in .png, got " + out);
            }
            return Kind.SHEET;
        }
        if (columns != null) {
            throw new ParameterException(spec.commandLine(), "--columns is for --sheet");
        }
        if (f.endsWith(".gif")) {
            return Kind.GIF;
        }
        if (f.endsWith(".png")) {
            return Kind.PNG_WITHOUT_SHEET; // refused once the inputs are known (writing over one is said first)
        }
        return Kind.FOLDER;
    }

    /** The target's angles where it turns bones, NaN where they ride along (IK targets solved from the start pose). */
    private static double[] absoluteTarget(RiggedCharacter ch, Pose target, String nameOrPath) {
        double[] t = target.resolve(ch.rig());
        if (target.targets().isEmpty()) {
            return t;
        }
        org.posegen.skeleton.Skeleton probe = new org.posegen.skeleton.Skeleton(ch.rig());
        probe.set(ch.skeleton());
        PoseArgs.apply(target, probe, nameOrPath);
        return probe.angles(); // IK turns whole chains: every bone's solved angle
    }

    private static String fileSafe(String s) {
        String r = s.replaceAll("[^A-Za-z0-9._-]", "_");
        return r.isBlank() ? "frame" : r;
    }
}
