"""`pomegranate run`: one program under the layer, nothing else to set up, and at its exit
a summary of what the Pomegranate machine did (summary.py). The program keeps the
terminal (its output, its input); the command's own lines go to stderr.
"""

import argparse
import os
import tempfile
import time

from . import launch, settings, summary
from .display import Display
from .errors import EXIT_STATUS_TEXT, usage

DESCRIPTION = """Runs PROGRAM under the Pomegranate-VK layer (VK_LAYER_POMEGRANATE_sort_everywhere)
with the settings given, on lavapipe, and when it exits prints what the model did: render
passes on the machine and on the driver (with the reasons), the load balance of each unit
type, the traffic of each network, the machine's time against the program's. Without a
display (no DISPLAY), a private Xvfb is started for the program."""

EPILOG = """examples:
  pomegranate run -- vkcube --c 30
  pomegranate run --pipelines 16 --stats vkcube.json -- vkcube --c 30
  pomegranate run --arch sort-last --vis fragment -- ./my_app --frames 10
  pomegranate run --opengl -- glxgears

""" + EXIT_STATUS_TEXT


def add_parser(subparsers):
    p = subparsers.add_parser("run", help="run a program under the layer and summarise what the model did",
                              description=DESCRIPTION, epilog=EPILOG,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    settings.add_layer_options(p)
    p.add_argument("--stats", metavar="FILE",
                   help="keep the statistics JSON in FILE (docs/statistics.md; default: a temporary file)")
    launch.add_driver_option(p)
    launch.add_opengl_option(p)
    p.add_argument("--no-xvfb", action="store_true", help="never start a private Xvfb")
    p.add_argument("--quiet", action="store_true", help="no summary, only the program's exit status")
    p.add_argument("program", nargs="...", metavar="-- PROGRAM [ARGS...]", help="the program and its arguments")
    p.set_defaults(handler=run)


def run(args, locations, progress):
    command = launch.split_program(args.program)
    command[0] = launch.find_program(command[0])
    layer_settings = settings.layer_environment(args)
    stats_path = os.path.abspath(args.stats) if args.stats else None
    temporary = None
    if stats_path:
        parent = os.path.dirname(stats_path)
        if not os.path.isdir(parent):
            raise usage("cannot write --stats %s: directory %s does not exist" % (args.stats, parent))
    else:
        temporary = tempfile.mkdtemp(prefix="pomegranate-run-")
        stats_path = os.path.join(temporary, "statistics.json")
    layer_settings["POMEGRANATE_STATS"] = stats_path
    try:
        if os.path.exists(stats_path):
            os.remove(stats_path)   # so that what is read afterwards is this run's
        with Display(allow_xvfb=not args.no_xvfb) as display:
            extra = dict(display.env, **launch.opengl_environment(args.opengl))
            envs = launch.Environments(locations, args.driver, layer_settings, extra=extra)
            mode = layer_settings.get("POMEGRANATE_MODE", "pomegranate")
            progress.note("running %s through the layer (mode %s, n = %s, %s, %s)"
                          % (" ".join(command), mode, layer_settings.get("POMEGRANATE_PIPELINES", "4 (default)"),
                             "driver " + args.driver, display.description))
            started = time.monotonic()
            process = launch.start(command, envs.layer)
            code = progress.wait(process, os.path.basename(command[0]))
            seconds = time.monotonic() - started
        status = launch.exit_status(code)
        ending = ("exit status %d" % code) if code >= 0 else "killed by %s" % launch.signal_name(code)
        progress.note("%s: %s after %.2f s" % (os.path.basename(command[0]), ending, seconds))
        if not args.quiet:
            if os.path.exists(stats_path):
                for line in summary.summary_lines(stats_path, seconds):
                    progress.note(line)
                if args.stats:
                    progress.note("statistics: %s" % stats_path)
            else:
                progress.note("no statistics: the program ended without destroying its Vulkan device "
                              "(the layer writes them at vkDestroyDevice), or never created one")
        return status
    finally:
        if temporary:
            for name in os.listdir(temporary):
                os.remove(os.path.join(temporary, name))
            os.rmdir(temporary)
