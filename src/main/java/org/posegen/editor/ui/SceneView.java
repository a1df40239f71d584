package org.posegen.editor.ui;

import java.awt.Cursor;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.ArrayList;
import java.util.List;

import javax.swing.SwingUtilities;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.awt.GLJPanel;
import org.posegen.editor.Change;
import org.posegen.editor.EditorSession;
import org.posegen.editor.document.Mode;
import org.posegen.editor.SessionListener;
import org.posegen.editor.tools.CursorKind;
import org.posegen.editor.tools.Pointer;
import org.posegen.editor.tools.Tool;
import org.posegen.editor.tools.ToolContext;
import org.posegen.picking.Camera;
import org.posegen.picking.Picker;
import org.posegen.picking.Ray;
import org.posegen.render.GlSupport;
import org.posegen.render.RenderStyle;
import org.posegen.render.SceneRenderer;

/**
 * The JOGL view: a {@link GLJPanel} drawing the model with {@link SceneRenderer}, a {@link Camera}
 * for pan and zoom, and the pointer routed to the active {@link Tool}. The middle button pans and
 * the wheel zooms with every tool. Drawing reads the model's live arrays and allocates nothing.
 */
public final class SceneView implements ToolContext, SessionListener {
    /** Background of the view around and behind the picture. */
    static final int BACKGROUND = 0xFF2B2D30;
    /** Margin around the picture when fitting it into the view, screen pixels. */
    static final double FIT_MARGIN = 28;
    /** Zoom factor per wheel notch. */
    static final double WHEEL_ZOOM = 1.15;
    /** Colour of the weight brush's outline under the mouse. */
    static final int BRUSH_CIRCLE_COLOR = 0xE6FFFFFF;

    private final EditorSession model;
    private final TimedGlPanel panel;
    private final Camera camera = new Camera();
    private final Picker picker = new Picker(5f, 14f);
    private final Ray ray = new Ray();
    private final Picker.Hit hit = new Picker.Hit();
    private final SceneRenderer renderer = new SceneRenderer();
    private final RenderStyle style = new RenderStyle().background(BACKGROUND).controlPointSizePx(10f);
    private final FrameTimes frameTimes = new FrameTimes(600);
    private final List<Runnable> viewListeners = new ArrayList<>();
    private final Reporter reporter;

    private Tool tool;
    private double rotationStep = Math.toRadians(3);
    private boolean showBones = true;
    private boolean showWireframe;
    private boolean showWeights;
    private final HeatMap heatMap = new HeatMap();
    private final OnionLayers onion = new OnionLayers();
    private final PartLayerView partView = new PartLayerView();
    private int[] uploadedOrder;
    private boolean pictureChanged = true;
    private boolean meshChanged = true;
    private boolean fitPending = true;
    private boolean glFailed;
    private boolean panning;
    private boolean toolPressed;
    private int lastX;
    private int lastY;
    private boolean pointerInside;
    private int pointerX;
    private int pointerY;

    public SceneView(EditorSession model, Tool initialTool, Reporter reporter) {
        this.model = model;
        this.tool = initialTool;
        this.reporter = reporter;
        GLCapabilities caps = new GLCapabilities(GlSupport.profile());
        panel = new TimedGlPanel(caps, frameTimes, g -> PartLayerView.paintStroke(g, tool, camera));
        panel.setFocusable(true);
        panel.addGLEventListener(new Listener());
        Mouse mouse = new Mouse();
        panel.addMouseListener(mouse);
        panel.addMouseMotionListener(mouse);
        panel.addMouseWheelListener(mouse);
        panel.setPreferredSize(new java.awt.Dimension(900, 700));
        model.addListener(this);
    }

    /** The Swing component. */
    public GLJPanel component() {
        return panel;
    }

    // ------------------------------------------------------------------ ToolContext

    @Override
    public EditorSession model() {
        return model;
    }

    @Override
    public Camera camera() {
        return camera;
    }

