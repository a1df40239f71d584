package org.posegen.editor.ui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.Locale;

import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.SpinnerNumberModel;
import javax.swing.UIManager;

import org.posegen.editor.Change;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.skeleton.BoneData;

/**
 * The properties panel on the right: the list of bones, and for the selected bone its name
 * (editable: renames), parent, length and angle (editable: turns the bone to a typed angle).
 * Further sections (skinning reach, draw order, blending) can be added with {@link #addSection}.
 */
final class BonePanel extends JPanel {
    private final EditorSession model;
    private final Commands commands;
    private final DefaultListModel<String> names = new DefaultListModel<>();
    private final BoneList list = new BoneList(names);
    private final JTextField name = new JTextField(12);
    private final JLabel parent = new JLabel();
    private final JLabel length = new JLabel();
    private final JLabel local = new JLabel();
    private final SpinnerNumberModel angleModel = new SpinnerNumberModel(0.0, -1080.0, 1080.0, 1.0);
    private final JSpinner angle = new JSpinner(angleModel);
    private final SpinnerNumberModel reachModel = new SpinnerNumberModel(1.0, 0.1, 20.0, 0.1);
    private final JSpinner reach = new JSpinner(reachModel);
    private final SpinnerNumberModel orderModel = new SpinnerNumberModel(0, -999, 999, 1);
    private final JSpinner order = new JSpinner(orderModel);
    private final JPanel sections = new JPanel();
    private final JPanel details;
    private boolean updating;

