package org.posegen.editor;

import org.posegen.editor.document.Mode;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.posegen.io.ProjectIO;
import org.posegen.io.InputException;
import org.posegen.io.Json;
import org.posegen.skinning.SkinningMethod;

class ProjectIOTest extends PoseDocumentTestBase {
    private Path write(String name, String json) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, json, StandardCharsets.UTF_8);
        return f;
    }

    @Test
    void roundTripKeepsRigSettingsAndPose() throws Exception {
        model.rigOperations().setSkinning(model.settings().withMethod(SkinningMethod.BINARY).withSigma(17.5));
        model.posing().rotateBone(model.rig().indexOf("upper_arm_r"), Math.toRadians(40), false);
        model.posing().rotateBone(model.rig().indexOf("head"), Math.toRadians(-12.25), false);
        model.setMode(Mode.FIT);
        model.gestures().beginBoneMove(model.rig().indexOf("hip_l"));
        model.gestures().dragBoneBy(-3.5, 2);
        model.gestures().endGesture();
        double[] rotations = model.pose().toArray();
        Path sub = Files.createDirectories(dir.resolve("projects"));
        Path file = sub.resolve("hero.posegen");
        model.loader().saveProject(file);

        JsonNode root = Json.read(file);
        assertEquals("../biped.png", root.get("picture").asText(), "relative to the project's folder");
        assertEquals(1, root.get("posegen").asInt());

        EditorSession other = new EditorSession(thread, TestDocuments.biped(Files.createDirectories(dir.resolve("x"))), Mode.FIT);
        try {
            other.loader().openProject(file);
            assertEquals(model.rig().boneCount(), other.rig().boneCount());
            for (int b = 0; b < model.rig().boneCount(); b++) {
                assertEquals(model.rig().bone(b), other.rig().bone(b), "bone " + b);
            }
            assertEquals(model.settings(), other.settings());
            double[] r = other.pose().toArray();
            for (int b = 0; b < r.length; b++) {
                assertEquals(rotations[b], r[b], 1e-4, "rotation of bone " + b);
            }
            assertEquals(dir.resolve("biped.png").toAbsolutePath().normalize(), other.document().picturePath());
            assertEquals(Mode.POSE, other.mode());
            assertFalse(other.isDirty());
            assertFalse(other.canUndo());
            assertEquals(file.toAbsolutePath(), other.projectFile());

            // Saving again gives the same file: nothing drifts.
            Path again = sub.resolve("again.posegen");
            other.loader().saveProject(again);
            String a = Files.readString(file).replace("\"hero\"", "\"again\"");
            assertEquals(a, Files.readString(again));
        } finally {
            other.close();
        }
    }

    @Test
    void savingLeavesNoTemporaryFiles() throws Exception {
        model.loader().saveProject(dir.resolve("a.posegen"));
        model.loader().saveProject(dir.resolve("a.posegen"));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(0, s.filter(p -> p.getFileName().toString().endsWith(".tmp")).count());
        }
    }

    @Test
    void malformedProjectsNameTheFileAndTheProblem() throws Exception {
        model.loader().saveProject(dir.resolve("good.posegen"));
        String good = Files.readString(dir.resolve("good.posegen"));
        String[][] cases = {
                {"notjson.posegen", "{ this is not json", "malformed JSON at line 1"},
                {"array.posegen", "[1, 2]", "a project must be a JSON object"},
                {"version.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 7"), "format version 1"},
                {"nopicture.posegen", good.replace("\"picture\"", "\"pictur\""), "unknown field \"pictur\""},
                {"method.posegen", good.replace("\"gaussian\"", "\"fuzzy\""), "unknown skinning method 'fuzzy'"},
                {"sigma.posegen", good.replace("\"sigma\" : null", "\"sigma\" : -3"), "\"sigma\" must be between"},
                {"bone.posegen", good.replace("\"angles\" : {", "\"angles\" : {\"tail\" : 3.0,"), "bone 'tail'"},
                {"rig.posegen", good.replace("\"parent\" : \"spine\"", "\"parent\" : \"nobody\""), "parent 'nobody'"},
                {"unsurebone.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"tail\", \"at\" : \"end\", \"point\" : [1, 2]}]"),
                        "unsure[0]: \"bone\" must name a bone of the project's rig"},
                {"unsureat.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"head\", \"at\" : \"middle\", \"point\" : [1, 2]}]"),
                        "\"at\" must be end or start"},
                {"unsurepoint.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"head\", \"at\" : \"end\", \"point\" : [1e999, 2]}]"),
                        "\"point\" must be finite"},
                {"unsuretwice.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"head\", \"at\" : \"end\", \"point\" : [1, 2]},"
                        + " {\"bone\" : \"head\", \"at\" : \"end\", \"point\" : [3, 4]}]"), "unsure[1]: the end of 'head' is listed twice (also unsure[0])"},
                {"unsureelbow.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"upper_arm_l\", \"at\" : \"end\", \"point\" : [1, 2]},"
                        + " {\"bone\" : \"lower_arm_l\", \"at\" : \"start\", \"point\" : [3, 4]}]"),
                        "unsure[1]: the start of 'lower_arm_l' is listed twice (also unsure[0] as the end of 'upper_arm_l', the same joint)"},
                {"unsurefar.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : [{\"bone\" : \"head\", \"at\" : \"end\", \"point\" : [1e300, -1e300]}]"),
                        "unsure[0]: \"point\" must be finite numbers within 1000000 pixels"},
                {"unsurelist.posegen", good.replace("\"posegen\" : 1", "\"posegen\" : 1, \"unsure\" : 5"), "\"unsure\" must be a list"},
        };
        for (String[] c : cases) {
            Path f = write(c[0], c[1]);
            InputException e = assertThrows(InputException.class, () -> model.loader().openProject(f), c[0]);
            assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
            assertTrue(e.getMessage().contains(c[2]), c[0] + ": " + e.getMessage());
        }
        assertEquals(dir.resolve("good.posegen").toAbsolutePath(), model.projectFile(), "a failed open changes nothing");
        assertFalse(model.isDirty());
    }

    @Test
    void aMissingPictureIsReportedWithBothFiles() throws Exception {
        Path f = dir.resolve("p.posegen");
        model.loader().saveProject(f);
        Files.writeString(f, Files.readString(f).replace("biped.png", "gone.png"));
        InputException e = assertThrows(InputException.class, () -> model.loader().openProject(f));
        assertTrue(e.getMessage().contains("p.posegen"), e.getMessage());
        assertTrue(e.getMessage().contains("gone.png: no such file"), e.getMessage());
        assertEquals(TestDocuments.W, model.picture().getWidth());
    }
}
