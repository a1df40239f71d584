package org.posegen.editor.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Component;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;

import javax.swing.Icon;
import javax.swing.UIManager;

/** The toolbar icons, drawn as vectors so they stay sharp at any scale and follow the theme's colours. */
final class Icons {
    /** Which picture an icon shows. */
    enum Kind { BRUSH, PARTS, PART_BRUSH, CUT, HEATMAP, CAMERA, BONES, WIREFRAME, IMPORT, SKINNING, EXPORT_PNG, EXPORT_ANIMATION, ROTATE_CCW, ROTATE_CW, MOVE, UNDO, REDO, POSE, REST, OPEN, SAVE, IK, ONION }

    static final int SIZE = 20;
    private static final Color ACCENT = new Color(0x4C8DFF);
    private static final Color WARM = new Color(0xFFB23F);

    private Icons() {
    }

    static Icon of(Kind kind) {
        return new VectorIcon(kind, SIZE);
    }

    /** An icon drawn at {@code size} pixels (the drawings are made for 20). */
    static Icon of(Kind kind, int size) {
        return new VectorIcon(kind, size);
    }

    private record VectorIcon(Kind kind, int size) implements Icon {
        @Override
        public int getIconWidth() {
            return size;
        }

        @Override
        public int getIconHeight() {
            return size;
        }

