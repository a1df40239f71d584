package org.posegen.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.export.ExportFormat;
import org.posegen.export.ExportJob;
import org.posegen.export.InfluenceTable;
import org.posegen.io.ClipIO;
import org.posegen.io.Home;
import org.posegen.io.OutputTarget;
import org.posegen.io.PoseIO;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.Pose;
import org.posegen.skinning.BlendMode;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/** Exports the rigged, skinned character for game engines and 3D tools. */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = {"Export the character (rig, mesh, weights, picture, and the chosen clips) for engines.",
                "gltf: OUT.gltf + OUT.bin + OUT.png; glb: OUT.glb; spine: OUT.json + OUT.atlas + OUT.png; "
                        + "dragonbones: OUT_ske.json + OUT_tex.json + OUT_tex.png."})
final class ExportCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    CharacterOptions character;

    @Mixin
    PartsOption parts;

    @Option(names = "--format", required = true, paramLabel = "FORMAT", converter = FormatConverter.class,
            description = "gltf, glb, spine or dragonbones.")
    ExportFormat format;

    @Option(names = "--pose", paramLabel = "POSE.json|NAME",
            description = "The pose exported when no clip is given (default: the rest pose).")
    String pose;

    @Option(names = "--clip", paramLabel = "CLIP.json|NAME",
            description = "A clip to export as an animation (repeatable); a NAME is looked up in poses/clips. "
                    + "Without --clip the rig and the current pose are exported.")
    List<String> clips = new ArrayList<>();

    @Option(names = "--max-influences", paramLabel = "N", defaultValue = "" + ExportJob.DEFAULT_INFLUENCES,
            description = "Bones per vertex kept (the largest weights, renormalised), 1 to " + InfluenceTable.MAX_SLOTS
                    + " (default: ${DEFAULT-VALUE}; glTF engines read 4 per set).")
    int maxInfluences;

    @Option(names = "--out", required = true, paramLabel = "OUT", description = "The main output file; the others go beside it.")
    Path out;

    @Override
    public Integer call() {
        if (out.getFileName() == null || out.getFileName().toString().isBlank()) {
            throw new ParameterException(spec.commandLine(), "--out must name a file, got " + out);
        }
        String misnamed = format.misnamed(out);
        if (misnamed != null) {
            throw new ParameterException(spec.commandLine(), "--out " + misnamed);
        }
        if (maxInfluences < 1 || maxInfluences > InfluenceTable.MAX_SLOTS) {
            throw new ParameterException(spec.commandLine(), "--max-influences must be 1 to " + InfluenceTable.MAX_SLOTS
                    + ", got " + maxInfluences);
        }
        if (pose != null && !clips.isEmpty()) {
            throw new ParameterException(spec.commandLine(), "give --pose or --clip, not both (a clip poses every frame)");
        }
        character.validate();
        List<Path> inputs = new ArrayList<>(List.of(character.inputs()));
        Path poseFile = pose == null ? null : PoseIO.locate(pose, Home.poseFolders());
        inputs.add(poseFile);
        List<Path> clipFiles = new ArrayList<>();
        for (String name : clips) {
            clipFiles.add(ClipIO.locate(name));
        }
        inputs.addAll(clipFiles);
        for (Path f : clipFiles) {
            inputs.addAll(ClipIO.poseFiles(f, Home.poseFolders())); // the stored poses its keys read
        }
        for (Path f : format.files(out)) {
            OutputTarget.file(f, null, inputs.toArray(Path[]::new));
        }
        List<Clip> read = new ArrayList<>();
        for (Path f : clipFiles) {
            read.add(ClipIO.read(f));
        }
        Pose p = poseFile == null ? null : PoseIO.read(poseFile);
        RiggedCharacter c = character.load();
        if (p != null) {
            RenderCommand.applyPose(c, p, pose);
        }
        List<ResolvedClip> resolved = ClipIO.resolveAll(clipFiles, read, c.rig());
        if (c.settings().blend() == BlendMode.RIGID) {
            System.err.println("posegen: note: engines blend bones linearly; the export keeps the weights, not --blend rigid");
        }
        ExportJob job = new ExportJob(c, p == null ? null : p.name(), resolved, maxInfluences, parts.apply(c));
        List<Path> files = format.write(job, out);
        for (Path f : files) {
            System.out.println("wrote " + f);
        }
        return 0;
    }

    /** Parses --format values. */
    static final class FormatConverter implements picocli.CommandLine.ITypeConverter<ExportFormat> {
        @Override
        public ExportFormat convert(String value) {
            try {
                return ExportFormat.parse(value);
            } catch (IllegalArgumentException e) {
                throw new picocli.CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}
