package org.posegen.parts;

import static org.junit.jupiter.api.Assertions.assertAll;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.function.Executable;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.posegen.render.GlSupport;
import org.posegen.render.OffscreenRenderer;
import org.posegen.scene.RiggedCharacter;
import org.posegen.testutil.GlTestSupport;

/**
 * Issue 12's tests on every figure the project ships ({@link PartFigures}): the part map covers every
 * opaque pixel exactly once in connected parts; left and right are never swapped; the cut never
 * opens a joint within its blend band; inpainted pixels never leave the lower part's silhouette; a
 * project with parts saves and reopens the same; and, through a real offscreen OpenGL context, the
 * rest pose with parts reproduces the picture (mean difference under 1 level) and with the parts off
 * the render is as without them. Each figure is cut once and checked for all properties (each
 * failure reported); without a display the GL properties are skipped after the others passed.
 */
class PartStructureTest {
    /** The structural properties, named in {@link #KNOWN_FAILURES}. */
    enum Property {
        COVERAGE, SIDES, BLEND_BAND, INPAINT, PROJECT, REST_RENDER, PARTS_OFF
    }

    /**
     * Figures on which a property fails because of code outside this test's reach (by figure, the
     * property and why): measured and printed, not asserted. Empty means every property is asserted
     * on every figure that runs.
     */
    static final Map<String, Map<Property, String>> KNOWN_FAILURES = knownFailures();

    private static Map<String, Map<Property, String>> knownFailures() {
        return Map.of();
    }

    /**
     * Figures left out entirely, each with its reason (cutting them does not end, so no property can
     * be checked). Empty means every figure of {@link PartFigures} runs.
     */
    static final Map<String, String> NOT_RUN = Map.of();

    private static OffscreenRenderer renderer;

    @AfterAll
    static void close() {
        if (renderer != null) {
            renderer.close();
            renderer = null;
        }
    }

    static Stream<PartFigures.Figure> figures() {
        return PartFigures.all().stream().filter(f -> !NOT_RUN.containsKey(f.name()));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("figures")
    void everyStructuralPropertyHolds(PartFigures.Figure f, @TempDir Path dir) {
        RiggedCharacter c = f.character();
        boolean gl = GlSupport.isAvailable();
        if (gl && renderer == null) {
            renderer = new OffscreenRenderer();
        }
        PartChecks.PlainRender plain = gl ? PartChecks.PlainRender.of(renderer, c) : null; // before any parts exist
        PartedCharacter pc = PartedCharacter.of(c);
        PartMap map = pc.map();
        Map<Property, String> known = KNOWN_FAILURES.getOrDefault(f.name(), Map.of());
        List<Executable> checks = new ArrayList<>();
        add(checks, known, Property.COVERAGE, () -> PartChecks.coversEveryOpaquePixelOnceInConnectedParts(c, pc));
        add(checks, known, Property.SIDES, () -> PartChecks.leftAndRightAreNeverSwapped(map));
        add(checks, known, Property.INPAINT, () -> PartChecks.inpaintedPixelsStayInTheLowerPartsSilhouette(c, pc));
        add(checks, known, Property.PROJECT, () -> PartChecks.aProjectWithPartsReopensTheSame(c, map, dir));
        if (gl) {
            add(checks, known, Property.REST_RENDER, () -> PartChecks.theRestPoseReproducesThePicture(renderer, c, pc));
        }
        add(checks, known, Property.BLEND_BAND, () -> PartChecks.jointsStayClosedInTheirBlendBands(c, pc)); // poses c
        if (gl) {
            add(checks, known, Property.PARTS_OFF, () -> PartChecks.partsOffRenderAsBefore(renderer, c, pc, plain));
        }
        assertAll(f.name(), checks);
        if (!gl) {
            GlTestSupport.assumeGl(); // fails under POSEGEN_REQUIRE_GL=1, else reports the GL properties skipped
        }
    }

    /** A check, or for a known failure the same check run with its failure printed instead of thrown. */
    private static void add(List<Executable> checks, Map<Property, String> known, Property p, Executable check) {
        if (!known.containsKey(p)) {
            checks.add(check);
            return;
        }
        checks.add(() -> {
            try {
                check.execute();
                System.out.println("known failure " + p + " (" + known.get(p) + ") now passes: take it off KNOWN_FAILURES");
            } catch (AssertionError e) {
                System.out.println("known failure " + p + " (" + known.get(p) + "): " + e.getMessage());
            }
        });
    }
}
