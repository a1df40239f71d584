package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.Set;

import org.junit.jupiter.api.Test;

/** The part map picture's colours: one per part, however many parts a rig has. */
class PartMapImageTest {
    @Test
    void everyPartGetsItsOwnOpaqueColour() {
        Set<Integer> seen = new HashSet<>();
        for (int p = 0; p <= Short.MAX_VALUE; p++) {
            int c = PartMapImage.colour(p);
            assertEquals(0xFF, c >>> 24, "opaque");
            assertTrue(seen.add(c), "part " + p + " repeats colour " + Integer.toHexString(c));
        }
    }
}