        @Override
        public void paintIcon(Component c, Graphics g0, int x, int y) {
            Graphics2D g = (Graphics2D) g0.create();
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.translate(x, y);
            g.scale(size / (double) SIZE, size / (double) SIZE);
            Color fg = c != null && !c.isEnabled() ? UIManager.getColor("Label.disabledForeground") : UIManager.getColor("Label.foreground");
            g.setColor(fg == null ? Color.DARK_GRAY : fg);
            g.setStroke(new BasicStroke(1.6f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            paint(g, fg == null ? Color.DARK_GRAY : fg, c == null || c.isEnabled());
            g.dispose();
        }

        private void paint(Graphics2D g, Color fg, boolean enabled) {
            Color accent = enabled ? ACCENT : fg;
            Color warm = enabled ? WARM : fg;
            switch (kind) {
                case BRUSH -> {
                    g.setColor(warm);
                    g.fill(new Ellipse2D.Double(2.5, 12.5, 6, 5));
                    g.setColor(fg);
                    g.draw(new Line2D.Double(7, 13, 16.5, 3.5));
                    g.draw(new Line2D.Double(9, 15, 17.5, 5.5));
                }
                case ONION -> { // three outlines, the front one solid
                    g.setColor(fg);
                    g.draw(new Ellipse2D.Double(2, 5, 8, 11));
                    g.draw(new Ellipse2D.Double(6, 4.5, 8, 11.5));
                    g.setColor(accent);
                    g.fill(new Ellipse2D.Double(10, 4, 8, 12));
                }
                case IK -> { // a bent limb reaching for a target
                    g.setColor(accent);
                    g.draw(new Line2D.Double(3, 17, 7.5, 8));
                    g.draw(new Line2D.Double(7.5, 8, 14, 5.5));
                    g.fill(new Ellipse2D.Double(6, 6.5, 3, 3));
                    g.setColor(warm);
                    g.draw(new Ellipse2D.Double(12, 3.5, 5, 5));
                    g.draw(new Line2D.Double(14.5, 1, 14.5, 2.5));
                    g.draw(new Line2D.Double(18, 6, 19.5, 6));
                }
                case PARTS, PART_BRUSH -> { // a figure in part colours (with a brush for the part brush)
                    boolean brush = kind == Kind.PART_BRUSH;
                    g.setColor(enabled ? new Color(0xE6194B) : fg);
                    g.fill(new Ellipse2D.Double(brush ? 3 : 7, 1.5, 5, 5));
                    g.setColor(enabled ? new Color(0x3CB44B) : fg);
                    g.fill(new Rectangle2D.Double(brush ? 3 : 7, 7.5, 5, 6));
                    g.setColor(enabled ? new Color(0x4363D8) : fg);
                    g.fill(new Rectangle2D.Double(brush ? 0.5 : 4.5, 7.5, 2, 6));
                    g.fill(new Rectangle2D.Double(brush ? 8.5 : 12.5, 7.5, 2, 6));
                    g.setColor(enabled ? new Color(0xF58231) : fg);
                    g.fill(new Rectangle2D.Double(brush ? 3 : 7, 14, 2, 4.5));
                    g.fill(new Rectangle2D.Double(brush ? 6 : 10, 14, 2, 4.5));
                    if (brush) {
                        g.setColor(fg);
                        g.draw(new Line2D.Double(11.5, 17, 18, 6));
                        g.setColor(warm);
                        g.fill(new Ellipse2D.Double(9.5, 15, 4, 4));
                    }
                }
                case CUT -> { // a blade over a dashed cut line
                    g.setColor(warm);
                    for (int i = 0; i < 4; i++) {
                        g.draw(new Line2D.Double(2 + i * 4.5, 17, 4.5 + i * 4.5, 17));
                    }
                    g.setColor(fg);
                    Path2D blade = new Path2D.Double();
                    blade.moveTo(4, 13);
                    blade.lineTo(15, 2.5);
                    blade.lineTo(17, 4.5);
                    blade.lineTo(7, 14);
                    blade.closePath();
                    g.draw(blade);
                }
                case HEATMAP -> {
                    Color[] ramp = {new Color(0x3B4CC0), new Color(0x66C2A5), new Color(0xF1C232), new Color(0xD7301F)};
                    for (int i = 0; i < 4; i++) {
                        g.setColor(enabled ? ramp[i] : fg);
                        g.fill(new Rectangle2D.Double(3 + i * 3.5, 4, 3.5, 12));
                    }
                    g.setColor(fg);
                    g.draw(new Rectangle2D.Double(3, 4, 14, 12));
                }
                case CAMERA -> { // four-way pan arrows
                    g.draw(new Line2D.Double(10, 2.5, 10, 17.5));
                    g.draw(new Line2D.Double(2.5, 10, 17.5, 10));
                    arrowHead(g, 10, 2.5, 0, -1);
                    arrowHead(g, 10, 17.5, 0, 1);
                    arrowHead(g, 2.5, 10, -1, 0);
                    arrowHead(g, 17.5, 10, 1, 0);
                }
                case BONES -> {
                    g.setColor(accent);
                    kite(g, 3, 17, 17, 3, true);
                }
                case WIREFRAME -> {
                    g.draw(new Rectangle2D.Double(3, 3, 14, 14));
                    g.draw(new Line2D.Double(10, 3, 10, 17));
                    g.draw(new Line2D.Double(3, 10, 17, 10));
                    g.draw(new Line2D.Double(3, 3, 17, 17));
                    g.draw(new Line2D.Double(10, 3, 17, 10));
                    g.draw(new Line2D.Double(3, 10, 10, 17));
                }
                case IMPORT, OPEN -> {
                    g.draw(new RoundRectangle2D.Double(2.5, 5, 15, 12, 3, 3));
                    g.setColor(accent);
                    Path2D m = new Path2D.Double();
                    m.moveTo(4.5, 15);
                    m.lineTo(8.5, 10);
                    m.lineTo(11, 13);
                    m.lineTo(13, 11);
                    m.lineTo(15.5, 15);
                    g.draw(m);
                    g.fill(new Ellipse2D.Double(12, 6.5, 2.6, 2.6));
                    if (kind == Kind.IMPORT) {
                        g.setColor(warm);
                        g.draw(new Line2D.Double(10, 0.8, 10, 6.5));
                        arrowHead(g, 10, 6.5, 0, 1);
                    }
                }
                case SKINNING -> {
                    g.draw(new Ellipse2D.Double(4, 2.5, 12, 15));
                    g.setColor(accent);
                    kite(g, 10, 16, 10, 4, false);
                }
                case EXPORT_PNG -> {
                    g.draw(new RoundRectangle2D.Double(2.5, 2.5, 15, 11, 3, 3));
                    g.setColor(accent);
                    Path2D m = new Path2D.Double();
                    m.moveTo(4.5, 11.5);
                    m.lineTo(8.5, 6.5);
                    m.lineTo(11, 9.5);
                    m.lineTo(13, 7.5);
                    m.lineTo(15.5, 11.5);
                    g.draw(m);
                    g.setColor(warm);
                    g.draw(new Line2D.Double(10, 12.5, 10, 18.5));
                    arrowHead(g, 10, 18.5, 0, 1);
                }
                case EXPORT_ANIMATION -> {
                    g.draw(new RoundRectangle2D.Double(2, 4, 16, 12, 2, 2));
                    for (int i = 0; i < 4; i++) {
                        g.fill(new Rectangle2D.Double(3.5 + i * 3.8, 5.3, 1.8, 1.6));
                        g.fill(new Rectangle2D.Double(3.5 + i * 3.8, 13.1, 1.8, 1.6));
                    }
                    g.setColor(warm);
                    Path2D play = new Path2D.Double();
                    play.moveTo(8, 8);
                    play.lineTo(13, 10);
                    play.lineTo(8, 12);
                    play.closePath();
                    g.fill(play);
                }
                case ROTATE_CCW, ROTATE_CW -> {
                    boolean ccw = kind == Kind.ROTATE_CCW;
                    g.setColor(accent);
                    kite(g, 10, 10, ccw ? 4.5 : 15.5, 5.5, false);
                    g.setColor(fg);
                    g.draw(new Arc2D.Double(2.5, 2.5, 15, 15, ccw ? 200 : -20, ccw ? -220 : 220, Arc2D.OPEN));
                    double a = Math.toRadians(ccw ? -20 : 200);
                    double ex = 10 + 7.5 * Math.cos(a), ey = 10 - 7.5 * Math.sin(a);
                    arrowHead(g, ex, ey, ccw ? -0.3 : 0.3, -1);
                }
                case MOVE -> {
                    g.setColor(accent);
                    kite(g, 4, 16, 13, 7, false);
                    g.setColor(warm);
                    g.fill(new Rectangle2D.Double(11, 5, 4, 4));
                    g.setColor(fg);
                    g.draw(new Line2D.Double(13, 1.5, 13, 4));
                    g.draw(new Line2D.Double(16.5, 7, 19, 7));
                }
                case UNDO, REDO -> {
                    boolean undo = kind == Kind.UNDO;
                    Path2D p = new Path2D.Double();
                    p.moveTo(undo ? 4 : 16, 8);
                    p.curveTo(undo ? 10 : 10, 3, undo ? 18 : 2, 6, undo ? 15 : 5, 15);
                    g.draw(p);
                    arrowHead(g, undo ? 4 : 16, 8, undo ? -1 : 1, 0.2);
                }
                case POSE, REST -> {
                    g.draw(new Ellipse2D.Double(7.5, 1.5, 5, 5));
                    g.draw(new Line2D.Double(10, 6.5, 10, 12.5));
                    g.draw(new Line2D.Double(10, 12.5, 6.5, 18));
                    g.draw(new Line2D.Double(10, 12.5, 13.5, 18));
                    if (kind == Kind.POSE) {
                        g.draw(new Line2D.Double(10, 8.5, 4, 4.5));
                        g.draw(new Line2D.Double(10, 8.5, 16, 10));
                    } else {
                        g.draw(new Line2D.Double(10, 8.5, 5, 11.5));
                        g.draw(new Line2D.Double(10, 8.5, 15, 11.5));
                    }
                }
                case SAVE -> {
                    g.draw(new RoundRectangle2D.Double(3, 3, 14, 14, 3, 3));
                    g.draw(new Rectangle2D.Double(6.5, 3, 7, 4.5));
                    g.setColor(accent);
                    g.fill(new Rectangle2D.Double(6, 11, 8, 4));
                }
            }
        }

        private static void kite(Graphics2D g, double x0, double y0, double x1, double y1, boolean joints) {
            double dx = x1 - x0, dy = y1 - y0;
            double len = Math.hypot(dx, dy);
            double nx = -dy / len * Math.max(2.4, len * 0.16), ny = dx / len * Math.max(2.4, len * 0.16);
            double wx = x0 + dx * 0.2, wy = y0 + dy * 0.2;
            Path2D p = new Path2D.Double();
            p.moveTo(x0, y0);
            p.lineTo(wx + nx, wy + ny);
            p.lineTo(x1, y1);
            p.lineTo(wx - nx, wy - ny);
            p.closePath();
            Color c = g.getColor();
            g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), 90));
            g.fill(p);
            g.setColor(c);
            g.draw(p);
            if (joints) {
                g.setColor(WARM);
                g.fill(new Rectangle2D.Double(x0 - 1.8, y0 - 1.8, 3.6, 3.6));
                g.fill(new Rectangle2D.Double(x1 - 1.8, y1 - 1.8, 3.6, 3.6));
                g.setColor(c);
            }
        }

        private static void arrowHead(Graphics2D g, double x, double y, double dx, double dy) {
            double len = Math.hypot(dx, dy);
            dx /= len;
            dy /= len;
            double s = 3.2;
            Path2D p = new Path2D.Double();
            p.moveTo(x - dx * s - dy * s * 0.8, y - dy * s + dx * s * 0.8);
            p.lineTo(x, y);
            p.lineTo(x - dx * s + dy * s * 0.8, y - dy * s - dx * s * 0.8);
            g.draw(p);
        }
    }
}
