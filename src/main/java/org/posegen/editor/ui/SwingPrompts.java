package org.posegen.editor.ui;

import java.awt.Component;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.SpinnerNumberModel;
import javax.swing.filechooser.FileNameExtensionFilter;

import org.posegen.editor.ExportOptions;
import org.posegen.frames.FrameView;
import org.posegen.io.InputException;
import org.posegen.skeleton.SkeletonException;

/**
 * {@link Prompts} with Swing dialogs over a parent window. Save and export dialogs start where the
 * suggested file is (the editor picks the folder, see {@code RecentFolders}); open dialogs in the
 * folder they are given, else in the last folder used.
 */
public final class SwingPrompts implements Prompts {
    private final Component parent;
    private File lastFolder;

    public SwingPrompts(Component parent, Path startFolder) {
        this.parent = parent;
        this.lastFolder = startFolder == null ? null : startFolder.toFile();
    }

    @Override
    public void failed(String what, Throwable error) {
        if (!(error instanceof InputException) && !(error instanceof SkeletonException)
                && !(error instanceof IllegalArgumentException) && !(error instanceof IllegalStateException)) {
            error.printStackTrace(); // an unexpected failure: keep the trace for a bug report
        }
        JOptionPane.showMessageDialog(parent, wrap("Could not " + lower(what) + ":\n" + message(error)),
                what + " failed", JOptionPane.ERROR_MESSAGE);
    }

    /** The message a user sees for a failure: ours as they are, others with their type. */
    static String message(Throwable e) {
        Throwable t = e;
        while (t instanceof java.lang.reflect.InvocationTargetException || t instanceof java.util.concurrent.ExecutionException) {
            t = t.getCause() == null ? t : t.getCause();
            if (t == e) {
                break;
            }
        }
        String m = t.getMessage();
        if (t instanceof InputException || t instanceof SkeletonException) {
            return m;
        }
        if (m == null || m.isBlank()) {
            return t.getClass().getSimpleName();
        }
        return t instanceof IllegalArgumentException || t instanceof IllegalStateException ? capitalise(m)
                : t.getClass().getSimpleName() + ": " + m;
    }

    @Override
    public Path openFile(String title, FileKind kind) {
        return openFile(title, kind, null);
    }

    @Override
    public Path openFile(String title, FileKind kind, Path folder) {
        JFileChooser fc = chooser(title, kind);
        if (folder != null && Files.isDirectory(folder)) {
            fc.setCurrentDirectory(folder.toFile());
        }
        if (fc.showOpenDialog(parent) != JFileChooser.APPROVE_OPTION || fc.getSelectedFile() == null) {
            return null;
        }
        remember(fc);
        return fc.getSelectedFile().toPath();
    }

