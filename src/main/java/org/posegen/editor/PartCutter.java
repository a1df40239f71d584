package org.posegen.editor;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Executor;
import java.util.function.Consumer;

import org.posegen.editor.document.PartKey;
import org.posegen.mesh.CanvasMesh;
import org.posegen.parts.PartGroups;
import org.posegen.parts.PartMap;
import org.posegen.parts.PartMapper;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;
import org.posegen.skinning.BindSettings;
import org.posegen.skinning.Weights;

/**
 * Cuts body parts on a background thread for {@link BodyParts}: the automatic part map of a
 * picture and rig (the slow half: about a quarter to half a second for the default character), the
 * map edited by hand laid over it, and the bound character cut along that map ({@link
 * PartedCharacter}: the hidden pixels filled, one mesh and weight map per part; up to a few seconds
 * for a 2048 x 2048 picture). Results are handed to the editor's thread. One request at a time: a
 * new one replaces the one pending, whose result and failure are then dropped (its automatic map is
 * still kept). The automatic maps of the last few pictures and rigs are kept, so undo and redo of a
 * rig change or of the parts setting need no new map, and so are the last few parted characters, by
 * what they were cut from ({@link #cachedCut}), so undo and redo of a part edit, of the parts setting
 * or of a weight change need no new cut.
 *
 * <p>Threads: the worker reads only what a {@link Job} holds (pictures, rigs, meshes and settings
 * are not changed once made; the job's weights and labels are copies), and builds the parted
 * character on a character of its own, so the editor's is never touched off its thread. Every
 * method is called on the editor's thread.
 */
final class PartCutter implements AutoCloseable {
    /** How many automatic part maps are kept for undo and redo. */
    static final int CACHE_SIZE = 4;

    /**
     * What to cut: the picture and rig (by {@link PartKey}) and the sigma of the automatic map, the
     * labels edited by hand (a copy, or null for the automatic map), and, to cut the character too,
     * its settings, mesh and weights (a copy), else null.
     */
    record Job(PartKey key, double sigma, short[] edited, BindSettings settings, CanvasMesh mesh, Weights weights) {
        /** The automatic map's key: picture, rig and sigma. */
        MapKey mapKey() {
            return new MapKey(key, sigma);
        }
    }

    /** What a job made: the automatic map, the map in use (edited labels over it), and the parted character or null. */
    record Result(PartMap auto, PartMap map, PartedCharacter parted) {
    }

    /** The automatic map's inputs: the picture and rig by identity, and the sigma. */
    record MapKey(PartKey key, double sigma) {
    }

    /**
     * What a parted character is cut from, by content: the automatic map's key, the labels edited by
     * hand, the settings, the mesh (by identity) and the weights' values; so an undo that brings back
     * the same labels, setting or weights finds the character cut for them before.
     */
    private static final class CutKey {
        private final MapKey map;
        private final short[] edited;
        private final BindSettings settings;
        private final CanvasMesh mesh;
        private final float[] weights;
        private final int hash;

        CutKey(Job job) {
            map = job.mapKey();
            edited = job.edited();
            settings = job.settings();
            mesh = job.mesh();
            weights = job.weights().values();
            hash = ((map.hashCode() * 31 + java.util.Arrays.hashCode(edited)) * 31 + settings.hashCode()) * 31
                    + System.identityHashCode(mesh) * 17 + java.util.Arrays.hashCode(weights);
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof CutKey k && k.hash == hash && k.mesh == mesh && k.map.equals(map) && k.settings.equals(settings)
                    && java.util.Arrays.equals(k.edited, edited) && java.util.Arrays.equals(k.weights, weights);
        }

        @Override
        public int hashCode() {
            return hash;
        }
    }

