package org.posegen.cli;

import java.io.PrintWriter;

import org.posegen.io.InputException;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The {@code posegen} command line. */
@Command(name = "posegen", mixinStandardHelpOptions = true, version = "Posegen 0.1",
        description = "Pose and animate a flat 2D character picture with a bone skeleton.",
        subcommands = {RenderCommand.class, AnimateCommand.class, WeightsCommand.class, BenchCommand.class})
public final class Main implements Runnable {

    public static void main(String[] args) {
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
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
        return cl.execute(args);
    }

    /** One line for the user: our own messages as they are, anything else with its type. */
    static String describe(Throwable ex) {
        if (ex instanceof InputException || ex instanceof CliFailure) {
            return ex.getMessage();
        }
        String m = ex.getMessage();
        return (m == null ? ex.getClass().getSimpleName() : m);
    }

    @Override
    public void run() {
        new CommandLine(this).usage(System.out);
    }

    /** A failure that is not one input file's, said in one line. */
    static final class CliFailure extends RuntimeException {
        CliFailure(String message) {
            super(message);
        }
    }
}
