package org.posegen.export;

import java.util.List;

import org.posegen.animation.ResolvedClip;
import org.posegen.parts.PartedCharacter;
import org.posegen.scene.RiggedCharacter;

/**
 * What one export writes: a bound character (its picture, canvas, weights and current pose), the
 * clips chosen (none: the rig and the current pose only), and how many bone influences each vertex
 * keeps.
 *
 * @param character     the character; its skeleton's current pose is the pose exported with no clip
 * @param poseName      the current pose's name (null or "rest" when it is the rest pose)
 * @param clips         the clips to export as animations, in order, each resolved on the character's rig
 * @param maxInfluences bone influences kept per vertex (1..{@value InfluenceTable#MAX_SLOTS})
 * @param parts         the character cut into parts (each exported as its own mesh, slot and texture region), or
 *                      null for the one canvas
 */
public record ExportJob(RiggedCharacter character, String poseName, List<ResolvedClip> clips, int maxInfluences,
                        PartedCharacter parts) {
    /** The glTF limit for one attribute set and the usual engine default. */
    public static final int DEFAULT_INFLUENCES = 4;

    public ExportJob {
        clips = List.copyOf(clips);
        if (maxInfluences < 1 || maxInfluences > InfluenceTable.MAX_SLOTS) {
            throw new IllegalArgumentException("--max-influences must be 1 to " + InfluenceTable.MAX_SLOTS + ", got " + maxInfluences);
        }
        if (parts != null && parts.character() != character) {
            throw new IllegalArgumentException("the parts are of another character");
        }
    }

    /** A job without parts: the one canvas. */
    public ExportJob(RiggedCharacter character, String poseName, List<ResolvedClip> clips, int maxInfluences) {
        this(character, poseName, clips, maxInfluences, null);
    }

    /** The name of the exported character: the rig's name. */
    public String name() {
        return character.rig().name();
    }
}
