package org.posegen.editor;

import java.util.concurrent.Executor;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

import static org.junit.jupiter.api.Assertions.fail;

/** The model's thread in headless tests: tasks handed to it queue up until the test runs them. */
final class ModelThread implements Executor {
    private final LinkedBlockingQueue<Runnable> queue = new LinkedBlockingQueue<>();

    @Override
    public void execute(Runnable r) {
        queue.add(r);
    }

    /** Runs what is queued now. */
    void drain() {
        Runnable r;
        while ((r = queue.poll()) != null) {
            r.run();
        }
    }

    /** Runs queued tasks until the model has finished binding (at most 20 s). */
    void awaitBinding(EditorSession m) {
        await(() -> m.binding().isBinding(), "binding");
    }

    /** Runs queued tasks until the model has finished binding and cutting its body parts (at most 20 s each). */
    void awaitParts(EditorSession m) {
        awaitBinding(m);
        await(() -> m.parts().cutting(), "cutting the body parts");
    }

    /** Waits until the background has handed a task to this thread (at most 20 s), without running it. */
    void awaitTask() {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (queue.isEmpty()) {
            if (System.nanoTime() > end) {
                fail("no task arrived within 20 s");
            }
            try {
                Thread.sleep(5);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                fail("interrupted");
            }
        }
    }

    private void await(java.util.function.BooleanSupplier busy, String what) {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        try {
            while (busy.getAsBoolean()) {
                if (System.nanoTime() > end) {
                    fail(what + " did not finish within 20 s");
                }
                Runnable r = queue.poll(50, TimeUnit.MILLISECONDS);
                if (r != null) {
                    r.run();
                }
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            fail("interrupted");
        }
        drain();
    }
}
