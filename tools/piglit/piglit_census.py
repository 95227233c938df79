#!/usr/bin/env python3
"""Piglit's OpenGL tests through zink (Mesa's OpenGL on Vulkan) over lavapipe, natively
and through the Pomegranate layer, as a test corpus nobody here wrote (issue 17).

For every chosen shader_runner test it runs `shader_runner TEST -auto -fbo` twice with
surfaceless EGL: natively (no layers) and through the layer in pomegranate mode with its
statistics. It prints, per test, both piglit results and where the layer's render passes
went, then a summary: results that differ (a defect: the exit status is then 1), the
passes on the machine and on the driver, and the census of fallback reasons, most
frequent first. Sets:
  ci         tools/piglit/ci_tests.txt: a fixed, CI-sized list (tests/apps runs it)
  glsl-1.10  every spec/glsl-1.10/execution shader test
  glsl-1.20  every spec/glsl-1.20/execution shader test
  all-glsl   both of those
  glsl-es-1.00, glsl-es-3.00  the OpenGL ES ones (shader_runner_gles2 / _gles3; mediump)
or --tests FILE (one path per line, relative to piglit's tests/ folder) or paths after --.
"""

import argparse
import collections
import glob
import json
import os
import re
import subprocess
import sys
import tempfile
import time

LAYER_NAME = "VK_LAYER_POMEGRANATE_sort_everywhere"
LAYER_VARIABLES = ("VK_INSTANCE_LAYERS", "VK_ADD_LAYER_PATH", "VK_LAYER_PATH", "VK_LOADER_LAYERS_ENABLE",
                   "VK_LOADER_LAYERS_DISABLE")
LAVAPIPE_ICD_PATTERNS = ("/usr/share/vulkan/icd.d/lvp_icd.*.json", "/usr/local/share/vulkan/icd.d/lvp_icd.*.json")
DEFAULT_PIGLIT = "/usr/lib/x86_64-linux-gnu/piglit"
SETS = {
    "glsl-1.10": ["spec/glsl-1.10/execution"],
    "glsl-1.20": ["spec/glsl-1.20/execution"],
    "all-glsl": ["spec/glsl-1.10/execution", "spec/glsl-1.20/execution"],
    "glsl-es-1.00": ["spec/glsl-es-1.00/execution"],
    "glsl-es-3.00": ["spec/glsl-es-3.00/execution"],
}


def runner_for(piglit, test):
    """shader_runner, or its OpenGL ES builds for the GLSL ES tests."""
    name = "shader_runner"
    if "glsl-es-1.00" in test:
        name = "shader_runner_gles2"
    elif "glsl-es-3." in test:
        name = "shader_runner_gles3"
    return os.path.join(piglit, "bin", name)
RESULT = re.compile(r'PIGLIT: \{"result": "(\w+)"')
HERE = os.path.dirname(os.path.abspath(__file__))


def fail(message, status=2):
    print("piglit: " + message, file=sys.stderr)
    sys.exit(status)


def lavapipe_icd():
    for pattern in LAVAPIPE_ICD_PATTERNS:
        found = sorted(glob.glob(pattern))
        if found:
            return found[0]
    fail("lavapipe's ICD manifest not found (%s; Debian package mesa-vulkan-drivers)" % LAVAPIPE_ICD_PATTERNS[0])


def choose_tests(args, tests_root):
    if args.paths:
        return [os.path.relpath(os.path.abspath(p), tests_root) if os.path.isabs(p) else p for p in args.paths]
    if args.tests:
        with open(args.tests) as f:
            return [line.strip() for line in f if line.strip() and not line.startswith("#")]
    if args.set == "ci":
        with open(os.path.join(HERE, "ci_tests.txt")) as f:
            return [line.strip() for line in f if line.strip() and not line.startswith("#")]
    chosen = []
    for folder in SETS[args.set]:
        base = os.path.join(tests_root, folder)
        if not os.path.isdir(base):
            fail("%s not found: is this piglit's folder? (--piglit)" % base)
        chosen += sorted(os.path.relpath(p, tests_root)
                         for p in glob.glob(os.path.join(base, "**", "*.shader_test"), recursive=True))
    return chosen


def environments(args, icd):
    base = {k: v for k, v in os.environ.items() if k not in LAYER_VARIABLES}
    base.update({"VK_ICD_FILENAMES": icd, "VK_DRIVER_FILES": icd, "MESA_LOADER_DRIVER_OVERRIDE": "zink",
                 "LIBGL_ALWAYS_SOFTWARE": "1", "PIGLIT_PLATFORM": "surfaceless_egl"})
    native = dict(base)
    layer = dict(base)
    layer.update({"VK_ADD_LAYER_PATH": os.path.join(args.build, "icd_json"), "VK_INSTANCE_LAYERS": LAYER_NAME,
                  "POMEGRANATE_MODE": "pomegranate", "POMEGRANATE_PIPELINES": str(args.pipelines),
                  "POMEGRANATE_LOG": "error"})
    return native, layer


