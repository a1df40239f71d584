package org.posegen.export;

import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.function.BooleanSupplier;

import org.posegen.io.FileSet;

/** The engine formats Posegen exports, and how each names its files from {@code --out}. */
public enum ExportFormat {
    /** glTF 2.0 JSON: OUT.gltf with OUT.bin and OUT.png beside it. */
    GLTF(".gltf"),
    /** glTF 2.0 binary: one OUT.glb with the picture inside. */
    GLB(".glb"),
    /** Spine 4.2 JSON: OUT.json with OUT.atlas and OUT.png. */
    SPINE(".json"),
    /** DragonBones 5.5 JSON: OUT_ske.json, OUT_tex.json and OUT_tex.png. */
    DRAGONBONES("_ske.json");

    private final String suffix;

    ExportFormat(String suffix) {
        this.suffix = suffix;
    }

    /** The format named {@code s} (gltf, glb, spine, dragonbones; any case). */
    public static ExportFormat parse(String s) {
        try {
            return valueOf(s.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("unknown format '" + s + "' (known: gltf, glb, spine, dragonbones)");
        }
    }

    /** The main file for {@code out}: as given when it ends in the format's suffix, else with it appended. */
    public Path mainFile(Path out) {
        String n = out.getFileName().toString();
        if (n.toLowerCase(Locale.ROOT).endsWith(suffix)) {
            return out;
        }
        return out.resolveSibling(n + suffix);
    }

    /**
     * Why {@code out} cannot name this format's main file, or null when it can: a name ending in
     * another file type Posegen writes (hero.glb for glTF, hero.json for DragonBones) would otherwise
     * get this format's suffix appended (hero.glb.gltf).
     */
    public String misnamed(Path out) {
        String n = out.getFileName() == null ? "" : out.getFileName().toString();
        String lower = n.toLowerCase(Locale.ROOT);
        if (lower.endsWith(suffix)) {
            return null;
        }
        for (String other : new String[] {".gltf", ".glb", ".json", ".png", ".atlas", ".bin"}) {
            if (lower.endsWith(other)) {
                String stem = n.substring(0, n.length() - other.length());
                return n + " ends in " + other + ", but " + this + " writes " + stem + suffix
                        + "; give " + stem + " or " + stem + suffix;
            }
        }
        return null;
    }

    /** Every file this format writes for {@code out}, the main file last. */
    public List<Path> files(Path out) {
        Path main = mainFile(out);
        String base = ExportFiles.baseName(main);
        return switch (this) {
            case GLTF -> List.of(main.resolveSibling(base + ".png"), main.resolveSibling(base + ".bin"), main);
            case GLB -> List.of(main);
            case SPINE -> List.of(main.resolveSibling(base + ".png"), main.resolveSibling(base + ".atlas"), main);
            case DRAGONBONES -> {
                String n = main.getFileName().toString();
                String stem = n.substring(0, n.length() - suffix.length());
                yield List.of(main.resolveSibling(stem + "_tex.png"), main.resolveSibling(stem + "_tex.json"), main);
            }
        };
    }

    /** Writes the job in this format to the main file for {@code out}; returns the files written, main last. */
    public List<Path> write(ExportJob job, Path out) {
        return write(job, out, null);
    }

    /**
     * Writes the job in this format to the main file for {@code out} and the files beside it, as one
     * {@link FileSet}: a failure or a cancel leaves all the old files, success puts all the new ones.
     *
     * @param cancelled polled between the files (null: never); true throws
     *                  {@link java.util.concurrent.CancellationException}
     * @return the files written, main last
     */
    public List<Path> write(ExportJob job, Path out, BooleanSupplier cancelled) {
        Path main = mainFile(out);
        try (FileSet set = FileSet.begin(cancelled)) {
            List<Path> files = switch (this) {
                case GLTF -> GltfExporter.writeGltf(job, main, set);
                case GLB -> {
                    set.write(main, GltfExporter.glb(job));
                    yield List.of(main);
                }
                case SPINE -> SpineExporter.write(job, main, set);
                case DRAGONBONES -> DragonBonesExporter.write(job, main, set);
            };
            set.commit();
            return files;
        }
    }

    @Override
    public String toString() {
        return name().toLowerCase(Locale.ROOT);
    }
}
