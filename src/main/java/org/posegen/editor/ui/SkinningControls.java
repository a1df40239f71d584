package org.posegen.editor.ui;

import java.awt.Component;
import java.awt.Dimension;
import java.util.Locale;

import javax.swing.Box;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JSpinner;
import javax.swing.JToolBar;
import javax.swing.SpinnerNumberModel;

import org.posegen.editor.EditorSession;
import org.posegen.skinning.BlendMode;
import org.posegen.skinning.SkinningMethod;

/**
 * The toolbar's skinning controls: the method and blend lists (driven by the enums
 * {@link SkinningMethod} and {@link BlendMode}) and the sigma field, kept in step with the
 * document's settings and with the Skinning menu's radio items. The lists take no keyboard focus
 * and ignore typed letters, so a shortcut such as B never picks "Binary" and re-binds the picture.
 * Runs on the event thread.
 */
final class SkinningControls {
    private final EditorSession model;
    private final Commands commands;
    private final ActionRegistry actions;
    private final JComboBox<SkinningMethod> method = enumBox(SkinningMethod.GAUSSIAN, SkinningMethod.CONTOUR, SkinningMethod.BINARY);
    private final SpinnerNumberModel sigmaModel = new SpinnerNumberModel(25.0, 0.5, 2000.0, 1.0);
    private final JSpinner sigma = new JSpinner(sigmaModel);
    private final JComboBox<BlendMode> blend = enumBox(BlendMode.values());
    private boolean updating;

    SkinningControls(Commands commands, ActionRegistry actions) {
        this.model = commands.model();
        this.commands = commands;
        this.actions = actions;
    }

    /** Binds with the method and sigma shown (the rig's default sigma when the field was not changed). */
    void autoSkinning() {
        SkinningMethod m = (SkinningMethod) method.getSelectedItem();
        double s = sigmaModel.getNumber().doubleValue();
        boolean untouched = Double.isNaN(model.settings().sigma())
                && Math.abs(s - model.settings().effectiveSigma(model.mesh())) < 0.05;
        commands.skinning().autoSkinning(m, untouched ? Double.NaN : s);
    }

    /** Picks a skinning method; picking one binds. */
    void chooseMethod(SkinningMethod m) {
        if (method.getSelectedItem() != m) {
            method.setSelectedItem(m); // its listener runs Auto skinning
        } else {
            autoSkinning();
        }
    }

    /** Picks the blending. */
    void chooseBlend(BlendMode b) {
        if (blend.getSelectedItem() != b) {
            blend.setSelectedItem(b); // its listener applies it
        } else {
            commands.skinning().setBlend(b);
        }
    }

    /** Asks for a sigma and binds with it (Gaussian). */
    void askSigma() {
        String s = commands.prompts().askText("Gaussian sigma", "Sigma in pixels (how far a bone's influence reaches):",
                Commands.degrees(model.settings().effectiveSigma(model.mesh())));
        if (s != null) {
            sigmaModel.setValue(Numbers.positive(s, "sigma"));
            method.setSelectedItem(SkinningMethod.GAUSSIAN);
            autoSkinning();
        }
    }

    /** Shows the document's settings (after an undo, a project opened, a rig loaded). */
    void update() {
        updating = true;
        try {
            method.setSelectedItem(model.settings().method());
            sigmaModel.setValue(Math.round(model.settings().effectiveSigma(model.mesh()) * 10) / 10.0);
            sigma.setEnabled(model.settings().method() != SkinningMethod.BINARY);
            blend.setSelectedItem(model.settings().blend());
            showInMenu();
        } finally {
            updating = false;
        }
    }

    private void showInMenu() {
        for (SkinningMethod m : SkinningMethod.values()) {
            actions.get("skin." + m.id()).setSelected(m == method.getSelectedItem());
        }
        for (BlendMode b : BlendMode.values()) {
            actions.get("skin." + b.id()).setSelected(b == blend.getSelectedItem());
        }
    }

    /** Adds the method list, the sigma field and the blend list to a toolbar. */
    void addTo(JToolBar t) {
        method.setName("skin.method");
        method.setToolTipText("<html>Gaussian: each vertex follows nearby bones, blended smoothly<br>"
                + "Contour: the same, with distances measured inside the picture (arms do not pull the body)<br>"
                + "Binary: each vertex follows its nearest bone only</html>");
        method.setMaximumSize(method.getPreferredSize());
        method.addActionListener(e -> {
            showInMenu();
            if (!updating) {
                actions.get("skin.auto").perform();
            }
        });
        t.add(method);
        t.add(Box.createHorizontalStrut(6));
        JLabel sl = new JLabel("σ");
        sl.setToolTipText("Gaussian sigma in pixels: how far a bone's influence reaches");
        t.add(sl);
        t.add(Box.createHorizontalStrut(3));
        sigma.setName("skin.sigma");
        sigma.setEditor(new JSpinner.NumberEditor(sigma, "0.0"));
        sigma.setToolTipText(sl.getToolTipText() + " (press Enter or Auto skinning to apply)");
        Dimension d = sigma.getPreferredSize();
        sigma.setMaximumSize(new Dimension(80, d.height));
        sigma.setPreferredSize(new Dimension(80, d.height));
        sigma.addChangeListener(e -> {
            if (!updating) {
                actions.get("skin.auto").perform();
            }
        });
        t.add(sigma);
        t.add(Box.createHorizontalStrut(6));
        blend.setName("skin.blend");
        blend.setToolTipText("<html>How a vertex follows several bones:<br>Linear: blend their motions (the thesis; bent joints shrink)<br>"
                + "Rigid: blend their rotations (bent joints turn and keep their area)</html>");
        blend.setMaximumSize(blend.getPreferredSize());
        blend.addActionListener(e -> {
            showInMenu();
            if (!updating) {
                new EditorAction("Blending", null, null, null, commands.prompts(),
                        () -> commands.skinning().setBlend((BlendMode) blend.getSelectedItem())).perform();
            }
        });
        t.add(blend);
    }

    /**
     * A list of enum values, each shown by its id with a capital first letter ("Gaussian", "Rigid");
     * it takes no keyboard focus and no typed letters.
     */
    @SafeVarargs
    private static <E extends Enum<E>> JComboBox<E> enumBox(E... values) {
        JComboBox<E> box = new JComboBox<>(values);
        box.setRenderer(new DefaultListCellRenderer() {
            @Override
            public Component getListCellRendererComponent(JList<?> list, Object value, int index, boolean selected, boolean focus) {
                return super.getListCellRendererComponent(list, label((Enum<?>) value), index, selected, focus);
            }
        });
        box.setFocusable(false);
        box.setKeySelectionManager((key, model) -> -1);
        return box;
    }

    private static String label(Enum<?> e) {
        String n = e == null ? "" : e.name().toLowerCase(Locale.ROOT);
        return n.isEmpty() ? n : Character.toUpperCase(n.charAt(0)) + n.substring(1);
    }
}
