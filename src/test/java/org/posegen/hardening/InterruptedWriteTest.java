package org.posegen.hardening;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.parallel.Execution;
import org.junit.jupiter.api.parallel.ExecutionMode;
import org.junit.jupiter.api.io.TempDir;
import org.posegen.cli.SubprocessCli;
import org.posegen.io.ProjectIO;
import org.posegen.io.AtomicFiles;
import org.posegen.io.RigIO;
import org.posegen.io.TempFiles;
import org.posegen.testutil.GlTestSupport;
import org.posegen.testutil.TestRigs;

/**
 * Real {@code posegen render}, {@code animate} and {@code export} processes and an editor-save loop,
 * killed with SIGKILL ({@code destroyForcibly}) at random moments, 62 times in all: the target is
 * always the complete old or the complete new file (or frame set, or set of exported files), never
 * a partial or a mix, and no temporary file survives the next run.
 */
@Execution(ExecutionMode.CONCURRENT) // the kill sequences mostly wait on their processes: run them side by side
class InterruptedWriteTest {
    static final int RENDER_KILLS = 18;
    static final int ANIMATE_KILLS = 16;
    static final int SAVE_KILLS = 16;
    static final int EXPORT_KILLS = 12;

    /** Short-lived processes start faster with the client compiler and the serial collector. */
    static final List<String> QUICK_JVM = List.of("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC");

    @TempDir
    Path dir;
    Path picture;
    Path rig;
    final Random random = new Random(Long.getLong("posegen.killSeed", System.nanoTime()));

    @BeforeEach
    void setUp() {
        var skeleton = TestRigs.biped();
        picture = dir.resolve("biped.png");
        rig = dir.resolve("biped.rig.json");
        AtomicFiles.writePng(picture, TestRigs.pictureOf(skeleton, 400, 500));
        // a coarse canvas: the processes spend their time starting, rendering and writing, not binding
        RigIO.write(rig, skeleton);
    }

    private List<String> posegen(String... args) {
        List<String> a = new ArrayList<>(List.of(args));
        a.addAll(List.of("--image", picture.toString(), "--rig", rig.toString(), "--cell", "20"));
        return SubprocessCli.command(QUICK_JVM, a.toArray(new String[0]));
    }

