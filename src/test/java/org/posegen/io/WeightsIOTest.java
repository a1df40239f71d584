package org.posegen.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Test;
import org.posegen.mesh.CanvasBuilder;
import org.posegen.mesh.CanvasMesh;
import org.posegen.skeleton.BoneData;
import org.posegen.skeleton.BoneSpec;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningService;
import org.posegen.skinning.Weights;
import org.posegen.testutil.TestRigs;

class WeightsIOTest {
    private final Path file = Path.of("character.posegen");
    private final SkeletonData rig = TestRigs.biped();
    private final CanvasMesh mesh = CanvasBuilder.build(400, 500, 8, null);
    private final Weights weights = SkinningService.gaussian(mesh, rig, 20);

    @Test
    void roundTripGivesTheSameFloats() throws Exception {
        ObjectNode json = WeightsIO.toJson(weights, rig, mesh);
        String text = Json.mapper().writeValueAsString(json);
        JsonNode back = Json.mapper().readTree(text);
        Weights read = WeightsIO.fromJson(file, back, rig, mesh);
        assertArrayEquals(weights.values(), read.values());
        int dense = weights.values().length * 4;
        assertTrue(text.length() < dense, "smaller than the dense floats: " + text.length() + " vs " + dense);
    }

    @Test
    void bonesAreMatchedByName() {
        ObjectNode json = WeightsIO.toJson(weights, rig, mesh);
        // the same bones in reverse file order (parents by name, so any order is a valid rig)
        List<BoneSpec> specs = new ArrayList<>();
        for (BoneData b : rig.bones()) {
            specs.add(new BoneSpec(b.name(), b.parent() < 0 ? null : rig.bone(b.parent()).name(),
                    b.startX(), b.startY(), b.endX(), b.endY()));
        }
        Collections.reverse(specs);
        SkeletonData reversed = SkeletonData.of("biped", specs);
        Weights read = WeightsIO.fromJson(file, json, reversed, mesh);
        for (int v = 0; v < mesh.vertexCount(); v++) {
            for (int b = 0; b < rig.boneCount(); b++) {
                assertTrue(weights.get(v, b) == read.get(v, reversed.indexOf(rig.bone(b).name())));
            }
        }
    }

    @Test
    void anotherCanvasOrRigIsRefusedWithTheReason() {
        ObjectNode json = WeightsIO.toJson(weights, rig, mesh);
        CanvasMesh finer = CanvasBuilder.build(400, 500, 4, null);
        InputException e = assertThrows(InputException.class, () -> WeightsIO.fromJson(file, json, rig, finer));
        assertTrue(e.getMessage().contains("vertices"), e.getMessage());
        List<BoneData> renamed = new ArrayList<>(rig.bones());
        BoneData b = renamed.get(3);
        renamed.set(3, new BoneData("collarbone", b.parent(), b.startX(), b.startY(), b.endX(), b.endY(), b.reach(), b.order()));
        SkeletonData other = rig.withBones(renamed);
        e = assertThrows(InputException.class, () -> WeightsIO.fromJson(file, json, other, mesh));
        assertTrue(e.getMessage().contains("shoulder_l"), e.getMessage());
    }

    @Test
    void damagedDataIsRefused() {
        ObjectNode json = WeightsIO.toJson(weights, rig, mesh);
        String data = json.get("data").asText();
        json.put("data", data.substring(0, data.length() / 2));
        assertThrows(InputException.class, () -> WeightsIO.fromJson(file, json, rig, mesh));
        json.put("data", "not base64 !!");
        assertThrows(InputException.class, () -> WeightsIO.fromJson(file, json, rig, mesh));
        json.put("data", data);
        json.put("encoding", "dense-f64");
        assertThrows(InputException.class, () -> WeightsIO.fromJson(file, json, rig, mesh));
    }
}
