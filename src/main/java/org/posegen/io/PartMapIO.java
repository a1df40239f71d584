package org.posegen.io;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import java.util.Base64;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * A part map inside a project file: {@code {"encoding": "u16-deflate-base64", "width": W,
 * "height": H, "parts": [part names in part order], "data": ...}}, the data one little-endian
 * unsigned 16-bit number per pixel, row by row (0 for no part, else the part number plus 1),
 * deflated and base64-encoded. Read back only for the same picture size, the same parts (by name,
 * in order) and with exactly the picture's non-transparent pixels in a part.
 */
public final class PartMapIO {
    public static final String ENCODING = "u16-deflate-base64";
    private static final String CTX = "parts: map: ";

    private PartMapIO() {
    }

    /**
     * The JSON object of a part map.
     *
     * @param partNames the parts' names in part order
     * @param labels    the part of each pixel, row by row, -1 for none
     */
    public static ObjectNode toJson(int width, int height, List<String> partNames, short[] labels) {
        if (labels.length != width * height) {
            throw new IllegalArgumentException("part labels have " + labels.length + " pixels, the picture " + width * height);
        }
        ObjectNode o = Json.mapper().createObjectNode();
        o.put("encoding", ENCODING);
        o.put("width", width);
        o.put("height", height);
        var names = o.putArray("parts");
        partNames.forEach(names::add);
        ByteBuffer raw = ByteBuffer.allocate(2 * labels.length).order(ByteOrder.LITTLE_ENDIAN);
        for (short l : labels) {
            raw.putShort((short) (l + 1));
        }
        o.put("data", Base64.getEncoder().encodeToString(WeightsIO.deflate(raw.array())));
        return o;
    }

    /**
     * The labels of a saved part map (one per pixel, -1 for no part), checked against the picture
     * and the rig's parts.
     *
     * @param file      named in error messages (the project file)
     * @param partNames the rig's parts' names in part order
     * @throws InputException when the object is malformed or made for another picture or rig
     */
    public static short[] labels(Path file, JsonNode node, List<String> partNames, BufferedImage picture) {
        if (node == null || !node.isObject()) {
            throw new InputException(file, CTX + "must be a JSON object");
        }
        Json.onlyFields(file, node, List.of("encoding", "width", "height", "parts", "data"), CTX);
        JsonNode enc = Json.field(file, node, "encoding", CTX);
        if (!ENCODING.equals(enc.asText())) {
            throw new InputException(file, CTX + "unknown encoding " + Json.brief(enc) + " (known: " + ENCODING + ")");
        }
        int w = picture.getWidth(), h = picture.getHeight();
        JsonNode wn = Json.field(file, node, "width", CTX), hn = Json.field(file, node, "height", CTX);
        if (!wn.isIntegralNumber() || !hn.isIntegralNumber()) {
            throw new InputException(file, CTX + "\"width\" and \"height\" must be whole numbers of pixels, got "
                    + Json.brief(wn) + " and " + Json.brief(hn));
        }
        if (wn.asLong() != w || hn.asLong() != h) {
            throw new InputException(file, CTX + "made for a " + Json.brief(wn) + "x" + Json.brief(hn) + " picture, the picture is "
                    + w + "x" + h);
        }
        JsonNode names = Json.field(file, node, "parts", CTX);
        int n = partNames.size();
        if (!names.isArray() || names.size() != n) {
            throw new InputException(file, CTX + "\"parts\" must list the rig's " + n + " parts by name");
        }
        for (int p = 0; p < n; p++) {
            if (!names.get(p).asText().equals(partNames.get(p))) {
                throw new InputException(file, CTX + "part " + (p + 1) + " is " + Json.brief(names.get(p)) + ", the rig's is '"
                        + partNames.get(p) + "' (was the rig changed?)");
            }
        }
        byte[] packed;
        try {
            packed = Base64.getDecoder().decode(Json.field(file, node, "data", CTX).asText());
        } catch (IllegalArgumentException e) {
            throw new InputException(file, CTX + "\"data\" is not base64 (" + e.getMessage() + ")", e);
        }
        long pixels = (long) w * h;
        byte[] raw = WeightsIO.inflate(file, CTX, packed, 2 * pixels);
        if (raw.length != 2 * pixels) {
            throw new InputException(file, CTX + "\"data\" holds " + raw.length / 2 + " pixels, the picture " + pixels);
        }
        ByteBuffer b = ByteBuffer.wrap(raw).order(ByteOrder.LITTLE_ENDIAN);
        int[] argb = picture.getRGB(0, 0, w, h, null, 0, w);
        short[] labels = new short[w * h];
        for (int i = 0; i < labels.length; i++) {
            int v = b.getShort() & 0xFFFF;
            if (v > n) {
                throw new InputException(file, CTX + "pixel " + i % w + "," + i / w + " is in part " + v + " of " + n);
            }
            boolean clear = (argb[i] >>> 24) == 0;
            if (clear != (v == 0)) {
                throw new InputException(file, CTX + "pixel " + i % w + "," + i / w + (clear ? " is transparent but in a part"
                        : " is not transparent but in no part") + " (was the picture changed?)");
            }
            labels[i] = (short) (v - 1);
        }
        return labels;
    }
}
