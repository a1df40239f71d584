package org.posegen.editor;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Executor;
import java.util.function.Consumer;

import org.posegen.editor.document.WeightKey;
import org.posegen.skeleton.SkeletonData;
import org.posegen.skinning.SkinningService;
import org.posegen.skinning.Weights;

/**
 * Computes weight maps (skinning) on a background thread and hands the results to the model's
 * thread, remembering the last few so that undo and redo of fitting need no new computation. A
 * request made while another is pending replaces it; results of replaced requests are still
 * cached. Methods other than the constructor's executor hand-off are called on the model's thread.
 */
public final class Binder implements AutoCloseable {
    /** How many weight maps are kept for undo and redo. */
    static final int CACHE_SIZE = 6;

    private final NewestRequestWorker worker;
    private final Map<WeightKey, Weights> cache = new LinkedHashMap<>(16, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<WeightKey, Weights> eldest) {
            return size() > CACHE_SIZE;
        }
    };
    /** The key of the last request (compared only while it is pending). */
    private WeightKey pendingKey;
    private long lastMillis = -1;

    /**
     * @param modelThread runs results on the model's thread (the editor passes
     *                    {@code SwingUtilities::invokeLater})
     */
    public Binder(Executor modelThread) {
        this.worker = new NewestRequestWorker("posegen-binder", modelThread);
    }

    /** The weights for a key if they are at hand, else null. */
    public Weights cached(WeightKey key) {
        return cache.get(key);
    }

    /** True while a computation is scheduled or running. */
    public boolean isBusy() {
        return worker.isBusy();
    }

    /** Milliseconds the last computation took, or -1. */
    public long lastMillis() {
        return lastMillis;
    }

    /**
     * Computes the weights for {@code key} after {@code delayMillis} on the worker, replacing a
     * pending request, then calls {@code done} on the model's thread with the weights, or with null
     * if the computation failed ({@code failed} gets the error); neither is called for a request that
     * was replaced or cancelled.
     */
    public void request(WeightKey key, SkeletonData rig, long delayMillis, Consumer<Weights> done, Consumer<RuntimeException> failed) {
        if (worker.isBusy() && key.equals(pendingKey)) {
            return;
        }
        pendingKey = key;
        worker.request(delayMillis, () -> compute(key, rig), (w, ms) -> {
            // Keep a map already cached for the key (computed meanwhile by computeNow): the
            // model may be using that very object.
            cache.putIfAbsent(key, w);
            lastMillis = ms;
        }, (w, ms) -> done.accept(cache.get(key)), failed);
    }

    /** Computes on the calling thread (for start-up, export and tests) and caches the result. */
    public Weights computeNow(WeightKey key, SkeletonData rig) {
        Weights w = cache.get(key);
        if (w != null) {
            return w;
        }
        long t0 = System.nanoTime();
        w = compute(key, rig);
        lastMillis = (System.nanoTime() - t0) / 1_000_000;
        cache.put(key, w);
        return w;
    }

    private static Weights compute(WeightKey key, SkeletonData rig) {
        return SkinningService.compute(key.mesh(), rig, key.settings().method(), key.sigma(), key.alphaMask());
    }

    /** Forgets a pending request; its result, if it still arrives, is only cached. */
    public void cancel() {
        worker.cancel();
    }

    /** Drops all cached weights (a new document). */
    public void clearCache() {
        cache.clear();
    }

    @Override
    public void close() {
        worker.close();
    }
}
