package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.Timer;
import javax.swing.UIManager;

import org.posegen.animation.Clip;
import org.posegen.animation.Timeline;
import org.posegen.editor.Change;
import org.posegen.editor.EditorSession;

/**
 * The timeline under the view: the transport buttons (play/pause, previous and next key, add and
 * delete key, from the action table), the clip's rate and loop, where the playhead is, and the
 * {@link TimelineRuler}. While playing, a Swing timer ticks the {@link org.posegen.editor.Playback}
 * twice per frame, so the character moves in real time at the clip's rate. Components are named
 * {@code timeline.*} for the GUI tests. Runs on the event thread.
 */
final class TimelinePanel extends JPanel {
    private final TimelineCommands t;
    private final TimelineRuler ruler;
    private final SpinnerNumberModel fps = new SpinnerNumberModel(Timeline.DEFAULT_FPS, Clip.MIN_FPS, Clip.MAX_FPS, 1);
    private final JCheckBox loop = new JCheckBox("Loop");
    private final JLabel position = new JLabel();
    private final Timer timer;
    private static final String PLAY = "Play";
    private JButton play;
    private boolean updating;

    TimelinePanel(EditorSession model, TimelineCommands commands, ActionRegistry actions) {
        super(new BorderLayout());
        this.t = commands;
        this.ruler = new TimelineRuler(commands);
        setName("timeline");
        setBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")));
        JPanel controls = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        String[][] buttons = {{"timeline.start", "|<"}, {"timeline.previous", "< Key"}, {"timeline.play", PLAY},
            {"timeline.next", "Key >"}, {"timeline.addKey", "Add Key"}, {"timeline.deleteKey", "Delete Key"}};
        for (String[] b : buttons) {
            JButton button = ToolBars.button(actions.get(b[0]), b[1]);
            if (b[1] == PLAY) {
                play = button;
            }
            controls.add(button);
        }
        controls.add(ToolBars.toggleButton(actions.get("view.onion")));
        controls.add(new JLabel("  fps"));
        JSpinner fpsSpinner = new JSpinner(fps);
        fpsSpinner.setName("timeline.fps");
        fpsSpinner.setPreferredSize(new Dimension(64, fpsSpinner.getPreferredSize().height));
        fpsSpinner.setToolTipText("The clip's frame rate: frames per second when it plays and is exported");
        controls.add(fpsSpinner);
        loop.setName("timeline.loop");
        loop.setToolTipText("Loop: the clip wraps from its last key to time 0");
        loop.setFocusable(false);
        controls.add(loop);
        position.setName("timeline.position");
        controls.add(new JLabel("  "));
        controls.add(position);
        add(controls, BorderLayout.NORTH);
        add(ruler, BorderLayout.CENTER);

        fps.addChangeListener(e -> edit("Set clip rate", () -> t.clips().setFps(fps.getNumber().doubleValue())));
        loop.addActionListener(e -> edit("Loop the clip", () -> t.clips().setLoop(loop.isSelected())));
        timer = new Timer(20, e -> tick());
        timer.setCoalesce(true);
        model.addListener(c -> {
            if (c.contains(Change.TIMELINE) || c.contains(Change.DOCUMENT) || c.contains(Change.RIG)) {
                refresh();
            }
        });
        refresh();
    }

    TimelineRuler ruler() {
        return ruler;
    }

    /** Runs a change made in a control; on failure tells the user and shows the clip as it is. */
    private void edit(String what, Runnable r) {
        if (updating) {
            return;
        }
        try {
            r.run();
        } catch (RuntimeException e) {
            t.failed(what, e);
            refresh();
        }
    }

    /** Shows the clip as it is now; starts or stops the timer with playing. */
    void refresh() {
        Timeline tl = t.clips().timeline();
        updating = true;
        try {
            if (fps.getNumber().doubleValue() != tl.fps()) {
                fps.setValue(tl.fps());
            }
            loop.setSelected(tl.loop());
        } finally {
            updating = false;
        }
        position.setText(TimelineRuler.position(tl, t.playback().time()));
        boolean playing = t.playback().isPlaying();
        play.setText(playing ? "Pause" : PLAY);
        if (playing && !timer.isRunning()) {
            timer.setDelay(Math.max(4, (int) (500 / tl.fps())));
            timer.start();
        } else if (!playing && timer.isRunning()) {
            timer.stop();
        }
        t.showNotice();
        ruler.repaint();
    }

    private void tick() {
        if (!t.playback().tick()) {
            timer.stop();
        }
    }
}
