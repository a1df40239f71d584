package org.posegen.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;

import org.posegen.io.AtomicFiles;
import org.posegen.io.RigIO;
import org.posegen.testutil.TestRigs;

/** Runs the command line in-process and captures what it says. */
final class CliFixture {
    final Path picture;
    final Path rig;
    int exit;
    String out;
    String err;

    CliFixture(Path dir) {
        var skeleton = TestRigs.biped();
        picture = dir.resolve("biped.png");
        rig = dir.resolve("biped.rig.json");
        AtomicFiles.writePng(picture, TestRigs.pictureOf(skeleton, 400, 500));
        RigIO.write(rig, skeleton);
    }

    CliFixture run(String... args) {
        StringWriter o = new StringWriter(), e = new StringWriter();
        java.io.PrintStream oldOut = System.out;
        java.io.ByteArrayOutputStream captured = new java.io.ByteArrayOutputStream();
        System.setOut(new java.io.PrintStream(captured, true));
        try {
            exit = Main.run(args, new PrintWriter(o, true), new PrintWriter(e, true));
        } finally {
            System.setOut(oldOut);
        }
        out = o + captured.toString();
        err = e.toString();
        return this;
    }
}