    /** Runs to the end and returns how long it took, in ms. */
    private long runFully(List<String> cmd) throws Exception {
        long t0 = System.nanoTime();
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes());
        assertTrue(p.waitFor(120, TimeUnit.SECONDS), "finished");
        assertEquals(0, p.exitValue(), out);
        return (System.nanoTime() - t0) / 1_000_000;
    }

    /** Starts {@code cmd} and kills it with SIGKILL after a random time around the end of its run. */
    private void killSomewhere(List<String> cmd, long fullMs) throws Exception {
        long at = (long) (fullMs * (0.4 + 0.9 * random.nextDouble()));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        if (!p.waitFor(at, TimeUnit.MILLISECONDS)) {
            p.destroyForcibly();
        }
        assertTrue(p.waitFor(30, TimeUnit.SECONDS), "the killed process ended");
    }

    private static List<Path> temporaries(Path folder) throws IOException {
        try (Stream<Path> s = Files.walk(folder)) {
            return s.filter(p -> p.getFileName().toString().startsWith(".posegen-")).toList();
        }
    }

    @Test
    void aKilledRenderLeavesTheOldOrTheNewPicture() throws Exception {
        GlTestSupport.assumeGl();
        Path target = dir.resolve("posed.png");
        runFully(posegen("render", "--pose", "cheer", "--out", target.toString()));
        byte[] old = Files.readAllBytes(target);
        long full = runFully(posegen("render", "--pose", "wave", "--out", target.toString()));
        byte[] fresh = Files.readAllBytes(target);
        assertTrue(!Arrays.equals(old, fresh), "the two versions differ");
        int sawOld = 0, sawNew = 0;
        for (int i = 0; i < RENDER_KILLS; i++) {
            Files.write(target, old);
            killSomewhere(posegen("render", "--pose", "wave", "--out", target.toString()), full);
            byte[] now = Files.readAllBytes(target);
            if (Arrays.equals(now, old)) {
                sawOld++;
            } else if (Arrays.equals(now, fresh)) {
                sawNew++;
            } else {
                fail("kill " + i + ": the picture is neither the old nor the new one (" + now.length + " bytes)");
            }
            TempFiles.sweep(dir); // what the next run writing here does first
            assertEquals(List.of(), temporaries(dir), "no temporary file survives the next run");
        }
        System.out.println("kill test render: " + RENDER_KILLS + " kills, old kept " + sawOld + ", new complete " + sawNew);
    }

    @Test
    void ctrlCRemovesTheRunsTemporaryFiles() throws Exception {
        GlTestSupport.assumeGl();
        Path target = dir.resolve("big.png");
        List<String> cmd = posegen("render", "--pose", "wave", "--scale", "6", "--out", target.toString());
        long full = runFully(cmd);
        Files.delete(target);
        for (int i = 0; i < 2; i++) {
            long at = (long) (full * (0.6 + 0.4 * random.nextDouble()));
            Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
            if (!p.waitFor(at, TimeUnit.MILLISECONDS)) {
                new ProcessBuilder("kill", "-INT", String.valueOf(p.pid())).start().waitFor();
            }
            assertTrue(p.waitFor(60, TimeUnit.SECONDS), "Ctrl+C ends the run");
            assertEquals(List.of(), temporaries(dir), "the shutdown hook removed the temporary file (no next run needed)");
        }
    }

    private static Map<String, byte[]> frames(Path folder) throws IOException {
        Map<String, byte[]> m = new TreeMap<>();
        try (Stream<Path> s = Files.list(folder)) {
            for (Path p : s.filter(p -> p.getFileName().toString().startsWith("frame_")).toList()) {
                m.put(p.getFileName().toString(), Files.readAllBytes(p));
            }
        }
        return m;
    }

    private static boolean same(Map<String, byte[]> a, Map<String, byte[]> b) {
        return a.keySet().equals(b.keySet()) && a.keySet().stream().allMatch(k -> Arrays.equals(a.get(k), b.get(k)));
    }

    @Test
    void aKilledAnimationLeavesOneCompleteRun() throws Exception {
        GlTestSupport.assumeGl();
        Path folder = dir.resolve("frames");
        Path reference = dir.resolve("reference");
        List<String> newRun = posegen("animate", "--to", "wave", "--frames", "5", "--out", folder.toString());
        runFully(posegen("animate", "--to", "wave", "--frames", "5", "--out", reference.toString()));
        Map<String, byte[]> fresh = frames(reference);
        runFully(posegen("animate", "--to", "cheer", "--frames", "4", "--out", folder.toString()));
        Map<String, byte[]> old = frames(folder);
        long full = runFully(newRun);
        assertTrue(same(frames(folder), fresh), "a complete run gives the reference frames");
        int sawOld = 0, sawNew = 0;
        for (int i = 0; i < ANIMATE_KILLS; i++) {
            try (Stream<Path> s = Files.list(folder)) {
                for (Path p : s.toList()) {
                    Files.delete(p);
                }
            }
            for (var e : old.entrySet()) {
                Files.write(folder.resolve(e.getKey()), e.getValue());
            }
            killSomewhere(newRun, full);
            TempFiles.sweep(folder); // the next run first finishes a commit the kill cut short
            Map<String, byte[]> now = frames(folder);
            if (same(now, old)) {
                sawOld++;
            } else if (same(now, fresh)) {
                sawNew++;
            } else {
                fail("kill " + i + ": the folder holds neither run but " + now.keySet());
            }
            assertEquals(List.of(), temporaries(folder), "no temporary file survives the next run");
        }
        System.out.println("kill test animate: " + ANIMATE_KILLS + " kills, old run kept " + sawOld + ", new run complete " + sawNew);
    }

    /** The three files of a glTF export, by name. */
    private static Map<String, byte[]> exportSet(Path folder) throws IOException {
        Map<String, byte[]> m = new TreeMap<>();
        for (String n : List.of("hero.gltf", "hero.bin", "hero.png")) {
            Path p = folder.resolve(n);
            if (Files.exists(p)) {
                m.put(n, Files.readAllBytes(p));
            }
        }
        return m;
    }

    @Test
    void aKilledEngineExportLeavesOneCompleteSet() throws Exception {
        Path out = dir.resolve("export");
        Files.createDirectories(out);
        Path target = out.resolve("hero.gltf");
        Path otherPicture = dir.resolve("other.png");
        AtomicFiles.writePng(otherPicture, TestRigs.pictureOf(TestRigs.biped(), 360, 520));
        List<String> oldRun = new ArrayList<>(posegen("export", "--format", "gltf", "--max-influences", "1",
                "--out", target.toString()));
        oldRun.set(oldRun.indexOf(picture.toString()), otherPicture.toString());
        List<String> newRun = posegen("export", "--format", "gltf", "--pose", "wave", "--out", target.toString());
        runFully(oldRun);
        Map<String, byte[]> old = exportSet(out);
        long full = runFully(newRun);
        Map<String, byte[]> fresh = exportSet(out);
        for (String n : old.keySet()) {
            assertTrue(!Arrays.equals(old.get(n), fresh.get(n)), n + " differs between the two runs");
        }
        int sawOld = 0, sawNew = 0;
        for (int i = 0; i < EXPORT_KILLS; i++) {
            for (var e : old.entrySet()) {
                Files.write(out.resolve(e.getKey()), e.getValue());
            }
            killSomewhere(newRun, full);
            TempFiles.sweep(out); // the next run first finishes a commit the kill cut short
            Map<String, byte[]> now = exportSet(out);
            if (same(now, old)) {
                sawOld++;
            } else if (same(now, fresh)) {
                sawNew++;
            } else {
                fail("kill " + i + ": the three files are not all from one run");
            }
            assertEquals(List.of(), temporaries(out), "no temporary file survives the next run");
        }
        System.out.println("kill test export: " + EXPORT_KILLS + " kills, old set kept " + sawOld + ", new set complete " + sawNew);
    }

    @Test
    void aKilledProjectSaveLeavesAValidProject() throws Exception {
        Path target = dir.resolve("hero.posegen");
        List<String> once = new ArrayList<>(SubprocessCli.command(QUICK_JVM, target.toString(), "--once", "A"));
        once.set(once.indexOf(org.posegen.cli.Main.class.getName()), SaveLoop.class.getName());
        runFully(once);
        byte[] a = Files.readAllBytes(target);
        once.set(once.size() - 1, "B");
        runFully(once);
        byte[] b = Files.readAllBytes(target);
        assertTrue(!Arrays.equals(a, b) && a.length > 300_000, "two different versions of some hundred KB");
        List<String> loop = new ArrayList<>(once.subList(0, once.size() - 2));
        int sawA = 0, sawB = 0;
        for (int i = 0; i < SAVE_KILLS; i++) {
            Process p = new ProcessBuilder(loop).redirectErrorStream(true).start();
            var in = p.getInputStream();
            while (in.read() != '\n') { // wait for "ready": the loop is about to save
                if (!p.isAlive()) {
                    fail("the save loop did not start");
                }
            }
            Thread.sleep(20 + random.nextInt(1500));
            p.destroyForcibly();
            assertTrue(p.waitFor(30, TimeUnit.SECONDS));
            byte[] now = Files.readAllBytes(target);
            if (Arrays.equals(now, a)) {
                sawA++;
            } else if (Arrays.equals(now, b)) {
                sawB++;
            } else {
                fail("kill " + i + ": the project is neither version (" + now.length + " bytes)");
            }
            ProjectIO.read(target);
            TempFiles.sweep(dir);
            assertEquals(List.of(), temporaries(dir), "no temporary file survives the next run");
        }
        System.out.println("kill test project save: " + SAVE_KILLS + " kills, version A " + sawA + ", version B " + sawB);
    }
}
