package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.nio.file.Path;

import org.posegen.editor.document.Mode;
import org.posegen.frames.FrameView;
import org.posegen.io.AtomicFiles;
import org.posegen.mesh.CanvasMesh;
import org.posegen.render.OffscreenRenderer;
import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;

/**
 * Exporting the posed character as a PNG at the picture's resolution (times a scale) on a
 * transparent background, bounded by the picture or fit around the character; animations are
 * {@link AnimationExport}s.
 */
public final class Exports {
    private Exports() {
    }

    /** The style for an export: transparent background, bones and wireframe only if asked. */
    public static RenderStyle style(ExportOptions o, float[] segments) {
        return new RenderStyle().showBones(o.bones()).showWireframe(o.wireframe()).boneSegments(segments).background(0);
    }

    /**
     * Renders what the model shows now (the pose in pose mode, the playhead's pose while the timeline
     * shows it, the rest pose in fit mode), binding first if needed, over the whole picture. Call on
     * the model's thread.
     */
    public static BufferedImage renderCurrent(EditorSession model, OffscreenRenderer renderer, ExportOptions o) {
        return renderCurrent(model, renderer, o, FrameView.Bounds.PICTURE);
    }

    /**
     * {@link #renderCurrent(EditorSession, OffscreenRenderer, ExportOptions)} bounded by the picture, or
     * fit around the character with {@link FrameView#DEFAULT_PADDING} pixels to spare.
     */
    public static BufferedImage renderCurrent(EditorSession model, OffscreenRenderer renderer, ExportOptions o,
                                              FrameView.Bounds bounds) {
        if (model.mode() == Mode.POSE) {
            model.bindNow();
        }
        float[] segments = model.display().segments().clone();
        CanvasMesh mesh = model.mesh();
        FrameView v = view(model, bounds);
        renderer.setTriangleOrder(model.binding().triangleOrder());
        return renderer.render(mesh, model.positions(), model.picture(), style(o, segments), o.scale(),
                v.x(), v.y(), v.width(), v.height(), null);
    }

    /** The part of picture space a PNG of what the model shows covers, for the chosen bounds. */
    public static FrameView view(EditorSession model, FrameView.Bounds bounds) {
        return view(model, bounds, FrameView.DEFAULT_PADDING);
    }

    /** Whether the character as shown reaches past the picture's edge (only a fit PNG shows it whole). */
    public static boolean leavesPicture(EditorSession model) {
        FrameView picture = new FrameView(0, 0, model.picture().getWidth(), model.picture().getHeight());
        return !picture.contains(view(model, FrameView.Bounds.FIT, 0));
    }

    private static FrameView view(EditorSession model, FrameView.Bounds bounds, int padding) {
        RiggedCharacter c = model.character();
        if (bounds == FrameView.Bounds.PICTURE || c == null || model.mode() != Mode.POSE) {
            return new FrameView(0, 0, model.picture().getWidth(), model.picture().getHeight());
        }
        return FrameView.fitCurrent(c, padding); // the character as drawn: its positions are the view's
    }

    /** Renders and writes a PNG atomically. */
    public static void writePng(EditorSession model, OffscreenRenderer renderer, ExportOptions o, Path file) {
        AtomicFiles.writePng(file, renderCurrent(model, renderer, o));
    }
}
