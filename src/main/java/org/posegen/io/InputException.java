package org.posegen.io;

import java.nio.file.Path;

/**
 * Bad input or an unwritable output: the message names the file and says what is wrong in one line,
 * fit to show a user as it is.
 */
public final class InputException extends RuntimeException {
    private final Path file;

    public InputException(Path file, String problem) {
        super(file + ": " + problem);
        this.file = file;
    }

    public InputException(Path file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
        this.file = file;
    }

    /** The file at fault. */
    public Path file() {
        return file;
    }
}
