#!/usr/bin/env python3
"""Tests of the `pomegranate` command (tools/pomegranate), run on the built launcher.

    test_pomegranate_cli.py --launcher build/bin/pomegranate [--apps] [unittest options]

Without --apps (CTest `cli.usage`, label unit): every bad invocation gives one line
`pomegranate: error: ...` and its documented exit status, each `--help` works, and
`report` writes a page from a statistics file and refuses files that are not ours. With
--apps (CTest `apps.cli.*`, programs with windows; the command starts its own Xvfb when
there is no display): `run -- vkcube --c 30` with its summary and statistics,
`compare` on the repository's vkcube trace (identical), on vkcube with the visualisation
on (different: exit status 1, a difference image), `report` on what `run` wrote, and
the command installed with `cmake --install` into a scratch prefix.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURE = os.path.join(ROOT, "tools", "report", "testdata", "nurbs-n4.json")
TRACE = os.path.join(ROOT, "tests", "data", "traces", "vkcube_50f.gfxr")
LAUNCHER = None
BUILD_DIR = None


def pomegranate(*arguments, timeout=600, cwd=None):
    env = dict(os.environ)
    preload = env.get("POM_APPS_PRELOAD")   # sanitizer builds: the layer needs ASan's runtime first
    if preload:
        env["LD_PRELOAD"] = preload
        env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":detect_leaks=0").lstrip(":")
    return subprocess.run([sys.executable, LAUNCHER] + list(arguments), capture_output=True, text=True,
                          timeout=timeout, cwd=cwd, env=env)


class Invocation(unittest.TestCase):
    """Bad invocations: one clear line on stderr, a non-zero documented status."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="pom-cli-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def assert_error(self, result, status, *phrases):
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        self.assertEqual(result.returncode, status, result.stderr)
        self.assertEqual(len(lines), 1, "expected one line, got:\n" + result.stderr)
        self.assertTrue(lines[0].startswith("pomegranate: error: "), lines[0])
        for phrase in phrases:
            self.assertIn(phrase, lines[0])

    def test_help_of_every_command(self):
        for words in ([], ["run"], ["compare"], ["report"]):
            result = pomegranate(*(words + ["--help"]))
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("exit status:", result.stdout)
            self.assertIn("usage: pomegranate", result.stdout)

    def test_no_command(self):
        self.assert_error(pomegranate(), 2, "no command given")

    def test_unknown_command(self):
        self.assert_error(pomegranate("fly"), 2, "fly")

    def test_no_program(self):
        self.assert_error(pomegranate("run"), 2, "no program given")
        self.assert_error(pomegranate("run", "--"), 2, "no program given")
        self.assert_error(pomegranate("compare"), 2, "no program given")

    def test_program_that_does_not_exist(self):
        self.assert_error(pomegranate("run", "--", "no-such-program-anywhere"), 127, "not found on PATH")
        self.assert_error(pomegranate("run", "--", os.path.join(self.tmp, "missing")), 127, "does not exist")
        self.assert_error(pomegranate("compare", "--out", self.tmp, "--", "no-such-program-anywhere"), 127)

    def test_program_that_is_not_executable(self):
        path = os.path.join(self.tmp, "data.txt")
        with open(path, "w") as f:
            f.write("not a program\n")
        self.assert_error(pomegranate("run", "--", path), 126, "not executable")

    def test_invalid_settings(self):
        cases = [(["--pipelines", "65"], "--pipelines"), (["--pipelines", "four"], "--pipelines"),
                 (["--pipelines", "0"], "1 to 64"), (["--mode", "fast"], "pomegranate, capture, passthrough"),
                 (["--arch", "sort-sideways"], "sort-first"), (["--vis", "blue"], "rasterizer"),
                 (["--fifo", "texture"], "KIND=N"), (["--fifo", "ring=4"], "primitive"),
                 (["--fifo", "texture=0"], "1 to 1048576"), (["--log", "loud"], "debug"),
                 (["--profile", "everything"], "kernels"), (["--driver", "nvidia"], "lavapipe or system")]
        for options, phrase in cases:
            with self.subTest(options=options):
                self.assert_error(pomegranate("run", *options, "--", "true"), 2, phrase)

    def test_unknown_option_names_the_command(self):
        self.assert_error(pomegranate("run", "--bogus", "--", "true"), 2, "--bogus", "pomegranate run --help")

    def test_compare_bad_target_and_frames(self):
        self.assert_error(pomegranate("compare", "--out", self.tmp, "missing.gfxr"), 2, "does not exist")
        self.assert_error(pomegranate("compare", "--out", self.tmp, "--frames", "0", TRACE), 2, "--frames")
        self.assert_error(pomegranate("compare", "--out", self.tmp, "--frames", "3-1", TRACE), 2, "--frames")
        self.assert_error(pomegranate("compare", "--out", self.tmp, "--frames", "51", TRACE), 2, "50 frames")
        self.assert_error(pomegranate("compare", "--timeout", "-3", "--out", self.tmp, TRACE), 2, "--timeout")
        self.assert_error(pomegranate("compare", "--out", self.tmp, "vkcub"), 2, "after --")

    def test_report_refuses_files_that_are_not_ours(self):
        not_json = os.path.join(self.tmp, "notes.json")
        with open(not_json, "w") as f:
            f.write("hello\n")
        other = os.path.join(self.tmp, "other.json")
        with open(other, "w") as f:
            json.dump({"render_passes": []}, f)
        out = os.path.join(self.tmp, "r.html")
        self.assert_error(pomegranate("report"), 2, "no statistics files")
        self.assert_error(pomegranate("report", not_json, "-o", out), 2, "not a Pomegranate-VK statistics file")
        self.assert_error(pomegranate("report", other, "-o", out), 2, "not a Pomegranate-VK statistics file")
        self.assert_error(pomegranate("report", os.path.join(self.tmp, "gone.json"), "-o", out), 2, "does not exist")
        self.assert_error(pomegranate("report", FIXTURE, "-o", os.path.join(self.tmp, "no", "r.html")), 2,
                          "does not exist")
        self.assertFalse(os.path.exists(out))

    def test_report_writes_the_page(self):
        out = os.path.join(self.tmp, "report.html")
        result = pomegranate("report", FIXTURE, "-o", out, "--title", "fixture")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("report of 1 statistics file(s), scene(s) nurbs", result.stderr)
        with open(out, encoding="utf-8") as f:
            page = f.read()
        self.assertIn("<h1>fixture</h1>", page)
        self.assertIn("Load balance (Tables 3 and 4)", page)
        self.assertIn("nurbs-n4.json", page)


