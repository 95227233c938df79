"""Progress of a long command: one line per step with its number and the elapsed time
(what a log keeps), and, on a terminal, a live line while a program runs: a bar of the
steps done, the step, and how long it has run so far.
"""

import signal
import subprocess
import sys
import time

BAR_WIDTH = 20


class Progress:
    def __init__(self, total_steps=0, stream=None):
        self.stream = stream or sys.stderr
        self.total = total_steps
        self.done = 0
        self.start = time.monotonic()
        self.live = self.stream.isatty()

    def elapsed(self):
        return time.monotonic() - self.start

    def _write(self, line):
        self.stream.write(line + "\n")
        self.stream.flush()

    def step(self, text):
        """Starts the next step."""
        self.done += 1
        count = "%d/%d" % (self.done, self.total) if self.total else str(self.done)
        self._write("pomegranate: [%s %6.1fs] %s" % (count, self.elapsed(), text))

    def note(self, text):
        self._write("pomegranate:   " + text)

    def _bar(self, label, seconds):
        total = max(self.total, self.done, 1)
        filled = int(BAR_WIDTH * (self.done - 1) / total)
        return "\r  [%s%s] %d/%d %s %.0fs\033[K" % ("#" * filled, "." * (BAR_WIDTH - filled), self.done, total,
                                                  label, seconds)

    def wait(self, process, label, timeout=None):
        """Waits for `process`; returns its return code, or None when it ran past
        `timeout` seconds (it is then killed). Ctrl-C is passed on to it."""
        began = time.monotonic()
        try:
            while True:
                try:
                    code = process.wait(0.25)
                    break
                except subprocess.TimeoutExpired:
                    pass
                seconds = time.monotonic() - began
                if timeout and seconds > timeout:
                    process.kill()
                    process.wait()
                    code = None
                    break
                if self.live:
                    self.stream.write(self._bar(label, seconds))
                    self.stream.flush()
        except KeyboardInterrupt:
            process.send_signal(signal.SIGINT)
            try:
                process.wait(10)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
            raise
        finally:
            if self.live:
                self.stream.write("\r\033[K")
                self.stream.flush()
        return code
