package org.posegen.cli;

/** A count with its noun in the right number ("1 part", "19 parts") for the command line's lines. Stateless. */
final class Counted {
    private Counted() {
    }

    /** {@code n} and {@code noun}, with an s unless {@code n} is 1. */
    static String of(long n, String noun) {
        return n + " " + noun + (n == 1 ? "" : "s");
    }
}
