package org.posegen.editor.ui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Path2D;
import java.util.Locale;

import javax.swing.JComponent;
import javax.swing.JMenuItem;
import javax.swing.JPopupMenu;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.SwingUtilities;
import javax.swing.UIManager;

import org.posegen.animation.Ease;
import org.posegen.animation.Timeline;
import org.posegen.editor.TimeScale;

/**
 * The timeline's ruler: seconds and frame ticks, a diamond per key, the playhead. Ctrl+wheel zooms
 * in and out around the mouse, the wheel scrolls a zoomed ruler (the view is a {@link TimeScale}), and
 * the view follows the playhead while playing; labels stay readable at any zoom. Pressing the
 * ruler moves the playhead there (on the frame grid) and dragging scrubs, the character following;
 * a key dragged by its diamond moves to another time in one edit when let go; the right button on a
 * diamond opens its menu (the ease to the next key, delete). Named {@code timeline.ruler} for the
 * GUI tests. Runs on the event thread.
 */
final class TimelineRuler extends JComponent {
    /** Screen pixels around a diamond that grab it. */
    static final int GRAB = 7;
    /** Margin left and right of the time range, pixels. */
    static final int MARGIN = 14;
    /** Eases offered in a key's menu, in the clip file's names. */
    static final Ease[] EASES = {Ease.LINEAR, Ease.STEP, Ease.SMOOTH, Ease.IN, Ease.OUT, Ease.IN_OUT,
        Ease.bezier(0.42, 0, 0.58, 1)};

    private static final Color KEY = new Color(0xFFB23F);
    private static final Color KEY_SELECTED = new Color(0xFFE08A);
    private static final Color PLAYHEAD = new Color(0xFF5C5C);

    private final TimelineCommands t;
    private final TimeScale scale = new TimeScale(MARGIN);
    private int draggedKey = -1;
    private double dragTime;
    private boolean keyMoved;
    private boolean scrubbing;

    TimelineRuler(TimelineCommands commands) {
        this.t = commands;
        setName("timeline.ruler");
        setPreferredSize(new Dimension(600, 46));
        setToolTipText("Click or drag to move the playhead; drag a key to move it; right-click a key for its ease");
        Mouse m = new Mouse();
        addMouseListener(m);
        addMouseMotionListener(m);
        addMouseWheelListener(this::wheel);
    }

    private Timeline timeline() {
        return t.clips().timeline();
    }

    /** Seconds the ruler can show: the clip and a second more, at least 2. */
    double length() {
        return Math.max(2, Math.ceil(Math.max(timeline().duration(), t.playback().time()) + 1));
    }

    /** The ruler's view of time, brought up to the clip's length (and to the playhead while playing). */
    TimeScale scale() {
        scale.setLength(length());
        if (t.playback().isPlaying()) {
            scale.reveal(t.playback().time());
        }
        return scale;
    }

    /** The x of time {@code s} seconds. */
    int x(double s) {
        return (int) Math.round(scale().x(s, getWidth()));
    }

    /** The time at x, on the frame grid. */
    double time(int x) {
        return timeline().snap(Math.max(0, scale().time(x, getWidth())));
    }

    /** Ctrl+wheel zooms around the mouse; the wheel (or Shift+wheel) scrolls by a tenth of the view. */
    private void wheel(MouseWheelEvent e) {
        TimeScale sc = scale();
        double notches = e.getPreciseWheelRotation();
        if (e.isControlDown()) {
            sc.zoom(Math.pow(1.25, -notches), sc.time(e.getX(), getWidth()));
        } else {
            sc.scroll(notches * sc.span() / 10);
        }
        repaint();
    }

    /** The key whose diamond is at x, or -1. */
    int keyAtX(int x) {
        int best = -1;
        int bestD = GRAB + 1;
        for (int k = 0; k < timeline().keyCount(); k++) {
            int d = Math.abs(x(timeline().key(k).time()) - x);
            if (d < bestD) {
                best = k;
                bestD = d;
            }
        }
        return best;
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        int w = getWidth(), h = getHeight();
        Color bg = UIManager.getColor("Panel.background");
        Color fg = UIManager.getColor("Label.foreground");
        g.setColor(bg == null ? Color.DARK_GRAY : bg.darker());
        g.fillRect(0, 0, w, h);
        Timeline tl = timeline();
        TimeScale sc = scale();
        // the clip's span
        g.setColor(new Color(0x3A4A66));
        g.fillRect(x(0), 14, Math.max(0, x(tl.duration()) - x(0)), h - 20);
        // frame ticks where they are far enough apart, and whole seconds
        g.setColor(fg == null ? Color.LIGHT_GRAY : fg);
        g.setFont(g.getFont().deriveFont(10f));
        double viewEnd = sc.start() + sc.span();
        double perFrame = (w - 2.0 * MARGIN) / sc.span() / tl.fps();
        if (perFrame >= 4) {
            for (long f = (long) Math.floor(sc.start() * tl.fps()); f <= viewEnd * tl.fps(); f++) {
                int x = x(f / tl.fps());
                g.drawLine(x, h - 6, x, h - 3);
            }
        }
        double step = sc.labelStep(w);
        for (long i = (long) Math.ceil(sc.start() / step - 1e-9); i * step <= viewEnd + 1e-9; i++) {
            int x = x(i * step);
            g.drawLine(x, 10, x, h - 3);
            g.drawString(label(i * step), x + 3, 10);
        }
        if (sc.zoomed()) { // where the view lies in the whole length
            int bar = (int) Math.round(sc.span() / sc.length() * w);
            int at = (int) Math.round(sc.start() / sc.length() * w);
            g.setColor(new Color(0x80FFFFFF, true));
            g.fillRect(at, h - 2, Math.max(8, bar), 2);
        }
        // keys
        for (int k = 0; k < tl.keyCount(); k++) {
            double time = k == draggedKey && keyMoved ? dragTime : tl.key(k).time();
            diamond(g, x(time), h / 2 + 4, tl.keyAt(t.playback().time()) == k ? KEY_SELECTED : KEY);
        }
        // playhead
        int px = x(t.playback().time());
        g.setColor(PLAYHEAD);
        g.setStroke(new BasicStroke(2f));
        g.drawLine(px, 0, px, h);
        Path2D head = new Path2D.Double();
        head.moveTo(px - 5, 0);
        head.lineTo(px + 5, 0);
        head.lineTo(px, 7);
        head.closePath();
        g.fill(head);
        g.dispose();
    }

