package org.posegen.editor;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.editor.document.Mode;
import org.posegen.render.OffscreenRenderer;
import org.posegen.skeleton.LocalPose;
import org.posegen.testutil.GlTestSupport;

/** A cancelled animation export leaves the folder as it was: no partial frames (issue 11, item 16). */
class CancelledExportTest {
    @TempDir
    Path dir;

    private static List<String> names(Path d) throws Exception {
        try (Stream<Path> s = Files.list(d)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void aCancelledExportRemovesItsPartialFrames() throws Exception {
        GlTestSupport.assumeGl();
        ModelThread thread = new ModelThread();
        EditorSession session = TestDocuments.model(thread, dir, Mode.POSE);
        Path out = Files.createDirectory(dir.resolve("frames"));
        Files.writeString(out.resolve("walk_0001.png"), "previous run");
        LocalPose rest = LocalPose.rest(session.rig());
        double[] turned = new double[session.rig().boneCount()];
        turned[1] = 0.8;
        LocalPose raised = LocalPose.of(turned);
        AnimationExport job = AnimationExport.tween(session, rest, raised, 12, 24, new AnimationExport.Settings(
                AnimationExport.Format.FRAMES, out, "walk", org.posegen.frames.FrameView.Bounds.PICTURE, 8, ExportOptions.plain()));
        int[] seen = {0};
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            int written = job.run(r, k -> seen[0] = k, () -> seen[0] >= 5);
            assertEquals(5, written);
            assertEquals(List.of("walk_0001.png"), names(out), "only the previous run is left");
            assertEquals("previous run", Files.readString(out.resolve("walk_0001.png")));
            assertEquals(12, job.run(r, k -> { }, () -> false));
        }
        assertEquals(12, names(out).size());
        assertTrue(names(out).stream().allMatch(n -> n.matches("walk_00\\d\\d\\.png")));
    }
}
