package org.posegen.editor;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;
import java.util.function.IntConsumer;

import org.posegen.animation.Clip;
import org.posegen.animation.ResolvedClip;
import org.posegen.frames.FrameRenderer;
import org.posegen.frames.FrameSource;
import org.posegen.frames.FrameView;
import org.posegen.frames.FrameWriters;
import org.posegen.frames.Progress;
import org.posegen.frames.SpriteSheet;
import org.posegen.io.OutputTarget;
import org.posegen.render.OffscreenRenderer;
import org.posegen.render.RenderStyle;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.LocalPose;
import org.posegen.skeleton.Skeleton;

/**
 * An animation export from the editor, through the command line's writers ({@link FrameWriters}):
 * the clip on the timeline, or an even in-between from one pose to another (frame 1 the start, the
 * last the target), as numbered PNG frames in a folder, one animated GIF or a sprite sheet with its
 * atlas; bounded by the picture or fit around the character over all frames. Prepared on the
 * model's thread; {@link #run} on any thread (it owns a detached copy of the character). A cancelled
 * or failing export leaves what was there before: no partial frames, no half-written file.
 */
public final class AnimationExport {
    /** What is written. */
    public enum Format { FRAMES, GIF, SHEET }

    /**
     * How the export is written.
     *
     * @param out     the folder for {@link Format#FRAMES}, else the .gif or .png file
     * @param prefix  frame file and atlas frame name prefix, a plain name
     * @param padding picture pixels around the character with {@link FrameView.Bounds#FIT}
     */
    public record Settings(Format format, Path out, String prefix, FrameView.Bounds bounds, int padding, ExportOptions options) {
        public Settings {
            if (prefix == null || prefix.isBlank() || prefix.contains("/") || prefix.contains("\\")) {
                throw new IllegalArgumentException("the file prefix must be a plain file name part, got '" + prefix + "'");
            }
            prefix = prefix.strip();
            if (padding < 0 || padding > FrameView.MAX_PADDING) {
                throw new IllegalArgumentException("padding must be 0 to " + FrameView.MAX_PADDING + " pixels, got " + padding);
            }
        }
    }

    /** Most frames sampled to tell whether an animation leaves the picture. */
    static final int PROBE_FRAMES = 240;

    private final RiggedCharacter character;
    private final FrameSource source;
    private final Settings settings;
    private final Path[] inputs;

    private AnimationExport(RiggedCharacter character, FrameSource source, Settings settings, EditorSession model) {
        this.character = character;
        this.source = source;
        this.settings = settings;
        this.inputs = new Path[]{model.document().picturePath(), model.projectFile()}; // never written over
    }

    /**
     * The clip on the session's timeline.
     *
     * @throws IllegalStateException when the clip has no keys
     */
    public static AnimationExport clip(EditorSession model, Settings s) {
        Clip c = model.document().timeline().toClip();
        if (c == null) {
            throw new IllegalStateException("the clip has no keys yet: add keys on the timeline (K) to export it");
        }
        RiggedCharacter ch = model.binding().detached();
        return new AnimationExport(ch, FrameSource.of(ResolvedClip.of(c, ch.rig(), true)), s, model);
    }

    /** An even in-between of {@code frames} frames at {@code fps} from one pose (local rotations) to another. */
    public static AnimationExport tween(EditorSession model, LocalPose start, LocalPose target, int frames, double fps, Settings s) {
        if (frames < 2 || frames > 10000) {
            throw new IllegalArgumentException("the number of frames must be from 2 to 10000, got " + frames);
        }
        RiggedCharacter ch = model.binding().detached();
        start.applyTo(ch.skeleton());
        Skeleton probe = new Skeleton(ch.rig());
        target.applyTo(probe);
        return new AnimationExport(ch, FrameSource.tween(ch.skeleton(), probe.angles(), frames, fps), s, model);
    }

    public int frames() {
        return source.frameCount();
    }

    public Settings settings() {
        return settings;
    }

    /** True if the export would replace files: frames of this prefix, or the GIF, sheet or atlas. */
    public boolean wouldOverwrite() {
        Path out = settings.out();
        return switch (settings.format()) {
            case FRAMES -> {
                for (int k = 1; k <= frames(); k++) {
                    if (Files.exists(out.resolve(FrameWriters.frameName(settings.prefix(), k, frames()) + ".png"))) {
                        yield true;
                    }
                }
                yield false;
            }
            case GIF -> Files.exists(out);
            case SHEET -> Files.exists(out) || Files.exists(SpriteSheet.atlasPath(out));
        };
    }

    /**
     * Whether the character, in some frame of the animation, reaches past the picture's edge (then
     * only {@link FrameView.Bounds#FIT} shows it whole). Poses the detached character; samples at
     * most {@value #PROBE_FRAMES} frames of a long animation.
     */
    public boolean leavesPicture() {
        int n = source.frameCount();
        int m = Math.min(n, PROBE_FRAMES);
        FrameSource sampled = new FrameSource() {
            public int frameCount() {
                return m;
            }

            public double fps() {
                return source.fps();
            }

            public boolean loop() {
                return source.loop();
            }

            public void pose(int i, Skeleton skeleton) {
                source.pose(m == n ? i : (int) ((long) i * (n - 1) / Math.max(1, m - 1)), skeleton);
            }
        };
        return !FrameView.picture(character).contains(FrameView.fit(character, sampled, 0));
    }

    /**
     * Writes the animation.
     *
     * @param progress  told the number of frames rendered after each one
     * @param cancelled polled after each frame; true stops the export, leaving nothing of it
     * @return the number of frames written, or rendered before it was cancelled
     */
    public int run(OffscreenRenderer renderer, IntConsumer progress, BooleanSupplier cancelled) {
        FrameView view = FrameView.of(settings.bounds(), character, null, source, settings.padding());
        float[] segments = new float[4 * character.rig().boneCount()];
        RenderStyle style = Exports.style(settings.options(), segments);
        FrameRenderer r = new FrameRenderer(renderer, character, source, view, settings.options().scale(), () -> {
            character.skeleton().writeSegments(segments);
            return style;
        });
        int[] done = {0};
        Progress p = (k, total) -> {
            done[0] = k;
            progress.accept(k);
            if (cancelled.getAsBoolean()) {
                throw new CancellationException("export cancelled after " + k + " of " + total + " frames");
            }
        };
        try {
            switch (settings.format()) {
                case FRAMES -> FrameWriters.pngFolder(r, OutputTarget.frames(settings.out(), settings.prefix(), "png", inputs),
                        settings.prefix(), p);
                case GIF -> FrameWriters.gif(r, OutputTarget.file(settings.out(), ".gif", inputs), p);
                case SHEET -> FrameWriters.spriteSheet(r, OutputTarget.file(settings.out(), ".png", inputs), settings.prefix(), 0, p);
                default -> throw new IllegalStateException();
            }
        } catch (CancellationException e) {
            return done[0]; // the writers left nothing of this run
        }
        return frames();
    }
}
