"""The layer's settings (README, Settings; runtime/common/settings.cpp) as options of
`run` and `compare`. They are checked here, before anything runs, so that a typo gives
one line and exit status 2 instead of the layer's log line and its default; the checks
take the same values and ranges the layer does.
"""

from .errors import usage

MODES = ("pomegranate", "capture", "passthrough")
ARCHITECTURES = ("pomegranate", "sort-first", "sort-middle-tiled", "sort-middle-interleaved", "sort-last")
VISUALISATIONS = ("off", "rasterizer", "fragment", "texture")
LOG_LEVELS = ("error", "warn", "info", "debug")
PROFILES = ("off", "kernels")
FIFOS = ("primitive", "texture", "fragment")
MAX_PIPELINES = 64
MAX_FIFO = 1 << 20


def add_layer_options(parser):
    group = parser.add_argument_group("the layer's settings (README, Settings)")
    group.add_argument("--pipelines", metavar="N",
                       help="parallel pipelines n, 1-%d (layer default 4)" % MAX_PIPELINES)
    group.add_argument("--mode", metavar="M", help="|".join(MODES) + " (default pomegranate)")
    group.add_argument("--arch", metavar="A", help="|".join(ARCHITECTURES) + " (default pomegranate)")
    group.add_argument("--vis", metavar="V", help="|".join(VISUALISATIONS) + ": tint pixels by unit (default off)")
    group.add_argument("--fifo", metavar="KIND=N", action="append", default=[],
                       help="FIFO entries, KIND one of %s, N 1-%d; repeatable" % ("|".join(FIFOS), MAX_FIFO))
    group.add_argument("--profile", metavar="P", help="|".join(PROFILES) + ": kernel timestamps (default off)")
    group.add_argument("--log", metavar="LEVEL", help="|".join(LOG_LEVELS) + " (default warn)")


def _choice(option, value, choices):
    if value not in choices:
        raise usage("invalid %s '%s': expected one of %s" % (option, value, ", ".join(choices)))
    return value


def _count(option, value, low, high):
    if not value.isdigit() or not low <= int(value) <= high:
        raise usage("invalid %s '%s': expected a whole number from %d to %d" % (option, value, low, high))
    return str(int(value))


def layer_environment(args):
    """The POMEGRANATE_* variables the options ask for (unset options are left to the
    layer's defaults and to the caller's environment)."""
    env = {}
    if args.pipelines is not None:
        env["POMEGRANATE_PIPELINES"] = _count("--pipelines", args.pipelines, 1, MAX_PIPELINES)
    if args.mode is not None:
        env["POMEGRANATE_MODE"] = _choice("--mode", args.mode, MODES)
    if args.arch is not None:
        env["POMEGRANATE_ARCH"] = _choice("--arch", args.arch, ARCHITECTURES)
    if args.vis is not None:
        env["POMEGRANATE_VIS"] = _choice("--vis", args.vis, VISUALISATIONS)
    if args.profile is not None:
        env["POMEGRANATE_PROFILE"] = _choice("--profile", args.profile, PROFILES)
    if args.log is not None:
        env["POMEGRANATE_LOG"] = _choice("--log", args.log, LOG_LEVELS)
    for entry in args.fifo:
        kind, sep, value = entry.partition("=")
        if not sep:
            raise usage("invalid --fifo '%s': expected KIND=N, KIND one of %s" % (entry, ", ".join(FIFOS)))
        _choice("--fifo kind", kind, FIFOS)
        env["POMEGRANATE_FIFO_" + kind.upper()] = _count("--fifo " + kind, value, 1, MAX_FIFO)
    return env
