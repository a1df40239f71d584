package org.posegen.editor.ui;

/** Reading the numbers users type into the editor's prompts ("3", "2,5", "12°"). */
final class Numbers {
    private Numbers() {
    }

    /**
     * A positive finite number from what the user typed; a comma is read as a decimal point and a
     * degree sign is ignored.
     *
     * @param what what the number is, for the message
     * @throws IllegalArgumentException naming {@code what} and the text when it is not one
     */
    static double positive(String s, String what) {
        try {
            double v = Double.parseDouble(s.strip().replace(',', '.').replace("°", ""));
            if (!(v > 0) || Double.isInfinite(v)) {
                throw new IllegalArgumentException("the " + what + " must be a positive number, got " + s);
            }
            return v;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("the " + what + " must be a number, got '" + s + "'", e);
        }
    }
}
