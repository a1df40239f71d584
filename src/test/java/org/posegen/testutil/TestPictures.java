package org.posegen.testutil;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.posegen.io.PictureIO;

/** Pictures the tests write: a character without transparency, as a camera or a scanner gives it. */
public final class TestPictures {
    private TestPictures() {
    }

    /** The fit test set's clip-art kid on a white background, written as the JPEG {@code file}. */
    public static Path kidOnWhiteJpeg(Path file) throws IOException {
        BufferedImage kid = PictureIO.read(Path.of("src/test/resources/fit/kid.png"));
        BufferedImage flat = new BufferedImage(kid.getWidth(), kid.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = flat.createGraphics();
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, flat.getWidth(), flat.getHeight());
        g.drawImage(kid, 0, 0, null);
        g.dispose();
        ImageIO.write(flat, "jpg", file.toFile());
        return file;
    }
}
