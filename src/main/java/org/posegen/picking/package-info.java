/**
 * Picking: which bone or control point lies under the mouse. A mouse position becomes a {@link
 * org.posegen.picking.Ray} from the {@link org.posegen.picking.Camera} (unprojected through the
 * inverse view-projection); {@link org.posegen.picking.Picker} tests it against the triangles of
 * each bone's mesh and each control point's quad with the Moeller-Trumbore test in {@link
 * org.posegen.picking.RayTriangle} (thesis 5.6). No Swing or GL here.
 */
package org.posegen.picking;