    @Override
    public Picker.Hit pick(double screenX, double screenY) {
        camera.ray(screenX, screenY, ray);
        float[] bones = showBones || model.mode() == Mode.FIT ? model.display().segments() : null;
        return picker.pick(ray, camera.unitsPerPixel(), model.controlPoints(), bones, model.selectedBone(), hit);
    }

    @Override
    public Ray ray(double screenX, double screenY) {
        return camera.ray(screenX, screenY, ray);
    }

    @Override
    public double rotationStep() {
        return rotationStep;
    }

    @Override
    public void repaint() {
        panel.repaint();
        for (Runnable r : viewListeners) {
            r.run();
        }
    }

    // ------------------------------------------------------------------ settings

    public Tool tool() {
        return tool;
    }

    /** Makes {@code t} the active tool, abandoning a gesture of the previous one. */
    public void setTool(Tool t) {
        if (t == tool) {
            return;
        }
        if (toolPressed) {
            tool.cancel(this);
            toolPressed = false;
        }
        tool = t;
        if (t.mode() != null) {
            model.setMode(t.mode());
        }
        panel.setCursor(Cursor.getDefaultCursor());
        repaint();
    }

    /** Abandons the gesture under way, if any (before undo, on Escape). */
    public void cancelGesture() {
        if (toolPressed) {
            tool.cancel(this);
            toolPressed = false;
        }
        panning = false;
    }

    public void setRotationStep(double radians) {
        if (!(radians > 0) || radians > Math.PI) {
            throw new IllegalArgumentException("the rotation step must be between 0 and 180 degrees, got " + Math.toDegrees(radians));
        }
        rotationStep = radians;
        repaint();
    }

    public boolean showBones() {
        return showBones;
    }

    public void setShowBones(boolean show) {
        showBones = show;
        repaint();
    }

    public boolean showWireframe() {
        return showWireframe;
    }

    public void setShowWireframe(boolean show) {
        showWireframe = show;
        repaint();
    }

    public boolean showWeights() {
        return showWeights;
    }

    /** Shows the weight map as a heat map over the picture. */
    public void setShowWeights(boolean show) {
        showWeights = show;
        heatMap.stale();
        repaint();
    }

    /** The heat map colours in use (r g b a per vertex), recomputed if stale; for tests. */
    float[] heatMap() {
        return heatMap.update(model);
    }

    /** The onion skin drawn behind the character: what it shows and whether it is shown. */
    OnionLayers onion() {
        return onion;
    }

    /** Told when the camera or view settings change (for the status bar). */
    public void addViewListener(Runnable r) {
        viewListeners.add(r);
    }

    /** Fits the picture into the view. */
    public void fitPicture() {
        if (panel.getWidth() <= 0) {
            fitPending = true;
            return;
        }
        camera.setViewport(panel.getWidth(), panel.getHeight());
        camera.fit(0, 0, model.picture().getWidth(), model.picture().getHeight(), FIT_MARGIN);
        fitPending = false;
        repaint();
    }

    /** Zooms about the view's centre. */
    public void zoom(double factor) {
        camera.zoomAt(panel.getWidth() / 2.0, panel.getHeight() / 2.0, factor);
        repaint();
    }

    /** Shows the picture at 100 %, centred. */
    public void actualSize() {
        camera.setViewport(panel.getWidth(), panel.getHeight());
        double w = model.picture().getWidth(), h = model.picture().getHeight();
        camera.set(w / 2 - panel.getWidth() / 2.0, h / 2 - panel.getHeight() / 2.0, 1);
        repaint();
    }

    /** Whether the mouse is over the view. */
    public boolean pointerInside() {
        return pointerInside;
    }

    /** The picture x under the mouse (the last position it was seen at over the view). */
    public double pointerPictureX() {
        return camera.toPictureX(pointerX);
    }

    /** The picture y under the mouse. */
    public double pointerPictureY() {
        return camera.toPictureY(pointerY);
    }

    /** What the view draws (for tests). */
    RenderStyle style() {
        return style;
    }

