package org.posegen.editor;

import java.util.concurrent.Executor;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.function.ObjLongConsumer;
import java.util.function.Supplier;

/**
 * One daemon worker thread whose newest request wins: a request replaces the pending one, and only
 * the result (or failure) of the request still pending is handed on as current. Every result that
 * arrives is also handed to the requester's {@code arrived} (to cache it), replaced or not. Results
 * reach the owner's thread through its executor; every method is called on the owner's thread (the
 * binder's and the part cutter's).
 */
final class NewestRequestWorker implements AutoCloseable {
    private final Executor ownerThread;
    private final ScheduledExecutorService worker;
    private Future<?> pending;

    /**
     * @param threadName  the worker thread's name
     * @param ownerThread runs the hand-offs on the owner's thread ({@code SwingUtilities::invokeLater})
     */
    NewestRequestWorker(String threadName, Executor ownerThread) {
        this.ownerThread = ownerThread;
        this.worker = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, threadName);
            t.setDaemon(true);
            return t;
        });
    }

    /** True while a request is scheduled or running. */
    boolean isBusy() {
        return pending != null;
    }

    /**
     * Runs {@code work} on the worker after {@code delayMillis}, replacing the pending request. On the
     * owner's thread then: {@code arrived} gets every result with the milliseconds it took; {@code done}
     * (with the same) or {@code failed} are called only while this request is still the pending one.
     */
    <T> void request(long delayMillis, Supplier<T> work, ObjLongConsumer<T> arrived, ObjLongConsumer<T> done,
                     Consumer<RuntimeException> failed) {
        cancel();
        Future<?>[] self = new Future<?>[1];
        Runnable run = () -> {
            long t0 = System.nanoTime();
            T r;
            try {
                r = work.get();
            } catch (RuntimeException e) {
                ownerThread.execute(() -> {
                    if (pending == self[0]) { // a replaced request's failure says nothing about the state now
                        pending = null;
                        failed.accept(e);
                    }
                });
                return;
            }
            long ms = (System.nanoTime() - t0) / 1_000_000;
            ownerThread.execute(() -> {
                arrived.accept(r, ms);
                if (pending == self[0]) {
                    pending = null;
                    done.accept(r, ms);
                }
            });
        };
        // The hand-offs read self[0] on the owner's thread, which runs them only after this method.
        self[0] = worker.schedule(run, Math.max(0, delayMillis), TimeUnit.MILLISECONDS);
        pending = self[0];
    }

    /** Forgets the pending request; its result, if it still arrives, goes only to {@code arrived}. */
    void cancel() {
        if (pending != null) {
            pending.cancel(false);
            pending = null;
        }
    }

    @Override
    public void close() {
        cancel();
        worker.shutdownNow();
    }
}
