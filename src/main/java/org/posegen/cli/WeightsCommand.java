package org.posegen.cli;

import java.io.BufferedWriter;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.posegen.io.AtomicFiles;
import org.posegen.parts.PartedCharacter;
import org.posegen.io.OutputTarget;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.Weights;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** Writes the weight map as CSV. */
@Command(name = "weights", mixinStandardHelpOptions = true,
        description = "Bind a picture to its rig and write the weight map as CSV: one row per vertex, "
                + "header vertex,x,y,<bone names in rig order>; with --parts auto one row per vertex of each part's mesh, "
                + "header vertex,part,x,y,<bone names>.")
final class WeightsCommand implements Callable<Integer> {
    @Mixin
    CharacterOptions character;

    @Option(names = "--out", required = true, paramLabel = "W.csv", description = "Output CSV file.")
    Path out;

    @Mixin
    PartsOption parts;

    @Override
    public Integer call() {
        character.validate();
        OutputTarget.file(out, ".csv", character.inputs());
        RiggedCharacter c = character.load();
        SkeletonData rig = c.rig();
        PartedCharacter pc = parts.apply(c);
        int meshes = pc == null ? 1 : pc.partCount();
        int[] vertices = {0};
        AtomicFiles.write(out, stream -> {
            BufferedWriter wr = new BufferedWriter(new OutputStreamWriter(stream, StandardCharsets.UTF_8), 1 << 16);
            StringBuilder sb = new StringBuilder(pc == null ? "vertex,x,y" : "vertex,part,x,y");
            for (int b = 0; b < rig.boneCount(); b++) {
                sb.append(',').append(csvField(rig.bone(b).name()));
            }
            wr.write(sb.append('\n').toString());
            int row = 0;
            for (int m = 0; m < meshes; m++) {
                Weights w = pc == null ? c.weights() : pc.weights(m);
                float[] rest = pc == null ? c.mesh().restPositions() : pc.mesh(m).restPositions();
                for (int v = 0; v < w.vertexCount(); v++) {
                    sb.setLength(0);
                    sb.append(row++).append(',');
                    if (pc != null) {
                        sb.append(csvField(pc.map().groups().name(m))).append(',');
                    }
                    sb.append(rest[2 * v]).append(',').append(rest[2 * v + 1]);
                    for (int b = 0; b < rig.boneCount(); b++) {
                        float x = w.get(v, b);
                        sb.append(',');
                        if (x == 0) {
                            sb.append('0');
                        } else {
                            sb.append(x);
                        }
                    }
                    wr.write(sb.append('\n').toString());
                }
            }
            vertices[0] = row;
            wr.flush();
        });
        System.out.println("wrote " + out + " (" + vertices[0] + " vertices" + (pc == null ? "" : " in " + Counted.of(meshes, "part")) + " x " + Counted.of(rig.boneCount(), "bone") + ", "
                + c.settings().method().id() + ", sigma " + String.format(java.util.Locale.ROOT, "%.2f", c.sigma()) + " px)");
        return 0;
    }

    /**
     * A CSV field as RFC 4180 writes it: quoted, with quotes doubled, when it holds a comma, quote or
     * line break. A field a spreadsheet would run as a formula (starting with =, +, -, @, tab or
     * carriage return) gets a leading apostrophe and quotes, as OWASP's CSV-injection advice says.
     */
    static String csvField(String s) {
        boolean formula = !s.isEmpty() && "=+-@\t\r".indexOf(s.charAt(0)) >= 0;
        if (formula) {
            return "\"'" + s.replace("\"", "\"\"") + '"';
        }
        if (s.indexOf(',') < 0 && s.indexOf('"') < 0 && s.indexOf('\n') < 0 && s.indexOf('\r') < 0) {
            return s;
        }
        return '"' + s.replace("\"", "\"\"") + '"';
    }
}
