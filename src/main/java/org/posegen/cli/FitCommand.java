package org.posegen.cli;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.posegen.io.Home;
import org.posegen.io.InputException;
import org.posegen.io.OutputTarget;
import org.posegen.io.PictureIO;
import org.posegen.io.RigIO;
import org.posegen.skeleton.fit.BipedFit;
import org.posegen.skeleton.fit.FitException;
import org.posegen.skeleton.fit.FitResult;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** Fits the biped to a picture's silhouette and writes the rig. */
@Command(name = "fit", mixinStandardHelpOptions = true,
        description = {"Fit the 19-bone biped to a character picture automatically, from its alpha channel (the outline), the drawn"
                + " lines where an arm lies over the body and the colours where a garment hides the hips, and write the rig.",
                "Needs one character standing upright with a head, two arms and two legs (they may touch the body); "
                        + "joints the outline does not show clearly are listed as unsure (check them in the editor)."})
final class FitCommand implements Callable<Integer> {
    @Option(names = "--image", paramLabel = "IMG", description = "Character picture (PNG, JPEG, GIF, BMP or TIFF). Default: the default character.")
    Path image;

    @Option(names = "--out", required = true, paramLabel = "RIG.json", description = "Rig file to write.")
    Path out;

    @Option(names = "--report", description = "Print each joint with its position and confidence (0..1), the unsure joints, and what was ignored.")
    boolean report;

    @Override
    public Integer call() {
        Path file = image != null ? image : Home.defaultPicture();
        OutputTarget.file(out, ".json", file);
        FitResult r = fit(file, PictureIO.read(file));
        RigIO.write(out, r.rig());
        if (report) {
            System.out.print(r.report());
        }
        System.out.println("wrote " + out + " (" + r.rig().boneCount() + " bones"
                + (r.unsure().isEmpty() ? "" : "; unsure: " + String.join(", ", r.unsure())) + ")");
        return 0;
    }

    /** Fits a picture read from {@code file}. @throws InputException naming the file when it cannot be fitted */
    /**
     * {@link #fit}, and a note on {@code err} naming the joints the fit is unsure of (the automatic fit
     * behind {@code --image}: on the command line the user does not see them drawn red).
     */
    static FitResult fitNoting(Path file, BufferedImage picture, java.io.PrintWriter err) {
        FitResult fit = fit(file, picture);
        java.util.List<String> unsure = fit.unsureLabels();
        if (!unsure.isEmpty()) {
            err.println("posegen: note: the skeleton fitted to " + file.getFileName() + " may be off at the " + String.join(", ", unsure)
                    + " (see: posegen fit --image IMG --out RIG.json --report; correct RIG.json, then pass --rig)");
        }
        return fit;
    }

    static FitResult fit(Path file, BufferedImage picture) {
        try {
            return BipedFit.fit(picture);
        } catch (FitException e) {
            throw new InputException(file, "cannot fit the biped: " + e.getMessage() + (!e.shape() ? "" : ". Place the bones by hand"
                    + " instead: open the picture in the editor (posegen " + file.getFileName() + "), drag the skeleton's points"
                    + " onto the character, File > Save Rig, then pass --rig"), e);
        }
    }
}
