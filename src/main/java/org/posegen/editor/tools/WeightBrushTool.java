package org.posegen.editor.tools;

import java.util.Locale;

import org.posegen.editor.EditorSession;
import org.posegen.picking.Camera;
import org.posegen.picking.Picker;
import org.posegen.skinning.WeightBrush;

/**
 * Paint weights: dragging over the picture paints the selected bone's weights with a round brush
 * (Shift erases, Ctrl smooths), on the picture as shown, posed or at rest. One stroke is one
 * undoable edit. With no bone selected, a press on a bone selects it first.
 */
public final class WeightBrushTool extends Tool {
    /** The brush's settings, shared with the panel that edits them. */
    public static final class Settings {
        private WeightBrush.Mode mode = WeightBrush.Mode.ADD;
        private double radiusPx = 28;
        private double strength = 0.35;

        public WeightBrush.Mode mode() {
            return mode;
        }

        public void setMode(WeightBrush.Mode m) {
            mode = m;
        }

        /** Brush radius in screen pixels. */
        public double radiusPx() {
            return radiusPx;
        }

        public void setRadiusPx(double r) {
            if (!(r > 0) || Double.isInfinite(r)) {
                throw new IllegalArgumentException("brush radius must be positive, got " + r);
            }
            radiusPx = r;
        }

        /** 0..1: how much one dab moves a weight at the brush's centre. */
        public double strength() {
            return strength;
        }

        public void setStrength(double s) {
            if (!(s >= 0 && s <= 1)) {
                throw new IllegalArgumentException("brush strength must be in [0, 1], got " + s);
            }
            strength = s;
        }
    }

    private final Settings settings = new Settings();
    private boolean painting;
    private double lastX, lastY;

    public Settings settings() {
        return settings;
    }

    @Override
    public String id() {
        return "paint-weights";
    }

    @Override
    public String label() {
        return "Paint weights";
    }

    @Override
    public String hint(ToolContext c) {
        EditorSession m = c.model();
        if (!m.isBound()) {
            if (m.binding().failure() != null) {
                return "Paint weights: binding failed (" + m.binding().failure() + "); try another skinning method or sigma";
            }
            return "Paint weights: binding the picture to the skeleton… paint when it is done";
        }
        String bone = m.selectedBone() < 0 ? "the bone you press on" : m.rig().bone(m.selectedBone()).name();
        return String.format(Locale.ROOT, "Paint weights of %s: drag over the picture (Shift erases, Ctrl smooths); brush %.0f px, strength %.0f %%",
                bone, settings.radiusPx, settings.strength * 100);
    }

    @Override
    public double brushRadiusPx() {
        return settings.radiusPx;
    }

    @Override
    public CursorKind hoverCursor(ToolContext c, Pointer p) {
        return CursorKind.ROTATE;
    }

    @Override
    public CursorKind dragCursor() {
        return CursorKind.ROTATE;
    }

    @Override
    public void pressed(ToolContext c, Pointer p) {
        EditorSession m = c.model();
        painting = false;
        if (!m.isBound()) {
            return;
        }
        int bone = m.selectedBone();
        if (bone < 0) {
            Picker.Hit h = c.pick(p.x(), p.y());
            if (h.kind == Picker.Kind.BONE) {
                m.selectBone(h.index);
            }
            return; // this press only chose the bone
        }
        WeightBrush.Mode mode = p.shift() ? WeightBrush.Mode.SUBTRACT : p.control() ? WeightBrush.Mode.SMOOTH : settings.mode;
        m.gestures().beginPaint(bone, mode);
        painting = true;
        dab(c, p);
    }

    @Override
    public void dragged(ToolContext c, Pointer p) {
        if (!painting) {
            return;
        }
        double step = Math.max(2, settings.radiusPx / 4); // dabs a quarter radius apart
        if (Math.hypot(p.x() - lastX, p.y() - lastY) >= step) {
            dab(c, p);
        }
    }

    @Override
    public void released(ToolContext c, Pointer p) {
        if (painting) {
            painting = false;
            c.model().gestures().endPaint();
        }
    }

    @Override
    public void cancel(ToolContext c) {
        if (painting) {
            painting = false;
            c.model().gestures().cancelPaint();
        }
    }

    private void dab(ToolContext c, Pointer p) {
        Camera cam = c.camera();
        lastX = p.x();
        lastY = p.y();
        c.model().gestures().paintDab(cam.toPictureX(p.x()), cam.toPictureY(p.y()), settings.radiusPx / cam.scale(), settings.strength);
    }
}
