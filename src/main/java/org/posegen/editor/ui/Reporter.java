package org.posegen.editor.ui;

/** Tells the user that something failed. */
@FunctionalInterface
public interface Reporter {
    /**
     * Reports a failure of an operation.
     *
     * @param what  the operation, e.g. "Import picture"
     * @param error what went wrong; its message is shown (bad input names the file)
     */
    void failed(String what, Throwable error);
}