    /** Sets the brush outline in the style: at the mouse, with the brush's radius, while the brush is the tool. */
    private void updateBrushCircle() {
        if (tool.brushRadiusPx() > 0 && pointerInside && !panning) {
            style.brushCircle((float) pointerPictureX(), (float) pointerPictureY(),
                    (float) (tool.brushRadiusPx() / camera.scale()), BRUSH_CIRCLE_COLOR);
        } else {
            style.noBrushCircle();
        }
    }

    /** Durations of the frames drawn so far (the newest last). */
    FrameTimes frameTimes() {
        return frameTimes;
    }

    /** The screen point (in this view) where picture point (x, y) is shown. */
    public java.awt.Point toScreen(double x, double y) {
        return new java.awt.Point((int) Math.round(camera.toScreenX(x)), (int) Math.round(camera.toScreenY(y)));
    }

    @Override
    public void sessionChanged(java.util.Set<Change> c) {
        if (c.contains(Change.PICTURE) || c.contains(Change.SELECTION) || c.contains(Change.BINDING) || c.contains(Change.WEIGHTS)) {
            heatMap.stale();
        }
        if (c.contains(Change.PICTURE)) {
            pictureChanged = meshChanged = true;
            fitPicture();
        }
        panel.repaint();
    }

    /** Disposes the GL resources (the window is closing). */
    void destroy() {
        model.removeListener(this);
        panel.destroy();
    }

    // ------------------------------------------------------------------ GL

    private final class Listener implements GLEventListener {
        @Override
        public void init(GLAutoDrawable d) {
            try {
                renderer.init(d.getGL());
                onion.init(d.getGL(), renderer);
                partView.forget(true);
                pictureChanged = true;
                meshChanged = true;
            } catch (RuntimeException e) {
                glFailure(e);
            }
            restoreDefaultVertexArray(d);
        }

        @Override
        public void display(GLAutoDrawable d) {
            GL gl = d.getGL();
            if (glFailed || !renderer.isInitialized()) {
                gl.glClearColor(0.17f, 0.18f, 0.19f, 1f);
                gl.glClear(GL.GL_COLOR_BUFFER_BIT);
                return;
            }
            try {
                if (pictureChanged) {
                    renderer.setPicture(gl, model.picture());
                    pictureChanged = false;
                    partView.forget(false);
                }
                if (meshChanged) {
                    renderer.setMesh(gl, model.mesh());
                    onion.setMesh(gl, model.mesh());
                    meshChanged = false;
                    uploadedOrder = null;
                }
                renderer.updatePositions(gl, model.positions());
                boolean parts = partView.update(gl, renderer, model.parts(), model.picture(), showWireframe, showWeights,
                        model.selectedBone()); // the parts drawn carry their own wireframe and heat map
                int[] order = model.binding().triangleOrder();
                if (order != uploadedOrder) {
                    renderer.setTriangleOrder(gl, order);
                    uploadedOrder = order;
                }
                onion.update(gl, model, order);
                boolean fit = model.mode() == Mode.FIT;
                style.showBones(showBones || fit)
                        .boneSegments(model.display().segments())
                        .selectedBone(model.selectedBone())
                        .controlPoints(model.controlPoints()).controlPointColors(model.display().controlPointColors())
                        .showWireframe(showWireframe && !parts).pictureOpacity(fit ? 0.85f : 1f);
                updateBrushCircle();
                if (showWeights && !parts) {
                    float[] heat = heatMap.update(model); // allocates only when the mesh changed size
                    style.vertexColors(heat.length == 4 * model.mesh().vertexCount() ? heat : null);
                } else {
                    style.vertexColors(null);
                }
                renderer.draw(gl, (float) camera.viewX(), (float) camera.viewY(), (float) camera.viewWidth(),
                        (float) camera.viewHeight(), style);
                if (partView.uploading()) {
                    panel.repaint(); // the next parts are uploaded in the next frame
                }
            } catch (RuntimeException e) {
                glFailure(e);
            }
            restoreDefaultVertexArray(d);
        }