def run_one(runner, test_path, env, timeout):
    """The piglit result word ('pass', 'fail', 'skip', 'crash', 'timeout') and the output."""
    try:
        done = subprocess.run([runner, test_path, "-auto", "-fbo"], env=env, capture_output=True, text=True,
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", ""
    output = done.stdout + done.stderr
    match = RESULT.search(output)
    if match:
        return match.group(1), output
    return ("crash" if done.returncode < 0 else "no-result"), output


def passes_of(stats_path):
    """[(rendered_by, reason)] of the statistics file's render passes ([] without a file)."""
    try:
        with open(stats_path) as f:
            doc = json.load(f)
    except (OSError, ValueError):
        return []
    return [(p.get("rendered_by", "layer"), p.get("fallback_reason", "")) for p in doc.get("render_passes", [])]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--set", default="ci", choices=["ci"] + sorted(SETS), help="which tests (default: ci)")
    parser.add_argument("--tests", metavar="FILE", help="a list of tests, one path per line under piglit's tests/")
    parser.add_argument("--piglit", default=DEFAULT_PIGLIT, help="piglit's folder (default: %(default)s)")
    parser.add_argument("--build", default=os.path.join(os.path.dirname(os.path.dirname(HERE)), "build"),
                        help="the layer's build folder (default: the checkout's build/)")
    parser.add_argument("--pipelines", type=int, default=4, help="pipelines of the machine (default: 4)")
    parser.add_argument("--limit", type=int, default=0, help="only the first N tests of the set")
    parser.add_argument("--timeout", type=int, default=120, help="seconds per run (default: 120)")
    parser.add_argument("--json", metavar="FILE", help="also write the results and the census as JSON")
    parser.add_argument("--verbose", action="store_true", help="print every test's line, not only differences")
    parser.add_argument("--skip-missing", action="store_true",
                        help="exit 77 (a skipped test for CTest) when piglit is not installed")
    parser.add_argument("paths", nargs="*", help="shader tests (paths under piglit's tests/, or absolute)")
    args = parser.parse_args()

    runner = os.path.join(args.piglit, "bin", "shader_runner")
    if not os.access(runner, os.X_OK):
        fail("%s not found (Debian package piglit; or give --piglit)" % runner, 77 if args.skip_missing else 2)
    manifest = os.path.join(args.build, "icd_json", "VkLayer_pomegranate.json")
    if not os.path.isfile(manifest):
        fail("the layer's manifest %s not found (build the project first, or give --build)" % manifest)
    tests_root = os.path.join(args.piglit, "tests")
    tests = choose_tests(args, tests_root)
    if args.limit:
        tests = tests[:args.limit]
    if not tests:
        fail("no tests chosen")
    native_env, layer_env = environments(args, lavapipe_icd())

    differing, records = [], []
    census = collections.Counter()
    machine = driver = 0
    start = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="pom-piglit-") as scratch:
        for i, test in enumerate(tests, 1):
            path = test if os.path.isabs(test) else os.path.join(tests_root, test)
            if not os.path.isfile(path):
                fail("test %s not found" % path)
            stats = os.path.join(scratch, "stats%d.json" % i)
            layer_env["POMEGRANATE_STATS"] = stats
            test_runner = runner_for(args.piglit, test)
            native_result, _ = run_one(test_runner, path, native_env, args.timeout)
            layer_result, layer_output = run_one(test_runner, path, layer_env, args.timeout)
            passes = passes_of(stats)
            on_machine = sum(1 for by, _ in passes if by == "layer")
            on_driver = len(passes) - on_machine
            machine += on_machine
            driver += on_driver
            for by, reason in passes:
                if by != "layer":
                    # SPIR-V ids (%344) differ from shader to shader: one line per kind of reason.
                    census[re.sub(r"%\d+", "%N", reason.strip()) or "no reason given"] += 1
            same = native_result == layer_result
            records.append({"test": test, "native": native_result, "layer": layer_result,
                            "machine_passes": on_machine, "driver_passes": on_driver})
            line = "[%d/%d %.0fs] %s: native %s, layer %s; passes %d on the machine, %d on the driver" % (
                i, len(tests), time.monotonic() - start, test, native_result, layer_result, on_machine, on_driver)
            if not same:
                differing.append(test)
                print(line + "  <-- DIFFERENT", flush=True)
                tail = layer_output.strip().splitlines()[-5:]
                for t in tail:
                    print("    layer: " + t)
            elif args.verbose or sys.stdout.isatty():
                print(line, flush=True)
            elif i % 25 == 0:  # progress on a long run whose output is not a terminal
                print("[%d/%d %.0fs] %d different so far; passes %d on the machine, %d on the driver"
                      % (i, len(tests), time.monotonic() - start, len(differing), machine, driver), flush=True)

    total = machine + driver
    print("piglit: %d tests, %d with the same result natively and through the layer, %d different"
          % (len(tests), len(tests) - len(differing), len(differing)))
    results = collections.Counter(r["native"] for r in records)
    print("piglit: native results: " + ", ".join("%s %d" % kv for kv in sorted(results.items())))
    print("piglit: render passes through the layer: %d, %d on the machine (%.1f%%), %d on the driver"
          % (total, machine, 100.0 * machine / total if total else 0.0, driver))
    for reason, count in census.most_common():
        print("  driver, %d x: %s" % (count, reason))
    for test in differing:
        print("  different: %s" % test)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"tests": records, "census": dict(census), "machine_passes": machine, "driver_passes": driver},
                      f, indent=1)
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
