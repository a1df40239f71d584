/**
 * Operations on a character's picture itself (not its mesh or skeleton): making a flat background
 * transparent. Core: knows nothing of the editor, the renderer or the command line.
 */
package org.posegen.picture;
