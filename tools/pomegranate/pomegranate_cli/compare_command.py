"""`pomegranate compare`: a program, or a gfxreconstruct trace, run natively and through
the layer on the same driver, and the chosen frames compared exactly (RGB; alpha is not
part of what is shown). A trace's frames are gfxrecon-replay's screenshots; a program's
are written by the frame-dump layer (tools/frame_dump), which sits nearest the driver in
both runs, so it sees what reaches the present. Writes, under --out:

    native/frame_N.png, layer/frame_N.png   every compared frame
    difference/frame_N.png                  where they differ (tools/image_compare)
    native.log, layer.log, statistics.json  the runs' output and the layer's statistics
"""

import argparse
import glob
import os
import re
import shutil
import subprocess
import time

from . import launch, settings, summary
from .display import Display
from .errors import EXIT_DIFFERENT, EXIT_OK, EXIT_RUN_FAILED, EXIT_STATUS_TEXT, CommandError, setup, usage

DESCRIPTION = """Runs a program, or replays a gfxreconstruct trace, twice on lavapipe: natively and
through the Pomegranate-VK layer; compares the chosen frames exactly and says, per frame,
whether they are identical. Without a display a private Xvfb is started."""

EPILOG = """examples:
  pomegranate compare tests/data/traces/vkcube_50f.gfxr
  pomegranate compare --frames 1,10,20 --pipelines 16 --out cmp tests/data/traces/sw_texture.gfxr
  pomegranate compare --frames 1,30 -- vkcube --c 30

frames: 1-based present counts, comma-separated, ranges allowed (1-3,10). Default: a
trace's first, middle and last frame; a program's first frame.

""" + EXIT_STATUS_TEXT

MAX_FRAMES = 1000


def _positive_seconds(text):
    try:
        value = float(text)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError("expected a positive number of seconds, got '%s'" % text)
    return value


