package org.posegen.editor.ui;

import java.awt.image.BufferedImage;

import org.posegen.editor.EditorSession;
import org.posegen.editor.PictureBounds;
import org.posegen.io.Home;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skeleton.SkeletonException;
import org.posegen.skeleton.fit.FitException;

/**
 * The Skeleton menu's commands and the bone panel's: add, delete and rename bones, walk the
 * selection, fit or place the biped, and a bone's reach and draw order. Runs on the event thread.
 */
final class SkeletonCommands {
    private final Commands c;

    SkeletonCommands(Commands c) {
        this.c = c;
    }

    private EditorSession model() {
        return c.model();
    }

    /** Places the default biped over the picture's opaque area again. */
    void placeBiped() {
        SkeletonData template = RigIO.read(Home.defaultRig());
        BufferedImage fittedTo = PictureIO.read(Home.defaultPicture());
        double[] box = PictureBounds.opaqueBox(fittedTo);
        model().rigOperations().placeRig(template, box, "Place biped over picture");
        c.setTool(c.moveTool);
    }

    /** Fits the biped to the picture again (one undo step); a picture the fit refuses gets a dialog saying why. */
    void autoFit() {
        c.view().cancelGesture();
        try {
            model().rigOperations().autoFit();
        } catch (FitException e) {
            c.prompts().inform("Auto-fit", "The skeleton cannot be fitted to this picture: " + e.getMessage() + (!e.shape() ? "."
                    : ". Fit it by hand: drag its yellow points onto the character (Skeleton ▸ Place Biped Over Picture"
                    + " starts it over the whole character)."));
            return;
        }
        c.setTool(c.moveTool);
    }

    void addBone() {
        if (model().selectedBone() < 0) {
            throw new IllegalStateException("select the bone the new bone should hang from first");
        }
        model().rigOperations().addBone();
        c.setTool(c.moveTool);
        c.status("Added " + model().rig().bone(model().selectedBone()).name() + ": drag its end control point into place");
    }

    void deleteBone() {
        int b = model().selectedBone();
        if (b < 0) {
            throw new IllegalStateException("select the bone to delete first");
        }
        String name = model().rig().bone(b).name();
        model().rigOperations().deleteBone(b);
        c.setTool(c.moveTool);
        c.status("Deleted " + name);
    }

    void renameBone() {
        int b = model().selectedBone();
        if (b < 0) {
            throw new IllegalStateException("select the bone to rename first");
        }
        String old = model().rig().bone(b).name();
        String n = c.prompts().askText("Rename bone", "New name for " + old + ":", old);
        if (n != null) {
            renameBone(b, n);
        }
    }

    void renameBone(int b, String name) {
        try {
            model().rigOperations().renameBone(b, name);
        } catch (SkeletonException e) {
            c.prompts().failed("Rename bone", e);
        }
    }

    /** Selects the bone after the selected one, wrapping around. */
    void selectNext() {
        c.selectBone((model().selectedBone() + 1) % model().rig().boneCount());
    }

    /** Selects the bone before the selected one, wrapping around. */
    void selectPrevious() {
        int b = model().selectedBone();
        c.selectBone(b <= 0 ? model().rig().boneCount() - 1 : b - 1);
    }

    /** Ends any gesture and clears the selection. */
    void deselect() {
        c.view().cancelGesture();
        c.selectBone(-1);
    }

    void setReach(int bone, double reach) {
        model().rigOperations().setBoneReach(bone, reach);
        c.status("Reach of " + model().rig().bone(bone).name() + " set; binding again…");
    }

    void setOrder(int bone, int order) {
        model().rigOperations().setBoneOrder(bone, order);
    }
}
