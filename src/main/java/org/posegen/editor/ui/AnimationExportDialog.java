package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.io.File;
import java.nio.file.Path;
import java.util.List;

import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JRadioButton;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.SpinnerNumberModel;

import org.posegen.editor.AnimationExport;
import org.posegen.editor.ExportOptions;
import org.posegen.frames.FrameView;

/**
 * The one dialog of an animation export: what (the clip on the timeline, or an in-between from
 * one pose to another), how (PNG frames in a folder, an animated GIF, a sprite sheet with its atlas),
 * where, bounded by the picture or fit around the character, at what scale and with what drawn.
 * Fields that do not apply to the choices are disabled. Components are named {@code anim.*} for the
 * GUI tests. Runs on the event thread.
 */
final class AnimationExportDialog {
    static final String[] FORMATS = {"PNG frames (folder)", "Animated GIF", "Sprite sheet + atlas"};

    private AnimationExportDialog() {
    }

    /** Asks for the export's settings; null when cancelled. */
    static Prompts.AnimationRequest ask(Component parent, Prompts.AnimationRequest d, List<String> poseChoices, String clipSummary) {
        JRadioButton clip = new JRadioButton(clipSummary == null ? "The clip on the timeline (no keys yet)"
                : "The clip on the timeline: " + clipSummary, d.clip() && clipSummary != null);
        clip.setName("anim.clip");
        clip.setEnabled(clipSummary != null);
        JRadioButton tween = new JRadioButton("From one pose to another", !clip.isSelected());
        tween.setName("anim.tween");
        ButtonGroup what = new ButtonGroup();
        what.add(clip);
        what.add(tween);
        JComboBox<String> format = new JComboBox<>(FORMATS);
        format.setName("anim.format");
        format.setSelectedIndex(d.format().ordinal());
        JTextField out = new JTextField(d.out() == null ? "" : d.out().toString(), 28);
        out.setName("anim.out");
        JButton browse = new JButton("Browse…");
        browse.addActionListener(e -> {
            JFileChooser fc = new JFileChooser();
            boolean folder = format.getSelectedIndex() == 0;
            fc.setFileSelectionMode(folder ? JFileChooser.DIRECTORIES_ONLY : JFileChooser.FILES_ONLY);
            if (!out.getText().isBlank()) {
                fc.setSelectedFile(new File(out.getText()));
            }
            if (fc.showDialog(parent, "Choose") == JFileChooser.APPROVE_OPTION && fc.getSelectedFile() != null) {
                out.setText(fc.getSelectedFile().getPath());
            }
        });
        JPanel outRow = new JPanel(new BorderLayout(4, 0));
        outRow.add(out, BorderLayout.CENTER);
        outRow.add(browse, BorderLayout.EAST);
        JTextField prefix = new JTextField(d.prefix(), 12);
        JSpinner frames = new JSpinner(new SpinnerNumberModel(d.frames(), 2, 10000, 1));
        JComboBox<String> start = new JComboBox<>(poseChoices.toArray(new String[0]));
        start.setSelectedItem(d.startPose());
        JComboBox<String> target = new JComboBox<>(poseChoices.toArray(new String[0]));
        target.setSelectedItem(d.targetPose());
        JComboBox<String> bounds = new JComboBox<>(new String[]{"picture", "fit"});
        bounds.setName("anim.bounds");
        bounds.setSelectedIndex(d.bounds() == FrameView.Bounds.FIT ? 1 : 0);
        bounds.setToolTipText("picture: the picture's size; fit: grown around the character over all frames, "
                + "so nothing is cut off");
        JSpinner scale = new JSpinner(new SpinnerNumberModel(d.options().scale(), 0.1, ExportOptions.MAX_SCALE, 0.25));
        JCheckBox bones = new JCheckBox("Draw bones", d.options().bones());
        JCheckBox wire = new JCheckBox("Draw wireframe", d.options().wireframe());
        Runnable follow = () -> {
            boolean t = tween.isSelected();
            frames.setEnabled(t);
            start.setEnabled(t);
            target.setEnabled(t);
            String o = out.getText().strip();
            String ext = new String[]{"", ".gif", ".png"}[format.getSelectedIndex()];
            String stem = o.replaceFirst("(?i)\\.(gif|png)$", "");
            if (!o.isEmpty()) {
                out.setText(stem + ext);
            }
        };
        clip.addActionListener(e -> follow.run());
        tween.addActionListener(e -> follow.run());
        format.addActionListener(e -> follow.run());
        follow.run();
        JPanel p = SwingPrompts.form();
        int y = 0;
        SwingPrompts.row(p, y++, "Animation", clip);
        SwingPrompts.row(p, y++, null, tween);
        SwingPrompts.row(p, y++, "Frames", frames);
        SwingPrompts.row(p, y++, "Start pose", start);
        SwingPrompts.row(p, y++, "Target pose", target);
        SwingPrompts.row(p, y++, "Write", format);
        SwingPrompts.row(p, y++, "Folder or file", outRow);
        SwingPrompts.row(p, y++, "File prefix", prefix);
        SwingPrompts.row(p, y++, "Bounds", bounds);
        SwingPrompts.row(p, y++, "Scale", scale);
        SwingPrompts.row(p, y++, null, bones);
        SwingPrompts.row(p, y, null, wire);
        while (true) {
            int r = JOptionPane.showConfirmDialog(parent, p, "Export animation", JOptionPane.OK_CANCEL_OPTION,
                    JOptionPane.PLAIN_MESSAGE);
            if (r != JOptionPane.OK_OPTION) {
                return null;
            }
            String problem = null;
            if (out.getText().isBlank()) {
                problem = format.getSelectedIndex() == 0 ? "Choose a folder for the frames." : "Choose a file to write.";
            } else if (prefix.getText().isBlank() || prefix.getText().contains("/") || prefix.getText().contains("\\")) {
                problem = "The file prefix must be a plain name, such as \"frame\".";
            }
            if (problem != null) {
                JOptionPane.showMessageDialog(parent, problem, "Export animation", JOptionPane.WARNING_MESSAGE);
                continue;
            }
            return new Prompts.AnimationRequest(Path.of(out.getText().strip()), prefix.getText().strip(),
                    ((Number) frames.getValue()).intValue(), (String) start.getSelectedItem(), (String) target.getSelectedItem(),
                    new ExportOptions(((Number) scale.getValue()).doubleValue(), bones.isSelected(), wire.isSelected()),
                    clip.isSelected(), AnimationExport.Format.values()[format.getSelectedIndex()],
                    bounds.getSelectedIndex() == 1 ? FrameView.Bounds.FIT : FrameView.Bounds.PICTURE);
        }
    }
}
