"""Exit statuses of the `pomegranate` command and the one error type its subcommands
raise: a message the user can act on, printed as one line, and the status to exit with.
"""

EXIT_OK = 0             # done; for `compare`, every compared frame identical
EXIT_DIFFERENT = 1      # `compare`: at least one frame differs from native
EXIT_USAGE = 2          # a bad invocation: unknown option, invalid setting, unusable input file
EXIT_SETUP = 3          # the layer, a helper or a needed program is missing or did not load
EXIT_RUN_FAILED = 4     # `compare`: a run failed, timed out or did not produce a chosen frame
EXIT_NOT_EXECUTABLE = 126
EXIT_NOT_FOUND = 127    # the program to run does not exist (as a shell says)

EXIT_STATUS_TEXT = """exit status:
  0    done (compare: every chosen frame identical to native)
  1    compare: a frame differs from native (native, layer and difference images written)
  2    bad invocation: unknown option, invalid setting, missing program, unusable file
  3    set-up problem: the layer or a helper is not built, a needed program is missing
  4    compare: a run failed or timed out, or a chosen frame was never presented
  126  the program is not executable; 127 the program does not exist
  run: otherwise the program's own exit status (128 + N when signal N ended it)"""


class CommandError(Exception):
    """What went wrong, in one line, and the exit status that says so."""

    def __init__(self, message, status=EXIT_USAGE):
        super().__init__(message)
        self.message = message
        self.status = status


def usage(message):
    return CommandError(message, EXIT_USAGE)


def setup(message):
    return CommandError(message, EXIT_SETUP)
