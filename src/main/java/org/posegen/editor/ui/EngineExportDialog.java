package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;

import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.SpinnerNumberModel;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;

import org.posegen.export.ExportFormat;
import org.posegen.export.InfluenceTable;

/**
 * The one dialog of File ▸ Export for Engines: the format, which clips (check boxes), the main
 * output file (the files written beside it are listed as it changes) and the bone influences kept
 * per vertex. Components are named ({@code engines.format}, {@code engines.clip.NAME},
 * {@code engines.out}, {@code engines.influences}, {@code engines.files}) for the GUI tests. Build
 * and ask on the event thread.
 */
final class EngineExportDialog {
    private final Component parent;
    private final JPanel panel = new JPanel(new GridBagLayout());
    private final JComboBox<ExportFormat> format = new JComboBox<>(ExportFormat.values());
    private final List<JCheckBox> clips = new ArrayList<>();
    private final JTextField out;
    private final JSpinner influences;
    private final JLabel files = new JLabel();
    /** The folder relative names are taken in. */
    private final Path base;

    EngineExportDialog(Component parent, Prompts.EngineRequest d, List<String> clipChoices) {
        this.parent = parent;
        this.base = d.out() == null || d.out().toAbsolutePath().getParent() == null ? null : d.out().toAbsolutePath().getParent();
        format.setName("engines.format");
        format.setSelectedItem(d.format());
        format.setRenderer(new javax.swing.DefaultListCellRenderer() {
            @Override
            public Component getListCellRendererComponent(javax.swing.JList<?> l, Object v, int i, boolean sel, boolean focus) {
                return super.getListCellRendererComponent(l, describe((ExportFormat) v), i, sel, focus);
            }
        });
        out = new JTextField(d.out() == null ? "" : d.out().toString(), 34);
        out.setName("engines.out");
        JButton browse = new JButton("Browse…");
        browse.addActionListener(e -> browse());
        JPanel outRow = new JPanel(new BorderLayout(4, 0));
        outRow.add(out, BorderLayout.CENTER);
        outRow.add(browse, BorderLayout.EAST);
        influences = new JSpinner(new SpinnerNumberModel(d.maxInfluences(), 1, InfluenceTable.MAX_SLOTS, 1));
        influences.setName("engines.influences");
        files.setName("engines.files");

        JPanel clipBox = new JPanel();
        clipBox.setLayout(new BoxLayout(clipBox, BoxLayout.Y_AXIS));
        for (String c : clipChoices) {
            JCheckBox b = new JCheckBox(c, d.clips().contains(c));
            b.setName("engines.clip." + c);
            clips.add(b);
            clipBox.add(b);
        }
        if (clipChoices.isEmpty()) {
            clipBox.add(new JLabel("No clips: make one on the timeline or put clip files in poses/clips"));
        }
        clipBox.add(Box.createVerticalGlue());
        JScrollPane clipScroll = new JScrollPane(clipBox);
        clipScroll.setPreferredSize(new Dimension(360, Math.min(180, 28 * Math.max(2, clipChoices.size()) + 8)));
        clipScroll.setBorder(BorderFactory.createEmptyBorder());

        row(0, "Format", format);
        row(1, "Clips", clipScroll);
        row(2, null, new JLabel("<html><small>None checked: the rig in the current pose, without animations."
                + "</small></html>"));
        row(3, "File", outRow);
        row(4, null, files);
        row(5, "Bones per vertex", influences);
        row(6, null, new JLabel("<html><small>The largest weights are kept and renormalised; glTF engines read 4."
                + "</small></html>"));
        format.addActionListener(e -> {
            out.setText(withFormat(out.getText().strip(), selected()));
            updateFiles();
        });
        out.getDocument().addDocumentListener(new DocumentListener() {
            public void insertUpdate(DocumentEvent e) { updateFiles(); }
            public void removeUpdate(DocumentEvent e) { updateFiles(); }
            public void changedUpdate(DocumentEvent e) { updateFiles(); }
        });
        updateFiles();
    }

