/**
 * OpenGL rendering of the canvas (JOGL, GL 3.2 core profile, GLSL 150): {@link
 * org.posegen.render.GlSupport} finds the profile, {@link org.posegen.render.SceneRenderer} holds the
 * GL objects and draws into whatever context is current (the editor's GLJPanel or an offscreen
 * one), {@link org.posegen.render.OffscreenRenderer} renders into {@link java.awt.image.BufferedImage}s
 * for export and tests. No Swing here.
 */
package org.posegen.render;