    BonePanel(EditorSession model, Commands commands, javax.swing.Action addBone, javax.swing.Action deleteBone) {
        super(new BorderLayout(0, 6));
        this.model = model;
        this.commands = commands;
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        setPreferredSize(new Dimension(230, 400));

        JLabel title = new JLabel("Bones");
        title.putClientProperty("FlatLaf.styleClass", "h4");
        list.setName("bones.list");
        list.setVisibleRowCount(12);
        list.addListSelectionListener(e -> {
            if (!updating && !e.getValueIsAdjusting()) {
                commands.selectBone(list.getSelectedIndex());
            }
        });
        JPanel top = new JPanel(new BorderLayout(0, 4));
        top.add(title, BorderLayout.NORTH);
        top.add(list.inScrollPane(), BorderLayout.CENTER);
        add(top, BorderLayout.CENTER);

        details = new JPanel(new GridBagLayout());
        details.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(6, 0, 0, 0)));
        name.setName("bone.name");
        name.setToolTipText("Type a new name and press Enter to rename the bone");
        name.addActionListener(e -> commitName());
        name.addFocusListener(new java.awt.event.FocusAdapter() {
            @Override
            public void focusLost(java.awt.event.FocusEvent e) {
                commitName();
            }
        });
        angle.setName("bone.angle");
        angle.setToolTipText("Screen angle in degrees (0 right, 90 up); type one and press Enter to turn the bone");
        JSpinner.NumberEditor ed = new JSpinner.NumberEditor(angle, "0.0");
        angle.setEditor(ed);
        angle.addChangeListener(e -> {
            if (!updating && model.selectedBone() >= 0) {
                double v = angleModel.getNumber().doubleValue();
                commands.pose().setAngle(model.selectedBone(), v);
            }
        });
        reach.setName("bone.reach");
        reach.setEditor(new JSpinner.NumberEditor(reach, "0.0#"));
        reach.setToolTipText("How far the bone's skinning influence reaches, times sigma (1 = normal; the torso can reach further than a hand)");
        reach.addChangeListener(e -> {
            if (!updating && model.selectedBone() >= 0) {
                commands.skeleton().setReach(model.selectedBone(), reachModel.getNumber().doubleValue());
            }
        });
        order.setName("bone.order");
        order.setToolTipText("Draw order: where parts overlap, the bone with the larger number is drawn in front");
        order.addChangeListener(e -> {
            if (!updating && model.selectedBone() >= 0) {
                commands.skeleton().setOrder(model.selectedBone(), orderModel.getNumber().intValue());
            }
        });
        int y = 0;
        row(details, y++, "Name", name);
        row(details, y++, "Parent", parent);
        row(details, y++, "Length", length);
        row(details, y++, "Angle", angle);
        row(details, y++, "Turned", local);
        row(details, y++, "Reach", reach);
        row(details, y++, "Draw order", order);
        JPanel buttons = new JPanel(new java.awt.GridLayout(1, 2, 4, 0));
        JButton add = new JButton(addBone);
        add.setText("Add child");
        add.setIcon(null);
        JButton del = new JButton(deleteBone);
        del.setText("Delete");
        del.setIcon(null);
        buttons.add(add);
        buttons.add(del);
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = y;
        c.gridwidth = 2;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.insets = new Insets(6, 0, 0, 0);
        details.add(buttons, c);

        sections.setLayout(new BoxLayout(sections, BoxLayout.Y_AXIS));
        JPanel south = new JPanel(new BorderLayout());
        south.add(details, BorderLayout.NORTH);
        south.add(sections, BorderLayout.CENTER);
        add(south, BorderLayout.SOUTH);

        model.addListener(ch -> {
            if (ch.contains(Change.RIG)) {
                refillNames();
                refresh();
            } else if (ch.contains(Change.SELECTION) || ch.contains(Change.POSE) || ch.contains(Change.MODE)) {
                refresh();
            }
        });
        refillNames();
        refresh();
    }

    /** The weight brush's settings: mode, radius and strength. */
    static JComponent brushSection(org.posegen.editor.tools.WeightBrushTool.Settings s, Runnable changed) {
        JPanel p = new JPanel(new GridBagLayout());
        javax.swing.JComboBox<String> mode = new javax.swing.JComboBox<>(new String[]{"Add", "Erase", "Smooth"});
        mode.setName("brush.mode");
        mode.addActionListener(e -> {
            s.setMode(org.posegen.skinning.WeightBrush.Mode.values()[mode.getSelectedIndex()]);
            changed.run();
        });
        SpinnerNumberModel radius = new SpinnerNumberModel(s.radiusPx(), 2.0, 400.0, 2.0);
        JSpinner rs = new JSpinner(radius);
        rs.setName("brush.radius");
        rs.setToolTipText("Brush radius in screen pixels");
        radius.addChangeListener(e -> {
            s.setRadiusPx(radius.getNumber().doubleValue());
            changed.run();
        });
        javax.swing.JSlider strength = new javax.swing.JSlider(0, 100, (int) Math.round(s.strength() * 100));
        strength.setName("brush.strength");
        strength.setToolTipText("How much one dab changes a weight");
        strength.addChangeListener(e -> {
            s.setStrength(strength.getValue() / 100.0);
            changed.run();
        });
        row(p, 0, "Mode", mode);
        row(p, 1, "Radius", rs);
        row(p, 2, "Strength", strength);
        return p;
    }

    /** Adds a titled section below the bone's properties (for later tools: reach, draw order, weights). */
    void addSection(String title, JComponent content) {
        JPanel p = new JPanel(new BorderLayout());
        p.setBorder(BorderFactory.createTitledBorder(title));
        p.add(content, BorderLayout.CENTER);
        sections.add(p);
        sections.add(Box.createVerticalStrut(4));
        revalidate();
    }

    private void commitName() {
        int b = model.selectedBone();
        if (updating || b < 0 || name.getText().strip().equals(model.rig().bone(b).name())) {
            return;
        }
        commands.skeleton().renameBone(b, name.getText());
        refresh();
    }

    private void refillNames() {
        updating = true;
        try {
            names.clear();
            for (BoneData d : model.rig().bones()) {
                names.addElement(d.name());
            }
        } finally {
            updating = false;
        }
    }

    private void refresh() {
        updating = true;
        try {
            int b = model.selectedBone();
            if (names.size() != model.rig().boneCount()) {
                refillNames();
                updating = true;
            }
            if (b < 0) {
                list.clearSelection();
            } else if (list.getSelectedIndex() != b) {
                list.setSelectedIndex(b);
                list.ensureIndexIsVisible(b);
            }
            boolean has = b >= 0;
            name.setEnabled(has);
            angle.setEnabled(has);
            reach.setEnabled(has);
            order.setEnabled(has);
            if (!has) {
                angleModel.setValue(0.0);
                name.setText("");
                parent.setText("–");
                length.setText("–");
                local.setText("–");
                return;
            }
            BoneData d = model.rig().bone(b);
            reachModel.setValue(d.reach());
            orderModel.setValue(d.order());
            if (!name.hasFocus()) {
                name.setText(d.name());
            }
            parent.setText(d.parent() < 0 ? "none (root)" : model.rig().bone(d.parent()).name());
            length.setText(String.format(Locale.ROOT, "%.1f px", d.length()));
            double deg = Math.toDegrees(model.display().angle(b));
            angleModel.setValue(Math.round(deg * 10) / 10.0);
            double turned = model.mode() == Mode.FIT ? 0 : Math.toDegrees(model.gestures().shownRotation(b));
            local.setText(String.format(Locale.ROOT, "%.1f° from rest", turned));
        } finally {
            updating = false;
        }
    }

    private static void row(JPanel p, int y, String label, JComponent field) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = y;
        c.gridx = 0;
        c.insets = new Insets(2, 0, 2, 6);
        c.anchor = GridBagConstraints.WEST;
        p.add(new JLabel(label), c);
        c.gridx = 1;
        c.weightx = 1;
        c.fill = GridBagConstraints.HORIZONTAL;
        p.add(field, c);
    }
}
