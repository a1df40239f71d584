package org.posegen.editor.ui;

import java.awt.AWTException;
import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;

import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;

import com.formdev.flatlaf.FlatDarkLaf;
import org.junit.jupiter.api.Assumptions;
import org.posegen.editor.document.DocumentState;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.testutil.GlTestSupport;

import static org.junit.jupiter.api.Assertions.fail;

/**
 * Drives a real editor window in GUI tests: opens it, moves the real mouse and keyboard with
 * {@link Robot}, runs code on the event thread, waits for conditions and takes screenshots (into
 * {@code posegen.screenshots}, default {@code java.io.tmpdir/posegen-editor-screenshots}).
 */
final class GuiDriver implements AutoCloseable {
    final EditorWindow window;
    final ScriptedPrompts prompts = new ScriptedPrompts();
    final Robot robot;
    private final Path shots;

    private GuiDriver(EditorWindow window, Robot robot, Path shots) {
        this.window = window;
        this.robot = robot;
        this.shots = shots;
    }

    /**
     * Returns if a display and OpenGL are there; otherwise skips the test with the reason, or fails
     * it when {@code POSEGEN_REQUIRE_GL=1}. Call it in {@code @BeforeEach}, so every test reports the skip.
     */
    static void requireDisplay() {
        if (GraphicsEnvironment.isHeadless()) {
            if ("1".equals(System.getenv(GlTestSupport.REQUIRE_GL_ENV))) {
                fail("a display is required (" + GlTestSupport.REQUIRE_GL_ENV + "=1) but the JVM is headless");
            }
            Assumptions.assumeTrue(false, "headless JVM: GUI tests need a display; run under xvfb-run");
        }
        GlTestSupport.assumeGl();
    }

    /** True if {@link #requireDisplay} would pass. */
    static boolean available() {
        return !GraphicsEnvironment.isHeadless() && org.posegen.render.GlSupport.isAvailable();
    }

    /** Opens the editor on a document; call only when {@link #available()}. */
    static GuiDriver open(Supplier<DocumentState> document, Mode mode) {
        requireDisplay();
        Robot robot;
        try {
            robot = new Robot();
        } catch (AWTException e) {
            throw new IllegalStateException("no java.awt.Robot: " + e.getMessage(), e);
        }
        robot.setAutoWaitForIdle(false);
        AtomicReference<EditorWindow> w = new AtomicReference<>();
        EditorApp.onEdt(() -> {
            FlatDarkLaf.setup();
            EditorSession model = new EditorSession(SwingUtilities::invokeLater, document.get(), mode);
            model.bindNow();
            EditorWindow ew = new EditorWindow(model);
            ew.setLocation(0, 0);
            ew.setSize(1400, 900);
            ew.setVisible(true);
            ew.toFront();
            w.set(ew);
        });
        Path shots = Path.of(System.getProperty("posegen.screenshots",
                System.getProperty("java.io.tmpdir") + "/posegen-editor-screenshots"));
        GuiDriver d = new GuiDriver(w.get(), robot, shots);
        on(() -> d.window.setPrompts(d.prompts));
        d.waitFor("the view is painted", () -> d.window.view().frameTimes().total() > 0, 20_000);
        d.idle();
        return d;
    }

    /** Runs on the event thread and waits. */
    static void on(Runnable r) {
        EditorApp.onEdt(r);
    }

    /** Computes on the event thread. */
    static <T> T get(Supplier<T> s) {
        AtomicReference<T> ref = new AtomicReference<>();
        EditorApp.onEdt(() -> ref.set(s.get()));
        return ref.get();
    }

    EditorSession model() {
        return window.model();
    }

    /** Performs an action as its menu item would. */
    void perform(String actionId) {
        on(() -> window.action(actionId).perform());
        idle();
    }

    /** Waits up to {@code millis} for {@code condition} (checked on the EDT); true when it came true. */
    boolean poll(BooleanSupplier condition, long millis) {
        long end = System.currentTimeMillis() + millis;
        while (!get(condition::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                return false;
            }
            sleep(20);
        }
        return true;
    }

    void waitFor(String what, BooleanSupplier condition, long millis) {
        long end = System.currentTimeMillis() + millis;
        while (!get(condition::getAsBoolean)) {
            if (System.currentTimeMillis() > end) {
                fail("timed out after " + millis + " ms waiting until " + what);
            }
            sleep(20);
        }
    }

