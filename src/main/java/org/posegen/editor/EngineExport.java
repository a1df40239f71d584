package org.posegen.editor;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BooleanSupplier;

import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.editor.document.Mode;
import org.posegen.export.ExportFormat;
import org.posegen.export.ExportJob;
import org.posegen.io.ClipIO;
import org.posegen.io.InputException;
import org.posegen.io.OutputTarget;
import org.posegen.io.PoseIO;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;

/**
 * File ▸ Export for Engines without Swing: the clips offered (the stored clip files of the clip
 * folders, listed not read, and the clip being edited when it has keys), and one export prepared
 * from the session and run by the command line's own code ({@link ExportFormat#write}, one set of
 * files written as a whole). Clips are read and checked, and the outputs checked, when the export
 * is prepared, on the editor's thread; {@link #run} works on a detached copy of the bound character
 * (cut into its parts when the document's body parts are on), on any thread.
 */
public final class EngineExport {
    /** The label of the clip being edited among the choices. */
    public static final String EDITED_CLIP = "Clip being edited";

    private final ExportFormat format;
    private final Path out;
    private final ExportJob job;

    /**
     * Prepares an export.
     *
     * @param clips         choices out of {@link #clipChoices} (labels to files; the edited clip's file is null);
     *                      none: the current pose only
     * @param maxInfluences bones kept per vertex
     * @param out           the main file (the others go beside it, see {@link ExportFormat#files})
     * @throws InputException for a bad clip file or an output that cannot be written (naming it)
     */
    public EngineExport(EditorSession session, ExportFormat format, Map<String, Path> clips, int maxInfluences, Path out) {
        if (out.getFileName() == null) {
            throw new IllegalArgumentException("the output must name a file, got " + out);
        }
        this.format = format;
        this.out = format.mainFile(out);
        List<Path> inputs = new ArrayList<>();
        inputs.add(session.document().picturePath());
        inputs.add(session.projectFile());
        List<Path> files = new ArrayList<>();
        List<Clip> read = new ArrayList<>();
        for (Map.Entry<String, Path> e : clips.entrySet()) {
            if (e.getValue() == null) {
                Clip edited = session.document().timeline().toClip();
                if (edited == null) {
                    throw new IllegalArgumentException("the clip being edited has no keys yet");
                }
                read.add(edited);
            } else {
                read.add(ClipIO.read(e.getValue()));
                inputs.add(e.getValue());
            }
            files.add(e.getValue());
        }
        for (Path f : format.files(this.out)) {
            OutputTarget.file(f, null, inputs.toArray(Path[]::new));
        }
        List<ResolvedClip> resolved = ClipIO.resolveAll(files, read, session.rig());
        RiggedCharacter c = session.binding().detached();
        boolean posed = session.mode() == Mode.POSE;
        if (posed) {
            session.pose().applyTo(c.skeleton());
        }
        // with the body parts on, each part (as the map in use cuts it, hand edits too) is its own slot
        PartedCharacter parts = session.parts().on() ? PartedCharacter.of(c, session.parts().mapNow()) : null;
        this.job = new ExportJob(c, posed ? "current" : null, resolved, maxInfluences, parts);
    }

    /**
     * The clips to offer, in order: the one being edited (when it has keys), then the stored clips
     * of {@code folders} by name; a name found in an earlier folder hides later ones. Folders that
     * cannot be listed offer none.
     */
    public static Map<String, Path> clipChoices(EditorSession session, List<Path> folders) {
        Map<String, Path> r = new LinkedHashMap<>();
        if (session.document().timeline().toClip() != null) {
            r.put(EDITED_CLIP, null);
        }
        for (Path folder : folders) {
            List<Path> found;
            try {
                found = PoseIO.list(folder);
            } catch (InputException e) {
                continue;
            }
            for (Path f : found) {
                r.putIfAbsent(f.getFileName().toString().replaceFirst("\\.json$", ""), f);
            }
        }
        return r;
    }

    /** The files the export writes, the main file last. */
    public List<Path> files() {
        return format.files(out);
    }

    /** True if one of them exists already. */
    public boolean wouldOverwrite() {
        return files().stream().anyMatch(Files::exists);
    }

    /** The export's clips, resolved on the rig. */
    public List<ResolvedClip> clips() {
        return job.clips();
    }

    /**
     * Writes the files as one set.
     *
     * @param cancelled polled between the files; true stops the export and keeps the old files
     *                  ({@link java.util.concurrent.CancellationException})
     * @return the files written, the main file last
     */
    public List<Path> run(BooleanSupplier cancelled) {
        return format.write(job, out, cancelled);
    }
}
