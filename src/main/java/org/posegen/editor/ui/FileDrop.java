package org.posegen.editor.ui;

import java.awt.datatransfer.DataFlavor;
import java.io.File;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import javax.swing.TransferHandler;

import org.posegen.io.InputException;
import org.posegen.io.ProjectIO;

/**
 * Files dropped onto the editor window: a PNG or JPEG is imported, a {@code .posegen} project opened
 * (after the question about unsaved changes); anything else is refused with a dialog naming it. A
 * failure is reported like any action's. Runs on the event thread.
 */
final class FileDrop {
    private final Commands commands;
    private final Reporter reporter;

    FileDrop(Commands commands, Reporter reporter) {
        this.commands = commands;
        this.reporter = reporter;
    }

    /** Makes the components accept dropped files. */
    void install(JComponent... targets) {
        TransferHandler h = new TransferHandler() {
            @Override
            public boolean canImport(TransferSupport s) {
                return s.isDataFlavorSupported(DataFlavor.javaFileListFlavor);
            }

            @Override
            public boolean importData(TransferSupport s) {
                List<File> files;
                try {
                    @SuppressWarnings("unchecked")
                    List<File> l = (List<File>) s.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
                    files = l;
                } catch (Exception e) {
                    reporter.failed("Drop files", e);
                    return false;
                }
                if (files.isEmpty()) {
                    return false;
                }
                Path f = files.get(0).toPath();
                SwingUtilities.invokeLater(() -> dropped(f));
                return true;
            }
        };
        for (JComponent c : targets) {
            c.setTransferHandler(h);
        }
    }

    /** Handles a file dropped onto the window. */
    void dropped(Path f) {
        String n = f.getFileName().toString().toLowerCase(Locale.ROOT);
        EditorAction.Body body;
        if (n.endsWith("." + ProjectIO.EXTENSION)) {
            body = () -> {
                if (commands.file().confirmDiscard("opening another project")) {
                    commands.file().openProjectIO(f);
                }
            };
        } else if (n.endsWith(".png") || n.endsWith(".jpg") || n.endsWith(".jpeg")) {
            body = () -> commands.file().importPicture(f);
        } else {
            body = () -> {
                throw new InputException(f, "is not a PNG or JPEG picture or a .posegen project");
            };
        }
        new EditorAction("Open dropped file", null, null, null, reporter, body).perform();
    }
}
