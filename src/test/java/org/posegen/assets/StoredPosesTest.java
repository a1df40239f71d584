package org.posegen.assets;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Iterator;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The stored poses in poses/ parse and only name bones of the default rig. */
class StoredPosesTest {
    @Test
    void storedPosesAreWellFormed() throws IOException {
        ObjectMapper json = new ObjectMapper();
        Set<String> bones = DefaultCharacterTest.PARENTS.keySet();
        for (String name : new String[] {"wave", "walk", "jump", "sit", "cheer"}) {
            Path file = Path.of("poses", name + ".json");
            assertTrue(Files.isRegularFile(file), file + " exists");
            JsonNode pose = json.readTree(file.toFile());
            assertEquals(name, pose.get("name").asText(), "name inside " + file);
            JsonNode angles = pose.get("angles");
            assertTrue(angles.isObject() && angles.size() > 0, file + " lists angles");
            for (Iterator<String> it = angles.fieldNames(); it.hasNext(); ) {
                String bone = it.next();
                assertTrue(bones.contains(bone), file + " names unknown bone " + bone);
                JsonNode a = angles.get(bone);
                assertTrue(a.isNumber(), file + " " + bone + " is a number");
                assertTrue(a.asDouble() >= 0 && a.asDouble() < 360, file + " " + bone + " in [0, 360)");
            }
            assertFalse(angles.has("spine") && Math.abs(angles.get("spine").asDouble() - 90) > 15,
                    file + " keeps the root upright");
        }
    }
}
