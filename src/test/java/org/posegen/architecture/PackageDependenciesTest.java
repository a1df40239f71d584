package org.posegen.architecture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The packages depend on each other in one direction only: the core (math, mesh, skeleton,
 * skinning, picking, io, scene, assets, animation) knows nothing of the editor, the renderer or the command
 * line, and no two packages reach each other through any chain. Read from the sources' imports
 * and fully qualified names, so a dependency hidden in a qualified name counts too.
 */
class PackageDependenciesTest {
    private static final Path SOURCES = Path.of("src/main/java/org/posegen");
    private static final Set<String> CORE = Set.of("math", "mesh", "skeleton", "skinning", "picking", "io", "scene", "assets", "animation", "picture",
            "parts", "export");
    private static final Set<String> SHELL = Set.of("editor", "render", "cli");
    private static final Pattern REFERENCE = Pattern.compile("org\\.posegen\\.([a-z]+(?:\\.[a-z]+)*)\\.[A-Z]");

    /** Package (relative to org.posegen, e.g. "editor.ui") to the packages its sources name. */
    static Map<String, Set<String>> dependencies() {
        Map<String, Set<String>> deps = new TreeMap<>();
        try (Stream<Path> files = Files.walk(SOURCES)) {
            for (Path f : (Iterable<Path>) files.filter(p -> p.toString().endsWith(".java"))::iterator) {
                String pkg = SOURCES.relativize(f.getParent()).toString().replace('/', '.');
                Set<String> out = deps.computeIfAbsent(pkg, k -> new TreeSet<>());
                String text = Files.readString(f).replaceAll("(?s)/\\*.*?\\*/", "").replaceAll("//[^\\n]*", "");
                Matcher m = REFERENCE.matcher(text);
                while (m.find()) {
                    if (!m.group(1).equals(pkg)) {
                        out.add(m.group(1));
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return deps;
    }

    private static String top(String pkg) {
        int dot = pkg.indexOf('.');
        return dot < 0 ? pkg : pkg.substring(0, dot);
    }

    @Test
    void corePackagesImportNothingFromTheEditorTheRendererOrTheCommandLine() {
        Map<String, Set<String>> deps = dependencies();
        assertTrue(deps.keySet().containsAll(Set.of("math", "mesh", "skeleton", "skinning", "io", "editor")), deps.keySet().toString());
        List<String> wrong = new ArrayList<>();
        deps.forEach((pkg, used) -> {
            if (CORE.contains(top(pkg))) {
                for (String u : used) {
                    if (SHELL.contains(top(u))) {
                        wrong.add(pkg + " -> " + u);
                    }
                }
            }
        });
        assertEquals(List.of(), wrong);
    }

    @Test
    void noPackageReachesItselfThroughItsDependencies() {
        Map<String, Set<String>> deps = dependencies();
        List<String> cycles = new ArrayList<>();
        for (String start : deps.keySet()) {
            // depth-first search for a path from start's dependencies back to start
            List<String> stack = new ArrayList<>(deps.get(start));
            Set<String> seen = new TreeSet<>();
            while (!stack.isEmpty()) {
                String p = stack.remove(stack.size() - 1);
                if (p.equals(start)) {
                    cycles.add(start);
                    break;
                }
                if (seen.add(p)) {
                    stack.addAll(deps.getOrDefault(p, Set.of()));
                }
            }
        }
        assertEquals(List.of(), cycles, "packages on a dependency cycle; dependencies: " + deps);
    }
}
