package org.posegen.io;

import java.nio.file.Path;

/**
 * Bad input or an unwritable output: the message names the file and says what is wrong in one line,
 * fit to show a user as it is.
 */
public final class InputException extends RuntimeException {
    private final Path file;
    private final String problem;

    /** Longest problem text kept (a message quoting a hostile file's content stays one readable line). */
    static final int MAX_PROBLEM = 400;

    public InputException(Path file, String problem) {
        super(printable(String.valueOf(file), 4096) + ": " + printable(problem, MAX_PROBLEM));
        this.file = file;
        this.problem = printable(problem, MAX_PROBLEM);
    }

    public InputException(Path file, String problem, Throwable cause) {
        super(printable(String.valueOf(file), 4096) + ": " + printable(problem, MAX_PROBLEM), cause);
        this.file = file;
        this.problem = printable(problem, MAX_PROBLEM);
    }

    /**
     * The text with control and invisible formatting characters (line breaks, NUL, text-direction
     * overrides) written as backslash-u escapes, cut to {@code max} characters: quoted file content can
     * neither break the line nor reorder what the terminal shows.
     */
    static String printable(String s, int max) {
        if (s == null) {
            return "";
        }
        StringBuilder b = new StringBuilder(Math.min(s.length(), max + 8));
        for (int i = 0; i < s.length() && b.length() < max; i++) {
            char c = s.charAt(i);
            int t = Character.getType(c);
            if (Character.isISOControl(c) || t == Character.FORMAT || t == Character.LINE_SEPARATOR
                    || t == Character.PARAGRAPH_SEPARATOR) {
                b.append(String.format("\\u%04X", (int) c));
            } else {
                b.append(c);
            }
        }
        if (b.length() >= max && b.length() < s.length()) {
            b.setLength(max - 3);
            b.append("...");
        }
        return b.toString();
    }

    /** What is wrong with the file, as the message says it after the file's name. */
    public String problem() {
        return problem;
    }

    /** The file at fault. */
    public Path file() {
        return file;
    }
}