    /** Waits until the binding is done and the event queue has drained. */
    void awaitBound() {
        waitFor("the picture is bound", () -> model().isBound() && !model().binding().isBinding(), 30_000);
        idle();
    }

    /**
     * Lets the display deliver what the robot sent and the event thread run what is queued.
     * (Robot.waitForIdle can stall for seconds under Xvfb while timers keep the queue busy.)
     */
    void idle() {
        sleep(40);
        on(() -> { });
        on(() -> { });
    }

    /** Waits until a dialog with this title shows (any window's), lets it paint, and returns it. */
    javax.swing.JDialog waitForDialog(String title) {
        javax.swing.JDialog[] found = new javax.swing.JDialog[1];
        waitFor("a dialog '" + title + "' shows", () -> {
            for (java.awt.Window w : java.awt.Window.getWindows()) {
                if (w instanceof javax.swing.JDialog d && d.isShowing() && title.equals(d.getTitle())) {
                    found[0] = d;
                    return true;
                }
            }
            return false;
        }, 10_000);
        sleep(300); // let it paint
        return found[0];
    }

    /** Screen position of a picture point in the view. */
    Point screenOf(double x, double y) {
        return get(() -> {
            Point p = window.view().toScreen(x, y);
            Point o = window.view().component().getLocationOnScreen();
            return new Point(o.x + p.x, o.y + p.y);
        });
    }

    /** The screen centre of a component. */
    Point centreOf(Component c) {
        return get(() -> {
            Point o = c.getLocationOnScreen();
            return new Point(o.x + c.getWidth() / 2, o.y + c.getHeight() / 2);
        });
    }

    /** Drags with the left button from a to b in {@code steps} moves, like a hand would. */
    void drag(Point a, Point b, int steps) {
        robot.mouseMove(a.x, a.y);
        idle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        idle();
        for (int i = 1; i <= steps; i++) {
            robot.mouseMove(a.x + (b.x - a.x) * i / steps, a.y + (b.y - a.y) * i / steps);
            sleep(8);
        }
        idle();
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        idle();
    }

    /** Drags along an arc around centre c from angle a0 to a1 (radians, screen: y down) at radius r. */
    void dragArc(Point c, double r, double a0, double a1, int steps) {
        Point start = new Point((int) Math.round(c.x + r * Math.cos(a0)), (int) Math.round(c.y + r * Math.sin(a0)));
        robot.mouseMove(start.x, start.y);
        idle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        idle();
        for (int i = 1; i <= steps; i++) {
            double a = a0 + (a1 - a0) * i / steps;
            robot.mouseMove((int) Math.round(c.x + r * Math.cos(a)), (int) Math.round(c.y + r * Math.sin(a)));
            sleep(8);
        }
        idle();
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        idle();
    }

    void click(Point p) {
        robot.mouseMove(p.x, p.y);
        idle();
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        idle();
    }

    void click(Component c) {
        click(centreOf(c));
    }

    /** Types a key with modifiers (KeyEvent.VK_... codes), on whatever has the focus. */
    void key(int code, int... modifiers) {
        for (int m : modifiers) {
            robot.keyPress(m);
        }
        robot.keyPress(code);
        robot.keyRelease(code);
        for (int i = modifiers.length - 1; i >= 0; i--) {
            robot.keyRelease(modifiers[i]);
        }
        idle();
    }

    /** Gives the view the keyboard focus. */
    void focusView() {
        on(() -> window.view().component().requestFocusInWindow());
        waitFor("the view has the focus", () -> window.view().component().isFocusOwner(), 5_000);
    }

    /** Saves a screenshot of the window as NAME.png. */
    Path screenshot(String name) {
        idle();
        Rectangle r = get(() -> window.getBounds());
        BufferedImage img = robot.createScreenCapture(r);
        try {
            Files.createDirectories(shots);
            Path f = shots.resolve(name + ".png");
            ImageIO.write(img, "png", f.toFile());
            return f;
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
    }

    static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    @Override
    public void close() {
        on(() -> {
            window.setPrompts(prompts);
            if (window.isDisplayable()) {
                window.model().replaceDocument(window.model().document().state(), window.model().mode(), null);
                window.dispose();
            }
        });
    }
}
