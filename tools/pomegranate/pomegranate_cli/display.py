"""A display for programs that open a window: the caller's, or, when there is none
(no DISPLAY, no WAYLAND_DISPLAY) and Xvfb is installed, a private Xvfb for the length of
the command. Its screen is 1920x1080: gfxrecon-replay 0.9.18 waits forever for a window
manager when a window is as wide or as tall as the screen (the Sascha Willems traces are
1280x720, tests/apps/xvfb_fixture.sh). Vulkan's WSI also wants an XDG_RUNTIME_DIR with
mode 0700; one is made when the caller has none.
"""

import os
import shutil
import subprocess
import tempfile

from .errors import setup

SCREEN = "1920x1080x24"


class Display:
    """Context manager; `env` holds the variables to add to the programs' environment and
    `description` says which display they get."""

    def __init__(self, allow_xvfb=True, progress=None):
        self.allow_xvfb = allow_xvfb
        self.progress = progress
        self.env = {}
        self.description = ""
        self._xvfb = None
        self._runtime_dir = None

    def __enter__(self):
        if not os.environ.get("XDG_RUNTIME_DIR"):
            self._runtime_dir = tempfile.mkdtemp(prefix="pomegranate-xdg-")
            os.chmod(self._runtime_dir, 0o700)
            self.env["XDG_RUNTIME_DIR"] = self._runtime_dir
        if os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"):
            self.description = "display %s" % (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
            return self
        if not self.allow_xvfb:
            self.description = "no display (DISPLAY is not set)"
            return self
        xvfb = shutil.which("Xvfb")
        if not xvfb:
            self.description = "no display (DISPLAY is not set, and Xvfb, Debian package xvfb, is not installed)"
            return self
        read_end, write_end = os.pipe()
        try:
            self._xvfb = subprocess.Popen([xvfb, "-displayfd", str(write_end), "-screen", "0", SCREEN,
                                           "-nolisten", "tcp"], pass_fds=(write_end,),
                                          stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                          stderr=subprocess.DEVNULL)
            os.close(write_end)
            write_end = -1
            number = b""
            while not number.endswith(b"\n"):
                chunk = os.read(read_end, 16)   # Xvfb writes its display number once it is ready
                if not chunk:
                    break
                number += chunk
        finally:
            os.close(read_end)
            if write_end >= 0:
                os.close(write_end)
        if not number.strip().isdigit():
            self.__exit__(None, None, None)
            raise setup("Xvfb did not start (run with a DISPLAY, or check that Xvfb runs)")
        self.env["DISPLAY"] = ":" + number.strip().decode()
        self.description = "a private Xvfb on %s (%s)" % (self.env["DISPLAY"], SCREEN)
        return self

    def __exit__(self, *exc):
        if self._xvfb:
            self._xvfb.terminate()
            try:
                self._xvfb.wait(10)
            except subprocess.TimeoutExpired:
                self._xvfb.kill()
                self._xvfb.wait()
            self._xvfb = None
        if self._runtime_dir:
            shutil.rmtree(self._runtime_dir, ignore_errors=True)
            self._runtime_dir = None
        return False