def add_parser(subparsers):
    p = subparsers.add_parser("compare", help="run natively and through the layer, compare chosen frames",
                              description=DESCRIPTION, epilog=EPILOG,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--frames", metavar="LIST", help="frames to compare (see below)")
    p.add_argument("--out", metavar="DIR", default="pomegranate-compare",
                   help="where images, logs and statistics go (default ./pomegranate-compare)")
    p.add_argument("--timeout", metavar="S", type=_positive_seconds, help="seconds each run may take (default: no limit)")
    settings.add_layer_options(p)
    launch.add_driver_option(p)
    launch.add_opengl_option(p)
    p.add_argument("--no-xvfb", action="store_true", help="never start a private Xvfb")
    p.add_argument("target", nargs="...", metavar="TRACE.gfxr | -- PROGRAM [ARGS...]",
                   help="a gfxreconstruct trace, or a program and its arguments after --")
    p.set_defaults(handler=compare)


def parse_frames(text):
    frames = set()
    for part in text.split(","):
        m = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not m or int(m.group(1)) < 1 or (m.group(2) and int(m.group(2)) < int(m.group(1))):
            raise usage("invalid --frames '%s': expected frame numbers from 1, comma-separated, "
                        "ranges as 3-7 (e.g. 1,10,20)" % text)
        first = int(m.group(1))
        frames.update(range(first, int(m.group(2) or first) + 1))
    if len(frames) > MAX_FRAMES:
        raise usage("--frames '%s' names %d frames; at most %d are compared" % (text, len(frames), MAX_FRAMES))
    return sorted(frames)


def trace_frame_count(trace):
    """Total frames of a trace from gfxrecon-info, or None when it cannot tell."""
    info = shutil.which("gfxrecon-info")
    if not info:
        return None
    try:
        out = subprocess.run([info, trace], capture_output=True, text=True, timeout=120).stdout
    except (OSError, subprocess.TimeoutExpired):
        return None
    m = re.search(r"Total frames:\s*(\d+)", out)
    return int(m.group(1)) if m else None


class Target:
    """What is compared: the command of each run and where its frames appear."""

    def __init__(self, args, locations):
        words = args.target
        if len(words) == 1 and words[0] != "--" and words[0].endswith(".gfxr"):
            self.trace = words[0]
            if not os.path.isfile(self.trace):
                raise usage("trace '%s' does not exist" % self.trace)
            replay = launch.require_tool("gfxrecon-replay", "gfxreconstruct")
            total = trace_frame_count(self.trace)
            if args.frames:
                self.frames = parse_frames(args.frames)
            else:
                self.frames = sorted({1, (total + 1) // 2, total}) if total else [1]
            if total and self.frames[-1] > total:
                raise usage("--frames: frame %d asked for, but the trace has %d frames" % (self.frames[-1], total))
            listed = ",".join(str(f) for f in self.frames)
            # The replay ends when the frame after the last compared one begins.
            self.command = [replay, "--screenshots", listed, "--screenshot-dir", "{frames}",
                            "--measurement-frame-range", "1-%d" % (self.frames[-1] + 1),
                            "--quit-after-measurement-range", os.path.abspath(self.trace)]
            self.helper = None
            self.patterns = ("screenshot_frame_%d.bmp",)
            self.name = os.path.basename(self.trace)
        else:
            self.trace = None
            if words and words[0] != "--" and len(words) == 1 and not shutil.which(words[0]) \
                    and not os.path.exists(words[0]):
                raise usage("'%s' is neither a trace (*.gfxr) nor a program; a program goes after --" % words[0])
            self.command = launch.split_program(words)
            self.command[0] = launch.find_program(self.command[0])
            self.frames = parse_frames(args.frames) if args.frames else [1]
            self.helper = launch.frame_dump_layer(locations)
            # One file a frame, or one a swapchain when a present shows several.
            self.patterns = ("frame_%d.png", "frame_%d_swapchain*.png")
            self.name = " ".join(self.command)

    def run_command(self, frames_dir):
        return [frames_dir if word == "{frames}" else word for word in self.command]

    def environment(self, env, frames_dir):
        env = dict(env)
        env["VK_LOADER_DEBUG"] = "error,warn,info"   # the insertion check reads it
        if self.helper:
            env["POM_FRAME_DUMP_FRAMES"] = ",".join(str(f) for f in self.frames)
            env["POM_FRAME_DUMP_DIR"] = frames_dir
        return env

    def frame_files(self, frames_dir, frame):
        return sorted(path for pattern in self.patterns for path in glob.glob(os.path.join(frames_dir, pattern % frame)))


def _prepare_out(out):
    if os.path.exists(out) and not os.path.isdir(out):
        raise usage("--out %s exists and is not a directory" % out)
    os.makedirs(out, exist_ok=True)
    for name in ("native", "layer", "difference", "raw-native", "raw-layer"):
        shutil.rmtree(os.path.join(out, name), ignore_errors=True)
    for name in ("native.log", "layer.log", "statistics.json"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))


def _image_tool(locations, *arguments):
    result = subprocess.run([locations["image_tool"]] + list(arguments), capture_output=True, text=True)
    return result.returncode, (result.stdout + result.stderr).strip()


def compare(args, locations, progress):
    target = Target(args, locations)
    layer_settings = settings.layer_environment(args)
    launch.require_file(locations["image_tool"], "the image tool", "build it first: cmake --build build")
    out = os.path.abspath(args.out)
    _prepare_out(out)
    layer_settings["POMEGRANATE_STATS"] = os.path.join(out, "statistics.json")
    progress.total = 3
    failures = []
    with Display(allow_xvfb=not args.no_xvfb) as display:
        envs = launch.Environments(locations, args.driver, layer_settings, helper_layer=target.helper,
                                   extra=dict(display.env, **launch.opengl_environment(args.opengl)))
        progress.note("%s, frames %s, %s; output in %s" % (target.name, ",".join(map(str, target.frames)),
                                                           display.description, out))
        for label, env in (("native", envs.native), ("layer", envs.layer)):
            frames_dir = os.path.join(out, "raw-" + label)
            os.makedirs(frames_dir)
            log_path = os.path.join(out, label + ".log")
            progress.step("%s run%s" % (label, " (mode %s, n = %s)" % (
                layer_settings.get("POMEGRANATE_MODE", "pomegranate"),
                layer_settings.get("POMEGRANATE_PIPELINES", "4")) if label == "layer" else ""))
            started = time.monotonic()
            process = launch.start(target.run_command(frames_dir), target.environment(env, frames_dir), log_path)
            code = progress.wait(process, label + " run", args.timeout)
            seconds = time.monotonic() - started
            if code is None:
                failures.append("the %s run took more than %g s and was stopped (log: %s)" % (label, args.timeout,
                                                                                               log_path))
            elif code != 0:
                failures.append("the %s run ended with %s (log: %s)" % (
                    label, "exit status %d" % code if code > 0 else launch.signal_name(code), log_path))
            else:
                progress.note("%s run: %.2f s" % (label, seconds))
            if label == "layer":
                missing = launch.layers_inserted(log_path, [launch.LAYER_NAME])
                if missing:
                    raise setup("the Vulkan loader did not load %s (see %s)" % (missing[0], log_path))
            with open(log_path, encoding="utf-8", errors="replace") as f:
                errors = [line.strip() for line in f if re.match(r"^\[gfxrecon\] (ERROR|FATAL)", line)]
            if errors:
                failures.append("the %s replay reported errors: %s" % (label, errors[0]))

    progress.step("comparing %d frame(s)" % len(target.frames))
    different = 0
    for frame in target.frames:
        native_files = target.frame_files(os.path.join(out, "raw-native"), frame)
        layer_files = target.frame_files(os.path.join(out, "raw-layer"), frame)
        if not native_files or not layer_files:
            failures.append("frame %d was not %s (a program that presents fewer frames?)"
                            % (frame, "captured" if target.trace else "presented in the %s run" %
                               ("native" if not native_files else "layer")))
            continue
        for native_raw, layer_raw in zip(native_files, layer_files):
            base = os.path.splitext(os.path.basename(layer_raw))[0].replace("screenshot_", "")
            images = {}
            for label, raw in (("native", native_raw), ("layer", layer_raw)):
                os.makedirs(os.path.join(out, label), exist_ok=True)
                images[label] = os.path.join(out, label, base + ".png")
                code, text = _image_tool(locations, "convert", raw, images[label])
                if code != 0:
                    raise CommandError("cannot convert %s: %s" % (raw, text), EXIT_RUN_FAILED)
            os.makedirs(os.path.join(out, "difference"), exist_ok=True)
            diff = os.path.join(out, "difference", base + ".png")
            code, text = _image_tool(locations, "compare", images["native"], images["layer"], diff)
            if code == 0:
                progress.note("%s: identical" % base)
            elif code == 1:
                different += 1
                detail = text.splitlines()[-1] if text else "the images differ"
                if detail.startswith("DIFFERENT"):
                    detail = detail.split(":", 1)[-1].strip()
                progress.note("%s: DIFFERENT: %s" % (base, detail))
            else:
                raise CommandError("cannot compare %s: %s" % (base, text), EXIT_RUN_FAILED)
    for label in ("native", "layer"):
        shutil.rmtree(os.path.join(out, "raw-" + label), ignore_errors=True)
    if os.path.isdir(os.path.join(out, "difference")) and not os.listdir(os.path.join(out, "difference")):
        os.rmdir(os.path.join(out, "difference"))

    stats = os.path.join(out, "statistics.json")
    if os.path.exists(stats):
        lines, _ = summary.passes_lines(summary.load_document(stats))
        for line in lines:
            progress.note(line)
    for failure in failures:
        progress.note("FAILED: " + failure)
    compared = len(target.frames) - sum(1 for f in failures if f.startswith("frame "))
    if failures:
        progress.note("result: %d frame(s) compared, %d different, and the runs had problems" % (compared, different))
        return EXIT_RUN_FAILED
    if different:
        progress.note("result: %d of %d frame(s) DIFFERENT from native; images in %s" % (different, compared, out))
        return EXIT_DIFFERENT
    progress.note("result: all %d frame(s) identical to native; images in %s" % (compared, out))
    return EXIT_OK