    /** Shows the dialog until it is cancelled or filled in; null if cancelled. */
    Prompts.EngineRequest ask() {
        while (true) {
            int r = JOptionPane.showConfirmDialog(parent, panel, "Export for engines", JOptionPane.OK_CANCEL_OPTION,
                    JOptionPane.PLAIN_MESSAGE);
            if (r != JOptionPane.OK_OPTION) {
                return null;
            }
            Prompts.EngineRequest req = request();
            if (req != null) {
                return req;
            }
            JOptionPane.showMessageDialog(parent, "Give the file to write (not a folder), such as hero"
                    + selected().mainFile(Path.of("x")).getFileName().toString().substring(1) + ".", "Export for engines",
                    JOptionPane.WARNING_MESSAGE);
        }
    }

    /** What the dialog holds now, or null when it names no file (empty, or an existing folder). */
    Prompts.EngineRequest request() {
        Path p = typed();
        if (p == null || p.getFileName() == null || java.nio.file.Files.isDirectory(p)) {
            return null;
        }
        List<String> chosen = clips.stream().filter(JCheckBox::isSelected).map(JCheckBox::getText).toList();
        return new Prompts.EngineRequest(selected(), chosen, selected().mainFile(p), ((Number) influences.getValue()).intValue());
    }

    JPanel panel() {
        return panel;
    }

    private ExportFormat selected() {
        return (ExportFormat) format.getSelectedItem();
    }

    private void browse() {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Export for engines: main file");
        String t = out.getText().strip();
        if (!t.isEmpty()) {
            fc.setSelectedFile(new File(t));
        }
        if (fc.showSaveDialog(parent) == JFileChooser.APPROVE_OPTION && fc.getSelectedFile() != null) {
            out.setText(withFormat(fc.getSelectedFile().getPath(), selected()));
        }
    }

    /**
     * The file typed, a relative name taken in the folder the dialog was opened with (not in the
     * editor's working folder); null when empty or not a path.
     */
    private Path typed() {
        String t = out.getText().strip();
        try {
            Path p = t.isEmpty() ? null : Path.of(t);
            return p == null || p.isAbsolute() || base == null ? p : base.resolve(p);
        } catch (java.nio.file.InvalidPathException e) {
            return null;
        }
    }

    private void updateFiles() {
        Path p = typed();
        if (p == null || p.getFileName() == null) {
            files.setText(" ");
            return;
        }
        files.setText("<html><small>Writes " + selected().files(p).stream().map(f -> f.getFileName().toString())
                .map(SwingPrompts::escape).collect(Collectors.joining(", ")) + "</small></html>");
    }

    /** The file name with the format's suffix in place of another format's. */
    static String withFormat(String file, ExportFormat f) {
        if (file.isEmpty()) {
            return file;
        }
        String lower = file.toLowerCase(Locale.ROOT);
        String stem = file;
        for (String suffix : new String[]{"_ske.json", ".gltf", ".glb", ".json"}) {
            if (lower.endsWith(suffix)) {
                stem = file.substring(0, file.length() - suffix.length());
                break;
            }
        }
        try {
            Path p = Path.of(stem.isEmpty() ? file : stem);
            return p.getFileName() == null ? file : f.mainFile(p).toString();
        } catch (java.nio.file.InvalidPathException e) {
            return file; // said when OK is pressed
        }
    }

    static String describe(ExportFormat f) {
        return switch (f) {
            case GLTF -> "glTF 2.0 (.gltf + .bin + .png): Godot, Blender, three.js, Unity";
            case GLB -> "glTF 2.0 binary (one .glb)";
            case SPINE -> "Spine 4.2 JSON (.json + .atlas + .png)";
            case DRAGONBONES -> "DragonBones 5.5 (_ske.json + _tex.json + _tex.png): Phaser, PixiJS, Cocos";
        };
    }

    private void row(int y, String label, JComponent field) {
        SwingPrompts.row(panel, y, label, field);
    }
}