    @Override
    public Path saveFile(String title, FileKind kind, Path suggestion) {
        JFileChooser fc = chooser(title, kind);
        if (suggestion != null) {
            fc.setSelectedFile(suggestion.toFile());
        }
        while (true) {
            if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION || fc.getSelectedFile() == null) {
                return null;
            }
            Path p = withExtension(fc.getSelectedFile().toPath(), kind);
            if (!Files.exists(p) || confirm(title, p.getFileName() + " exists. Replace it?")) {
                remember(fc);
                return p;
            }
        }
    }

    @Override
    public PngRequest exportPng(Path suggestion, ExportOptions defaults, FrameView.Bounds boundsDefault, int[] pictureSize,
                                int[] fitSize) {
        JFileChooser fc = chooser("Export PNG", FileKind.PNG);
        if (suggestion != null) {
            fc.setSelectedFile(suggestion.toFile());
        }
        SpinnerNumberModel scale = new SpinnerNumberModel(defaults.scale(), 0.1, ExportOptions.MAX_SCALE, 0.25);
        JSpinner scaleSpinner = new JSpinner(scale);
        JCheckBox bones = new JCheckBox("Draw bones", defaults.bones());
        JCheckBox wire = new JCheckBox("Draw wireframe", defaults.wireframe());
        JComboBox<String> bounds = new JComboBox<>(new String[]{"picture", "fit"});
        bounds.setName("png.bounds");
        bounds.setSelectedIndex(boundsDefault == FrameView.Bounds.FIT ? 1 : 0);
        bounds.setToolTipText("picture: the picture's size; fit: grown around the posed character, so nothing is cut off");
        JLabel size = new JLabel();
        Runnable updateSize = () -> {
            double s = scale.getNumber().doubleValue();
            int[] wh = bounds.getSelectedIndex() == 1 ? fitSize : pictureSize;
            size.setText(Math.round(wh[0] * s) + " x " + Math.round(wh[1] * s) + " px");
        };
        updateSize.run();
        scaleSpinner.addChangeListener(e -> updateSize.run());
        bounds.addActionListener(e -> updateSize.run());
        JPanel acc = form();
        row(acc, 0, "Bounds", bounds);
        row(acc, 1, "Scale", scaleSpinner);
        row(acc, 2, "Size", size);
        row(acc, 3, null, bones);
        row(acc, 4, null, wire);
        row(acc, 5, null, new JLabel("Transparent background"));
        acc.setBorder(BorderFactory.createTitledBorder("Options"));
        fc.setAccessory(acc);
        while (true) {
            if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION || fc.getSelectedFile() == null) {
                return null;
            }
            Path p = withExtension(fc.getSelectedFile().toPath(), FileKind.PNG);
            if (!Files.exists(p) || confirm("Export PNG", p.getFileName() + " exists. Replace it?")) {
                remember(fc);
                return new PngRequest(p, new ExportOptions(scale.getNumber().doubleValue(), bones.isSelected(), wire.isSelected()),
                        bounds.getSelectedIndex() == 1 ? FrameView.Bounds.FIT : FrameView.Bounds.PICTURE);
            }
        }
    }

    @Override
    public AnimationRequest exportAnimation(AnimationRequest d, List<String> poseChoices, String clipSummary) {
        return AnimationExportDialog.ask(parent, d, poseChoices, clipSummary);
    }

    @Override
    public EngineRequest exportForEngines(EngineRequest defaults, List<String> clipChoices) {
        return new EngineExportDialog(parent, defaults, clipChoices).ask();
    }

    @Override
    public SaveChoice unsavedChanges(String documentName, String action) {
        Object[] options = {"Save", "Don't Save", "Cancel"};
        int r = JOptionPane.showOptionDialog(parent, "Save the changes to " + documentName + " before " + action + "?",
                "Unsaved changes", JOptionPane.YES_NO_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE, null, options, options[0]);
        return switch (r) {
            case 0 -> SaveChoice.SAVE;
            case 1 -> SaveChoice.DISCARD;
            default -> SaveChoice.CANCEL;
        };
    }

    @Override
    public boolean confirm(String title, String question) {
        return JOptionPane.showConfirmDialog(parent, question, title, JOptionPane.YES_NO_OPTION) == JOptionPane.YES_OPTION;
    }

    @Override
    public String askText(String title, String question, String initial) {
        Object r = JOptionPane.showInputDialog(parent, question, title, JOptionPane.QUESTION_MESSAGE, null, null, initial);
        return r == null ? null : r.toString();
    }

    @Override
    public void inform(String title, String message) {
        JOptionPane.showMessageDialog(parent, message, title, JOptionPane.INFORMATION_MESSAGE);
    }

    @Override
    public org.posegen.picture.FlatBackground.Result removeBackground(java.awt.image.BufferedImage picture, String name) {
        return BackgroundDialog.ask(parent, picture, name);
    }

    private JFileChooser chooser(String title, FileKind kind) {
        JFileChooser fc = new JFileChooser(lastFolder);
        fc.setDialogTitle(title);
        if (kind == FileKind.FOLDER) {
            fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        } else {
            fc.setFileFilter(new FileNameExtensionFilter(kind.description, kind.extensions));
        }
        return fc;
    }

    private void remember(JFileChooser fc) {
        File f = fc.getSelectedFile();
        lastFolder = f.isDirectory() ? f : f.getParentFile();
    }

    /** Adds the kind's extension when the name has none of its extensions. */
    static Path withExtension(Path p, FileKind kind) {
        if (kind.extensions.length == 0) {
            return p;
        }
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        for (String e : kind.extensions) {
            if (n.endsWith("." + e)) {
                return p;
            }
        }
        return p.resolveSibling(p.getFileName() + "." + kind.extensions[0]);
    }

    static JPanel form() {
        return new JPanel(new GridBagLayout());
    }

    static void row(JPanel p, int y, String label, JComponent field) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = y;
        c.insets = new Insets(3, 4, 3, 4);
        c.anchor = GridBagConstraints.WEST;
        if (label != null) {
            c.gridx = 0;
            p.add(new JLabel(label), c);
        }
        c.gridx = 1;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        p.add(field, c);
    }

    private static String wrap(String s) {
        return s.length() < 90 ? s : "<html><body style='width: 420px'>" + escape(s).replace("\n", "<br>") + "</body></html>";
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    private static String lower(String s) {
        return s.isEmpty() ? s : Character.toLowerCase(s.charAt(0)) + s.substring(1);
    }

    private static String capitalise(String s) {
        return s.isEmpty() ? s : Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }
}