class Applications(unittest.TestCase):
    """The command on real programs (windows: its own Xvfb when there is no display)."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="pom-cli-apps-")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_run_vkcube_then_report(self):
        stats = os.path.join(self.tmp, "vkcube-n4.json")
        result = pomegranate("run", "--pipelines", "4", "--stats", stats, "--", "vkcube", "--c", "30")
        self.assertEqual(result.returncode, 0, result.stderr)
        err = result.stderr
        self.assertIn("render passes: 30 on the Pomegranate machine, 0 on the driver", err)
        self.assertIn("load balance over n = 4", err)
        self.assertIn("rasterizer quads", err)
        self.assertIn("network traffic", err)
        self.assertRegex(err, r"time: the machine's render passes took .* of the program's .* over 30 frames")
        with open(stats, encoding="utf-8") as f:
            doc = json.load(f)
        self.assertEqual(doc["pipelines"], 4)
        self.assertEqual(doc["summary"]["rendered_by_layer"], 30)
        self.assertEqual(sorted({p["frame"] for p in doc["render_passes"]}), list(range(30)))
        out = os.path.join(self.tmp, "vkcube.html")
        result = pomegranate("report", stats, "-o", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.getsize(out) > 1000)

    def test_run_opengl_goes_through_zink(self):
        probe = 'test "$MESA_LOADER_DRIVER_OVERRIDE" = zink && test "$LIBGL_ALWAYS_SOFTWARE" = 1 && ' \
                'case ":$VK_INSTANCE_LAYERS:" in *:VK_LAYER_POMEGRANATE_sort_everywhere:*) exit 0;; esac; exit 9'
        result = pomegranate("run", "--quiet", "--opengl", "--", "sh", "-c", probe)
        self.assertEqual(result.returncode, 0, result.stderr)

    def test_installed_command(self):
        # cmake --install into a scratch prefix: the installed launcher finds the layer,
        # the helpers and its Python relative to itself.
        prefix = os.path.join(self.tmp, "prefix")
        result = subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", prefix], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        installed = os.path.join(prefix, "bin", "pomegranate")
        self.assertTrue(os.access(installed, os.X_OK))
        global LAUNCHER
        saved, LAUNCHER = LAUNCHER, installed
        try:
            out = os.path.join(self.tmp, "installed")
            result = pomegranate("compare", "--frames", "1", "--out", out, "--", "vkcube", "--c", "2")
        finally:
            LAUNCHER = saved
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("frame_1: identical", result.stderr)

    def test_run_passes_on_the_exit_status(self):
        result = pomegranate("run", "--quiet", "--", "sh", "-c", "exit 7")
        self.assertEqual(result.returncode, 7, result.stderr)
        self.assertIn("exit status 7", result.stderr)

    def test_compare_trace_identical(self):
        out = os.path.join(self.tmp, "trace")
        result = pomegranate("compare", "--frames", "1,25,50", "--out", out, TRACE)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        for frame in (1, 25, 50):
            self.assertIn("frame_%d: identical" % frame, result.stderr)
            for side in ("native", "layer"):
                self.assertTrue(os.path.isfile(os.path.join(out, side, "frame_%d.png" % frame)))
        self.assertIn("render passes: 50 on the Pomegranate machine, 0 on the driver", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "difference")))

    def test_compare_program_that_differs(self):
        # The visualisation tints pixels by rasterizer: the comparison must notice.
        out = os.path.join(self.tmp, "vis")
        result = pomegranate("compare", "--frames", "2", "--vis", "rasterizer", "--out", out,
                             "--", "vkcube", "--c", "3")
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertIn("frame_2: DIFFERENT", result.stderr)
        self.assertTrue(os.path.isfile(os.path.join(out, "difference", "frame_2.png")))

    def test_compare_frame_never_presented(self):
        out = os.path.join(self.tmp, "short")
        result = pomegranate("compare", "--frames", "5", "--out", out, "--", "vkcube", "--c", "3")
        self.assertEqual(result.returncode, 4, result.stderr)
        self.assertIn("frame 5 was not presented", result.stderr)


def main():
    global LAUNCHER, BUILD_DIR
    parser = argparse.ArgumentParser(add_help=False)
    parser.add_argument("--launcher", required=True)
    parser.add_argument("--build-dir", help="the build tree, for the install test (default: the launcher's)")
    parser.add_argument("--apps", action="store_true")
    args, rest = parser.parse_known_args()
    LAUNCHER = os.path.abspath(args.launcher)
    BUILD_DIR = os.path.abspath(args.build_dir or os.path.dirname(os.path.dirname(LAUNCHER)))
    suite = Applications if args.apps else Invocation
    loader = unittest.TestLoader()
    tests = loader.loadTestsFromTestCase(suite)
    if rest:
        tests = unittest.TestSuite(t for t in tests if any(name in t.id() for name in rest))
    result = unittest.TextTestRunner(verbosity=2).run(tests)
    return 0 if result.wasSuccessful() and result.testsRun else 1


if __name__ == "__main__":
    sys.exit(main())