        @Override
        public void reshape(GLAutoDrawable d, int x, int y, int w, int h) {
            camera.setViewport(panel.getWidth(), panel.getHeight());
            if (fitPending) {
                camera.fit(0, 0, model.picture().getWidth(), model.picture().getHeight(), FIT_MARGIN);
                fitPending = false;
            }
            SwingUtilities.invokeLater(() -> viewListeners.forEach(Runnable::run));
        }

        @Override
        public void dispose(GLAutoDrawable d) {
            onion.dispose();
            try {
                renderer.dispose(d.getGL());
            } catch (RuntimeException e) {
                // the context is going away; nothing left to free
            }
        }

        /**
         * SceneRenderer leaves vertex array 0 bound; in a core profile JOGL's GLJPanel draws its
         * final blit with the context's default vertex array, so put that back.
         */
        private void restoreDefaultVertexArray(GLAutoDrawable d) {
            int vao = d.getContext().getDefaultVAO();
            if (vao != 0 && d.getGL().isGL3()) {
                d.getGL().getGL3().glBindVertexArray(vao);
            }
        }

        private void glFailure(RuntimeException e) {
            if (!glFailed) {
                glFailed = true;
                SwingUtilities.invokeLater(() -> reporter.failed("Draw the picture", e));
            }
        }
    }

    // ------------------------------------------------------------------ pointer

    private final class Mouse extends MouseAdapter {
        @Override
        public void mousePressed(MouseEvent e) {
            panel.requestFocusInWindow();
            if (SwingUtilities.isMiddleMouseButton(e) || (SwingUtilities.isLeftMouseButton(e) && e.isAltDown() && e.isControlDown())) {
                panning = true;
                lastX = e.getX();
                lastY = e.getY();
                panel.setCursor(Cursors.of(CursorKind.PAN));
                return;
            }
            if (SwingUtilities.isLeftMouseButton(e) && !toolPressed) {
                toolPressed = true;
                tool.pressed(SceneView.this, pointer(e));
                panel.setCursor(Cursors.of(tool.dragCursor()));
            }
        }

        @Override
        public void mouseEntered(MouseEvent e) {
            pointerAt(e);
        }

        @Override
        public void mouseExited(MouseEvent e) {
            pointerInside = false;
            if (tool.brushRadiusPx() > 0) { // the brush circle and the status bar's note follow the mouse
                SceneView.this.repaint();
            }
        }

        /** Follows the mouse; with the brush, the outline and the weight in the status bar follow it. */
        private void pointerAt(MouseEvent e) {
            pointerInside = true;
            pointerX = e.getX();
            pointerY = e.getY();
            if (tool.brushRadiusPx() > 0) { // the brush circle and the status bar's note follow the mouse
                SceneView.this.repaint();
            }
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            pointerAt(e);
            if (panning) {
                camera.panByScreen(e.getX() - lastX, e.getY() - lastY);
                lastX = e.getX();
                lastY = e.getY();
                repaint();
            } else if (toolPressed) {
                tool.dragged(SceneView.this, pointer(e));
            }
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (panning && !SwingUtilities.isLeftMouseButton(e) || panning && !toolPressed) {
                panning = false;
            } else if (toolPressed && SwingUtilities.isLeftMouseButton(e)) {
                toolPressed = false;
                tool.released(SceneView.this, pointer(e));
            }
            panel.setCursor(Cursors.of(tool.hoverCursor(SceneView.this, pointer(e))));
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            pointerAt(e);
            panel.setCursor(Cursors.of(tool.hoverCursor(SceneView.this, pointer(e))));
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            double notches = e.getPreciseWheelRotation();
            camera.zoomAt(e.getX(), e.getY(), Math.pow(WHEEL_ZOOM, -notches));
            repaint();
        }

        private Pointer pointer(MouseEvent e) {
            return new Pointer(e.getX(), e.getY(), e.isShiftDown(), e.isControlDown(), e.isAltDown());
        }
    }
}
