"""`pomegranate`: arguments and dispatch. Every error a user can cause ends as one line on
stderr, `pomegranate: error: ...`, and an exit status of errors.py; anything else is a
bug and keeps its traceback.
"""

import argparse
import sys

from . import compare_command, report_command, run_command
from .errors import EXIT_STATUS_TEXT, EXIT_USAGE, CommandError
from .progress import Progress

DESCRIPTION = """Pomegranate-VK: run Vulkan programs (and OpenGL ones through zink) on a software
model of the Pomegranate sort-everywhere graphics architecture, compare them with native
lavapipe, and report the model's load balance and traffic."""

EPILOG = """commands:
  run      run a program under the layer; at exit, a summary of what the model did
  compare  run a program or a gfxreconstruct trace natively and through the layer,
           compare chosen frames (native / layer / difference images)
  report   statistics files to the HTML report

'pomegranate COMMAND --help' describes each.

""" + EXIT_STATUS_TEXT


class Parser(argparse.ArgumentParser):
    """argparse, with its errors in the command's one-line form and status."""

    def error(self, message):
        raise CommandError("%s (see %s --help)" % (message, self.prog), EXIT_USAGE)


def parser(version):
    p = Parser(prog="pomegranate", description=DESCRIPTION, epilog=EPILOG,
               formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version="pomegranate %s" % version)
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    run_command.add_parser(sub)
    compare_command.add_parser(sub)
    report_command.add_parser(sub)
    return p


def main(argv, locations):
    try:
        top = parser(locations.get("version", "?"))
        args, extra = top.parse_known_args(argv)
        if extra:
            raise CommandError("unrecognized arguments: %s (see pomegranate %s--help)"
                               % (" ".join(extra), args.command + " " if args.command else ""), EXIT_USAGE)
        if not args.command:
            raise CommandError("no command given: pomegranate run|compare|report ... (see pomegranate --help)",
                               EXIT_USAGE)
        return args.handler(args, locations, Progress())
    except CommandError as e:
        sys.stderr.write("pomegranate: error: %s\n" % e.message)
        return e.status
    except KeyboardInterrupt:
        sys.stderr.write("pomegranate: interrupted\n")
        return 130