    private static void diamond(Graphics2D g, int x, int y, Color c) {
        Path2D d = new Path2D.Double();
        d.moveTo(x, y - 7);
        d.lineTo(x + 6, y);
        d.lineTo(x, y + 7);
        d.lineTo(x - 6, y);
        d.closePath();
        g.setColor(c);
        g.fill(d);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(1f));
        g.draw(d);
    }

    /** The menu of key {@code k}: its ease, and delete. */
    JPopupMenu keyMenu(int k) {
        JPopupMenu menu = new JPopupMenu();
        menu.setName("timeline.keyMenu");
        Ease current = timeline().key(k).ease();
        JMenuItem title = new JMenuItem("Key at " + Timeline.seconds(timeline().key(k).time()) + ": ease to the next key");
        title.setEnabled(false);
        menu.add(title);
        for (Ease e : EASES) {
            String label = e.kind() == Ease.Kind.BEZIER ? "bezier " + e : e.label();
            JRadioButtonMenuItem item = new JRadioButtonMenuItem(label, e.equals(current));
            item.setName("timeline.ease." + e.label());
            item.addActionListener(a -> guarded("Set ease", () -> t.clips().setEase(k, e)));
            menu.add(item);
        }
        menu.addSeparator();
        JMenuItem delete = new JMenuItem("Delete key");
        delete.setName("timeline.deleteKey");
        delete.addActionListener(a -> guarded("Delete key", () -> {
            t.clips().deleteKey(k);
            t.playback().show();
        }));
        menu.add(delete);
        return menu;
    }

    private void guarded(String what, Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            t.failed(what, e);
        }
        repaint();
    }

    private final class Mouse extends MouseAdapter {
        @Override
        public void mousePressed(MouseEvent e) {
            int k = keyAtX(e.getX());
            if (e.isPopupTrigger() || SwingUtilities.isRightMouseButton(e)) {
                if (k >= 0) {
                    keyMenu(k).show(TimelineRuler.this, e.getX(), e.getY());
                }
                return;
            }
            if (!SwingUtilities.isLeftMouseButton(e)) {
                return;
            }
            t.playback().pause();
            if (k >= 0) {
                draggedKey = k;
                dragTime = timeline().key(k).time();
                keyMoved = false;
            } else {
                scrubbing = true;
                t.playback().seek(time(e.getX()));
            }
            repaint();
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (draggedKey >= 0) {
                double s = time(e.getX());
                int other = timeline().keyAt(s);
                if (other < 0 || other == draggedKey) {
                    keyMoved |= Math.abs(s - timeline().key(draggedKey).time()) > Timeline.SAME_TIME;
                    dragTime = s;
                }
                repaint();
            } else if (scrubbing) {
                t.playback().seek(time(e.getX()));
            }
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            int k = draggedKey;
            draggedKey = -1;
            scrubbing = false;
            if (k >= 0) {
                if (keyMoved) {
                    double s = dragTime;
                    guarded("Move key", () -> {
                        t.clips().moveKey(k, s);
                        t.playback().seek(s);
                    });
                } else {
                    t.playback().seek(timeline().key(k).time()); // a click on a key goes to it
                }
            }
            repaint();
        }
    }

    /** A tick's label: "2 s", "0.25 s", "1:30" from a minute on. */
    static String label(double seconds) {
        if (seconds >= 60) {
            long whole = Math.round(seconds);
            return String.format(Locale.ROOT, "%d:%02d", whole / 60, whole % 60);
        }
        String v = String.format(Locale.ROOT, "%.2f", seconds).replaceAll("\\.?0+$", "");
        return v + " s";
    }

    /** "0.50 s · frame 12 of 25": the playhead for the panel's label. */
    static String position(Timeline tl, double time) {
        int frame = (int) Math.round(time * tl.fps());
        return String.format(Locale.ROOT, "%.2f s · frame %d", time, frame)
                + (tl.keyCount() == 0 ? " · no keys" : String.format(Locale.ROOT, " · clip %.2f s, %d keys", tl.duration(), tl.keyCount()));
    }
}
