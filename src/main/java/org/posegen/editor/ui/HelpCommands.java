package org.posegen.editor.ui;

/** The Help menu's commands. Runs on the event thread. */
final class HelpCommands {
    private final Commands c;
    private ActionRegistry actions;

    HelpCommands(Commands c) {
        this.c = c;
    }

    /** The actions Quick Start describes (set once the window has made them). */
    void setActions(ActionRegistry a) {
        this.actions = a;
    }

    /** Shows the quick start, written from the action table ({@link QuickStart}). */
    void quickStart() {
        c.prompts().inform("Quick start", QuickStart.text(actions));
    }

    void about() {
        c.prompts().inform("About Posegen", "Posegen 0.1\nSkeleton-based posing and animation of flat 2D character pictures.\n"
                + "OpenGL: " + org.posegen.render.GlSupport.description());
    }
}
