package org.posegen.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.posegen.io.AtomicFiles;
import org.posegen.io.OutputTarget;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapImage;
import org.posegen.scene.RiggedCharacter;
import org.posegen.parts.Parts;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** Writes the part map for inspection. */
@Command(name = "parts", mixinStandardHelpOptions = true,
        description = "Cut the picture into body parts along its rig and write the part map as a PNG, one colour per part.")
final class PartsCommand implements Callable<Integer> {
    @Mixin
    CharacterOptions character;

    @Option(names = "--out", required = true, paramLabel = "MAP.png", description = "Output PNG file.")
    Path out;

    @Override
    public Integer call() {
        character.validate();
        OutputTarget.file(out, ".png", character.inputs()); // before the work: never an input, a PNG name
        RiggedCharacter c = character.load();
        PartMap map;
        try (StderrProgress p = StderrProgress.start("finding the " + org.posegen.parts.PartGroups.of(c.rig()).partCount()
                + " body parts of " + character.imagePath().getFileName(), 0)) {
            map = Parts.map(c);
        }
        AtomicFiles.writePng(out, PartMapImage.of(map));
        int[] areas = map.areas();
        StringBuilder sb = new StringBuilder();
        for (int p = 0; p < areas.length; p++) {
            sb.append(p == 0 ? "" : ", ").append(map.groups().name(p)).append(' ').append(areas[p]);
        }
        System.out.println("wrote " + out + " (" + Counted.of(map.partCount(), "part") + ", pixels: " + sb + ")");
        return 0;
    }
}
