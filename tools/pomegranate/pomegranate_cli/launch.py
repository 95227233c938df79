"""Starting the programs: finding the program, the driver, and the environments of a
native run and of a run through the layer (and the frame-dump layer, for `compare`).

A native run has no explicit layers at all, whatever the caller's environment says. A
layer run gets VK_ADD_LAYER_PATH and VK_INSTANCE_LAYERS for ours first (nearest the
application) and then any helper layer (nearest the driver). The driver is lavapipe by
default, the truth this project is held to; `--driver system` leaves the choice to the
loader.
"""

import glob
import os
import shutil
import signal
import subprocess

from .errors import (EXIT_NOT_EXECUTABLE, EXIT_NOT_FOUND, CommandError, setup, usage)

LAYER_NAME = "VK_LAYER_POMEGRANATE_sort_everywhere"
LAYER_MANIFEST = "VkLayer_pomegranate.json"
FRAME_DUMP_LAYER_NAME = "VK_LAYER_POMEGRANATE_frame_dump"
FRAME_DUMP_MANIFEST = "VkLayer_pomegranate_frame_dump.json"
LAVAPIPE_ICD_PATTERNS = ("/usr/share/vulkan/icd.d/lvp_icd.*.json", "/usr/local/share/vulkan/icd.d/lvp_icd.*.json")
# Variables that put layers into a process or choose them; a native run clears them.
LAYER_VARIABLES = ("VK_INSTANCE_LAYERS", "VK_ADD_LAYER_PATH", "VK_LAYER_PATH", "VK_LOADER_LAYERS_ENABLE",
                   "VK_LOADER_LAYERS_DISABLE")


def add_driver_option(parser):
    parser.add_argument("--driver", metavar="D", default="lavapipe",
                        help="lavapipe (default: Mesa's CPU driver, the truth the layer is held to) or system "
                             "(whatever the Vulkan loader picks)")


def add_opengl_option(parser):
    parser.add_argument("--opengl", action="store_true",
                        help="an OpenGL program: Mesa's zink (OpenGL on Vulkan) takes it, so its rendering "
                             "reaches the layer (MESA_LOADER_DRIVER_OVERRIDE=zink, LIBGL_ALWAYS_SOFTWARE=1: "
                             "zink accepts lavapipe only with it)")


def opengl_environment(enabled):
    return {"MESA_LOADER_DRIVER_OVERRIDE": "zink", "LIBGL_ALWAYS_SOFTWARE": "1"} if enabled else {}


def split_program(words, what="program"):
    """The words after `--`: the program and its arguments."""
    if words and words[0] == "--":
        words = words[1:]
    if not words:
        raise usage("no %s given: put it after --, e.g. pomegranate run -- vkcube --c 30" % what)
    return words


def find_program(name):
    """The program's path; a missing or non-executable one is an error with the shell's
    statuses."""
    if os.sep in name:
        if not os.path.exists(name):
            raise CommandError("program '%s' does not exist" % name, EXIT_NOT_FOUND)
        if os.path.isdir(name) or not os.access(name, os.X_OK):
            raise CommandError("program '%s' is not executable" % name, EXIT_NOT_EXECUTABLE)
        return name
    found = shutil.which(name)
    if not found:
        raise CommandError("program '%s' not found on PATH" % name, EXIT_NOT_FOUND)
    return found


def require_tool(name, package):
    found = shutil.which(name)
    if not found:
        raise setup("'%s' not found on PATH (Debian package %s)" % (name, package))
    return found


def require_file(path, what, hint):
    if not os.path.isfile(path):
        raise setup("%s not found at %s (%s)" % (what, path, hint))
    return path


def driver_environment(driver):
    if driver == "system":
        return {}
    if driver != "lavapipe":
        raise usage("invalid --driver '%s': expected lavapipe or system" % driver)
    for pattern in LAVAPIPE_ICD_PATTERNS:
        found = sorted(glob.glob(pattern))
        if found:
            return {"VK_DRIVER_FILES": found[0], "VK_ICD_FILENAMES": found[0]}
    raise setup("lavapipe's ICD manifest not found (Debian package mesa-vulkan-drivers); "
                "or run with --driver system")


class Environments:
    """The environments of the native and the layer run of one invocation."""

    def __init__(self, locations, driver, layer_settings, helper_layer=None, extra=None):
        self.layer_dir = locations["layer_manifest_dir"]
        require_file(os.path.join(self.layer_dir, LAYER_MANIFEST), "the layer's manifest",
                     "build it first: cmake --build build")
        base = dict(os.environ)
        for name in LAYER_VARIABLES:
            base.pop(name, None)
        base.update(driver_environment(driver))
        base.update(extra or {})
        self.native = dict(base)
        self.layer = dict(base)
        layers, paths = [LAYER_NAME], [self.layer_dir]
        if helper_layer:
            name, directory = helper_layer
            self.native["VK_INSTANCE_LAYERS"] = name
            self.native["VK_ADD_LAYER_PATH"] = directory
            layers.append(name)
            paths.append(directory)
        self.layer["VK_INSTANCE_LAYERS"] = ":".join(layers)
        self.layer["VK_ADD_LAYER_PATH"] = ":".join(paths)
        self.layer.update(layer_settings)


def frame_dump_layer(locations):
    directory = locations["frame_dump_manifest_dir"]
    require_file(os.path.join(directory, FRAME_DUMP_MANIFEST), "the frame-dump layer's manifest",
                 "build it first: cmake --build build --target VkLayer_pomegranate_frame_dump")
    return FRAME_DUMP_LAYER_NAME, directory


def exit_status(returncode):
    """A child's status as a shell gives it: 128 + N for signal N."""
    return 128 - returncode if returncode < 0 else returncode


def signal_name(returncode):
    try:
        return signal.Signals(-returncode).name
    except ValueError:
        return "signal %d" % -returncode


def start(command, env, log_path=None):
    """Popen of the program: its output to the terminal, or to log_path."""
    output = None
    if log_path:
        output = open(log_path, "wb")
    try:
        return subprocess.Popen(command, env=env, stdin=subprocess.DEVNULL if log_path else None,
                                stdout=output, stderr=subprocess.STDOUT if output else None)
    except PermissionError:
        raise CommandError("program '%s' is not executable" % command[0], EXIT_NOT_EXECUTABLE)
    except FileNotFoundError:
        raise CommandError("program '%s' does not exist" % command[0], EXIT_NOT_FOUND)
    finally:
        if output:
            output.close()


def layers_inserted(log_path, names):
    """The loader skips a VK_INSTANCE_LAYERS entry that fails to load and carries on, so a
    layer run could silently be a native one: with VK_LOADER_DEBUG=info it logs each
    insertion. Returns the names it did not insert."""
    try:
        with open(log_path, encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError:
        return list(names)
    return [n for n in names if 'Insert instance layer "%s"' % n not in text]
