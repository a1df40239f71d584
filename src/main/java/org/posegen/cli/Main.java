package org.posegen.cli;

import java.io.PrintWriter;
import java.nio.file.Path;

import org.posegen.editor.ui.EditorApp;
import org.posegen.io.InputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** The {@code posegen} command line. */
@Command(name = "posegen", mixinStandardHelpOptions = true, version = "Posegen 0.1",
        description = {"Pose and animate a flat 2D character picture with a bone skeleton.",
                "Without a subcommand, opens the editor: on the default character, or on PICTURE with the biped "
                        + "placed over it, or on a PROJECT.posegen file."},
        subcommands = {RenderCommand.class, AnimateCommand.class, PoseCommand.class, WeightsCommand.class, PartsCommand.class,
                ExportCommand.class, FitCommand.class, BenchCommand.class})
public final class Main implements Runnable {

    public static void main(String[] args) {
        if (CommandNames.opensNoWindow(args)) {
            // Commands never need a display: picture conversion must not touch X11 (a stale DISPLAY would kill it).
            System.setProperty("java.awt.headless", "true");
            // Offscreen rendering uses desktop GL; JOGL's EGL probe only prints a trace when no display answers.
            System.setProperty("jogl.disable.opengles", "true");
        }
        PrintWriter err = new PrintWriter(System.err, true);
        StderrProgress.sink = System.err;
        int code;
        try {
            code = run(args, new PrintWriter(System.out, true), err);
        } catch (Throwable t) {
            err.println("posegen: " + describe(t));
            err.flush();
            code = 1;
        }
        System.exit(code);
    }

    /** Runs the command line and returns the exit code: 0 ok, 1 bad input, 2 bad usage. */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new Main());
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
            if (ex instanceof CommandLine.ParameterException pe) {
                throw pe;
            }
            commandLine.getErr().println("posegen: " + describe(ex));
            commandLine.getErr().flush();
            return 1;
        });
        cl.setParameterExceptionHandler(Main::usageError);
        String typo = CommandNames.unknownCommand(args);
        if (typo != null) {
            err.println("posegen: " + typo);
            err.flush();
            return 2;
        }
        try {
            return cl.execute(args);
        } catch (Throwable e) { // an Error (out of memory, no display, native library) or a failing handler
            err.println("posegen: " + describe(e));
            err.flush();
            return 1;
        }
    }

    /**
     * A usage error in one line, with where to read the options (picocli would print the whole help
     * after it, burying the one line that matters): exit 2.
     */
    private static int usageError(CommandLine.ParameterException ex, String[] args) {
        CommandLine cl = ex.getCommandLine();
        PrintWriter err = cl.getErr();
        String suggestion = "";
        if (ex instanceof CommandLine.UnmatchedArgumentException u && !u.getSuggestions().isEmpty()) {
            suggestion = "; did you mean " + String.join(" or ", u.getSuggestions()) + "?";
        }
        err.println("posegen: " + CommandNames.oneLine(String.valueOf(ex.getMessage())) + suggestion
                + " (see: " + cl.getCommandSpec().qualifiedName() + " --help)");
        err.flush();
        return 2;
    }

    /** One line for the user: our own messages as they are, anything else with its type, never a stack trace. */
    static String describe(Throwable ex) {
        return CommandNames.oneLine(Failures.describe(ex));
    }

    @Parameters(index = "0", arity = "0..1", paramLabel = "PICTURE|PROJECT",
            description = "A picture (PNG, JPEG, GIF, BMP or TIFF) to fit the biped to, or a .posegen project, to open in the editor.")
    Path file;

    @Option(names = "--frame-times", paramLabel = "N",
            description = "Measure the editor: drag a bone for N frames in the real window, print the frame times and "
                    + "interaction timings, and close.")
    int frameTimes;

    @Option(names = "--dense", description = "With --frame-times: use the thesis's 153,600-triangle canvas (640x480, "
            + "2 px squares, untrimmed).")
    boolean dense;

    /** Opens the editor and returns when its window is closed. */
    @Override
    public void run() {
        EditorApp.launch(new EditorApp.Options(file, Math.max(0, frameTimes), dense));
    }

    /** A failure that is not one input file's, said in one line. */
    static final class CliFailure extends RuntimeException {
        CliFailure(String message) {
            super(message);
        }
    }
}
