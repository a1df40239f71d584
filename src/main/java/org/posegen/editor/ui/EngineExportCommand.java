package org.posegen.editor.ui;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.posegen.editor.EngineExport;
import org.posegen.editor.RecentFolders;
import org.posegen.export.ExportFormat;
import org.posegen.export.ExportJob;
import org.posegen.io.Home;
import org.posegen.skinning.BlendMode;

/**
 * File ▸ Export for Engines: asks with the {@link EngineExportDialog} (through the prompts), prepares
 * an {@link EngineExport} (the command line's export code) and runs it behind an
 * {@link ExportProgressDialog} with Cancel; a cancel or failure keeps the old files. Runs on the
 * event thread; failures propagate to the calling {@link EditorAction}, which reports them.
 */
final class EngineExportCommand {
    private final Commands c;
    /** The last request: the next export starts from it. */
    private Prompts.EngineRequest last;

    EngineExportCommand(Commands c) {
        this.c = c;
    }

    void run() {
        Map<String, Path> choices = EngineExport.clipChoices(c.model(), Home.clipFolders());
        Prompts.EngineRequest r = c.prompts().exportForEngines(defaults(choices), List.copyOf(choices.keySet()));
        if (r == null) {
            return;
        }
        last = r;
        Map<String, Path> chosen = new LinkedHashMap<>();
        for (String label : r.clips()) {
            if (!choices.containsKey(label)) {
                throw new IllegalArgumentException("no clip named '" + label + "' is offered");
            }
            chosen.put(label, choices.get(label));
        }
        EngineExport job = new EngineExport(c.model(), r.format(), chosen, r.maxInfluences(), r.out());
        if (job.wouldOverwrite() && !c.prompts().confirm("Export for engines", names(job.files()) + " in "
                + job.files().get(0).toAbsolutePath().getParent() + " will be replaced. Go on?")) {
            return;
        }
        c.folders().used(RecentFolders.Kind.EXPORT, r.out());
        String note = c.model().settings().blend() == BlendMode.RIGID ? " (engines blend bones linearly: the weights are"
                + " exported, not the rigid blending)" : "";
        new ExportProgressDialog(c.window(), "Exporting for engines", "Writing " + names(job.files()) + "…", 0).run(
                (progress, cancelled) -> job.run(cancelled), k -> { },
                (files, cancelled) -> c.status(cancelled ? "Export cancelled: the old files are kept"
                        : "Wrote " + names(files) + " with " + job.clips().size() + " clip" + (job.clips().size() == 1 ? "" : "s")
                        + note),
                e -> c.prompts().failed("Export for engines", e));
    }

    /** The last request again, or glTF of the current pose (the edited clip checked when there is one) next to the project. */
    private Prompts.EngineRequest defaults(Map<String, Path> choices) {
        if (last != null) {
            List<String> clips = last.clips().stream().filter(choices::containsKey).toList();
            return new Prompts.EngineRequest(last.format(), clips, last.out(), last.maxInfluences());
        }
        Path out = ExportFormat.GLTF.mainFile(c.saveFolder(RecentFolders.Kind.EXPORT).resolve(c.baseName()));
        List<String> clips = choices.containsKey(EngineExport.EDITED_CLIP) ? List.of(EngineExport.EDITED_CLIP) : List.of();
        return new Prompts.EngineRequest(ExportFormat.GLTF, clips, out, ExportJob.DEFAULT_INFLUENCES);
    }

    private static String names(List<Path> files) {
        return files.stream().map(f -> f.getFileName().toString()).collect(Collectors.joining(", "));
    }
}