    private final NewestRequestWorker worker;
    private final Map<MapKey, PartMap> maps = new LinkedHashMap<>(8, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<MapKey, PartMap> eldest) {
            return size() > CACHE_SIZE;
        }
    };
    private final Map<CutKey, Result> cuts = new LinkedHashMap<>(8, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<CutKey, Result> eldest) {
            return size() > CACHE_SIZE;
        }
    };
    private long lastMillis = -1;
    private int cutsMade;
    private final java.util.concurrent.atomic.AtomicInteger mapsMade = new java.util.concurrent.atomic.AtomicInteger();

    /** @param editorThread queues results for the editor's thread ({@code SwingUtilities::invokeLater}) */
    PartCutter(Executor editorThread) {
        this.worker = new NewestRequestWorker("posegen-parts", editorThread);
    }

    /** The automatic map for a picture, rig and sigma if it is at hand, else null. */
    PartMap cachedMap(PartKey key, double sigma) {
        return maps.get(new MapKey(key, sigma));
    }

    /** The automatic map, computed on the calling thread if it is not at hand (saving, export, tests). */
    PartMap mapNow(PartKey key, double sigma) {
        MapKey k = new MapKey(key, sigma);
        PartMap m = maps.get(k);
        if (m == null) {
            m = autoMap(key, sigma);
            maps.put(k, m);
        }
        return m;
    }

    /**
     * What a job to cut the character makes, if one with the same inputs was made lately (its
     * automatic map is kept again), else null: undo and redo of a part edit, of the parts setting or
     * of a weight change find the parted character at once instead of cutting it again.
     */
    Result cachedCut(Job job) {
        Result r = job.weights() == null ? null : cuts.get(new CutKey(job));
        if (r != null) {
            maps.putIfAbsent(job.mapKey(), r.auto());
        }
        return r;
    }

    /** How many parted characters the worker has cut (for tests: an undo cuts none). */
    int cutsMade() {
        return cutsMade;
    }

    /** How many automatic part maps have been computed (for tests). */
    int mapsMade() {
        return mapsMade.get();
    }

    /** True while a request is scheduled or running. */
    boolean isBusy() {
        return worker.isBusy();
    }

    /** Milliseconds the last finished job took on the worker, or -1. */
    long lastMillis() {
        return lastMillis;
    }

    /**
     * Runs {@code job} on the worker after {@code delayMillis}, replacing the pending request, then
     * calls {@code done} on the editor's thread with what it made, or {@code failed} with the error;
     * neither is called for a request that was replaced or cancelled.
     */
    void request(Job job, long delayMillis, Consumer<Result> done, Consumer<RuntimeException> failed) {
        PartMap known = maps.get(job.mapKey());
        worker.request(delayMillis, () -> compute(job, known), (r, ms) -> {
            maps.putIfAbsent(job.mapKey(), r.auto());
            if (r.parted() != null) {
                cutsMade++;
                cuts.put(new CutKey(job), r);
            }
        }, (r, ms) -> {
                    lastMillis = ms;
                    done.accept(r);
                }, failed);
    }

    /** Forgets the pending request; its automatic map, if it still arrives, is only kept. */
    void cancel() {
        worker.cancel();
    }

    /** Drops the kept maps and parted characters (a new document). */
    void clearCache() {
        maps.clear();
        cuts.clear();
    }

    /** What {@code job} makes; {@code known} is its automatic map if it was at hand, else null. Any thread. */
    Result compute(Job job, PartMap known) {
        PartMap auto = known != null ? known : autoMap(job.key(), job.sigma());
        PartMap map = job.edited() == null ? auto : auto.relabelled(job.edited());
        PartedCharacter parted = null;
        if (job.weights() != null) {
            RiggedCharacter own = RiggedCharacter.bind(job.key().picture(), job.key().rig(), job.settings(), job.mesh(), job.weights());
            parted = PartedCharacter.of(own, map);
        }
        return new Result(auto, map, parted);
    }

    private PartMap autoMap(PartKey key, double sigma) {
        mapsMade.incrementAndGet();
        return PartCutter.automatic(key, sigma);
    }

    private static PartMap automatic(PartKey key, double sigma) {
        BufferedImage p = key.picture();
        int w = p.getWidth(), h = p.getHeight();
        return PartMapper.compute(p.getRGB(0, 0, w, h, null, 0, w), w, h, PartGroups.of(key.rig()), sigma);
    }

    @Override
    public void close() {
        worker.close();
    }
}
