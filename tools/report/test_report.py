"""Unit tests of the report generator (CTest label `unit`): statistics loading with
optional fields absent, balance, the scalability model against hand-computed values,
traffic forms, the PNG comparison, the SVG plots and the whole page from a fixture.

    python3 tools/report/test_report.py
"""

import copy
import json
import os
import shutil
import struct
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True
sys.path.insert(0, HERE)

import plots  # noqa: E402
import pngdiff  # noqa: E402
import report  # noqa: E402
import runstats  # noqa: E402
import scaling  # noqa: E402
import svg  # noqa: E402

FIXTURE = os.path.join(HERE, "testdata", "nurbs-n4.json")


def write_png(path, width, height, pixels, filter_type=0):
    """An RGBA PNG; pixels: function (x, y) -> (r, g, b, a). Rows use `filter_type`
    0 (none) or 1 (sub), so the reader's unfiltering is exercised."""
    raw = bytearray()
    for y in range(height):
        row = bytearray()
        for x in range(width):
            row += bytes(pixels(x, y))
        if filter_type == 1:
            row = bytearray((row[i] - (row[i - 4] if i >= 4 else 0)) & 0xFF for i in range(len(row)))
        raw += bytes([filter_type]) + row

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(bytes(raw))) + chunk(b"IEND", b""))


def scaled_copy(doc, n, quads_of):
    """The fixture re-shaped to n units; quads_of(i) gives unit i's rasterizer quads."""
    d = copy.deepcopy(doc)
    d["pipelines"] = n
    p = d["render_passes"][0]
    p["rasterizers"] = [{"primitives": 200 // n, "quads": quads_of(i), "fragments": 3 * quads_of(i)} for i in range(n)]
    p["textures"] = [{"quads": quads_of(i), "fragments": 3 * quads_of(i)} for i in range(n)]
    p["fragments"] = [{"quads": 400 // n, "fragments": 1200 // n} for i in range(n)]
    return d


class LoadingTest(unittest.TestCase):
    def test_fixture(self):
        r = runstats.load_run(FIXTURE)
        self.assertEqual((r.scene, r.n, r.arch), ("nurbs", 4, "pomegranate"))
        self.assertEqual((r.layer_passes, r.driver_passes), (1, 1))
        self.assertEqual(r.fallback_reasons, ["vkCmdBeginQuery inside the render pass"])
        self.assertEqual(r.geometry["vertices"], 600)
        self.assertEqual(r.column("rasterizers", "quads"), [100, 100, 80, 120])
        self.assertFalse(r.has_traffic())
        b = runstats.unit_balance(r)
        self.assertAlmostEqual(b["rasterizer"][0], 0.8)
        self.assertAlmostEqual(b["rasterizer"][1], 1.2)
        self.assertEqual(b["fragment"], (1.0, 1.0))
        self.assertEqual(b["geometry"], (0.0, 4.0))   # one context: all on geometry unit 0
        self.assertNotIn("network", b)

    def test_optional_fields_absent(self):
        tmp = tempfile.mkdtemp()
        try:
            path = os.path.join(tmp, "march-n2-sort-first.json")
            with open(path, "w") as f:
                json.dump({"render_passes": [{"rasterizers": [{"quads": 3}, {"quads": 1}]}, "junk", {}]}, f)
            r = runstats.load_run(path)
            self.assertEqual((r.scene, r.n, r.arch), ("march", 2, "sort-first"))
            self.assertEqual(runstats.unit_balance(r)["rasterizer"], (0.5, 1.5))
            self.assertEqual(r.geometry, {})
            with open(os.path.join(tmp, "nurbs-n4.json"), "w") as f:
                f.write("{ not json")
            runs, problems = runstats.load_dir(tmp)
            self.assertEqual(len(runs), 1)
            self.assertEqual(len(problems), 1)
        finally:
            shutil.rmtree(tmp)

    def test_balance(self):
        self.assertIsNone(runstats.balance([]))
        self.assertIsNone(runstats.balance([0, 0]))
        self.assertEqual(runstats.balance([2, 2]), (1.0, 1.0))

    def test_traffic_forms(self):
        into = {}
        runstats._add_traffic(into, {"geometry": [10, 30], "fragment": {"per_pipeline": [5, 5]},
                                     "sequencer": {"total": 8}, "texture": [{"bytes": 1}, {"bytes": 3}]})
        runstats._add_traffic(into, {"geometry": [1, 1]})
        self.assertEqual(into["geometry"], [11, 31])
        self.assertEqual(into["fragment"], [5, 5])
        self.assertEqual(into["sequencer"], 8)
        self.assertEqual(into["texture"], [1, 3])
        self.assertEqual(runstats.traffic_avg_max(into["geometry"], 2), (21, 31))
        self.assertEqual(runstats.traffic_avg_max(8, 2), (4, None))
        documented = {}   # docs/statistics.md TRAFFIC
        runstats._add_traffic(documented, {"bytes_per_flit": 20, "geometry_bytes": 400, "sequencer_bytes": 40,
                                           "texture_bytes": 0, "fragment_bytes": 800, "display_bytes": 60,
                                           "total_bytes": 1300, "geometry_ring_bytes": 999})
        self.assertEqual(documented, {"geometry": 400, "sequencer": 40, "texture": 0, "fragment": 800,
                                      "display": 60})


class ScalingTest(unittest.TestCase):
    def test_bounds_by_hand(self):
        r = runstats.load_run(FIXTURE)
        # geometry 600 vertices / 20 Mvert/s = 30 us on one unit; rasterizers
        # (quads + 3 x 50 primitives) / 100 MHz: busiest 2.7 us, total 10 us.
        t1, totals = scaling.serial_time(r, "one")
        self.assertAlmostEqual(t1, 30e-6)
        self.assertAlmostEqual(totals["rasterizer"], 10e-6)
        bound, limit, busiest = scaling.bound_at(r, t1, "one")
        self.assertEqual(limit, "geometry")
        self.assertAlmostEqual(bound, 1.0)
        bound, limit, _ = scaling.bound_at(r, t1, "parallel")
        self.assertAlmostEqual(bound, 4.0)
        t1f, _ = scaling.serial_time(r, "fill")
        bound, limit, busiest = scaling.bound_at(r, t1f, "fill")
        self.assertEqual(limit, "rasterizer")
        self.assertAlmostEqual(busiest["rasterizer"], 2.7e-6)
        self.assertAlmostEqual(bound, 10 / 2.7)

    def test_curve_interpolates_between_measured(self):
        with open(FIXTURE) as f:
            doc = json.load(f)
        tmp = tempfile.mkdtemp()
        try:
            for n in (4, 8):
                with open(os.path.join(tmp, "nurbs-n%d.json" % n), "w") as f:
                    json.dump(scaled_copy(doc, n, lambda i, n=n: 400 // n), f)
            runs, _ = runstats.load_dir(tmp)
            curve, measured = scaling.curve(runs, "fill")
            self.assertEqual([n for n, _, _ in curve], list(range(1, 65)))
            self.assertAlmostEqual(curve[0][1], 1.0)
            self.assertEqual([n for n, _, _ in measured], [4, 8])
            for n, bound, _ in measured:    # perfect balance: the bound is n
                self.assertAlmostEqual(bound, n)
            self.assertAlmostEqual(curve[5][1], 6.0)    # n = 6, between the measured 4 and 8
        finally:
            shutil.rmtree(tmp)


class ImageAndPlotTest(unittest.TestCase):
    def test_png_compare(self):
        tmp = tempfile.mkdtemp()
        try:
            a, b, c = (os.path.join(tmp, x) for x in ("a.png", "b.png", "c.png"))
            write_png(a, 5, 3, lambda x, y: (x * 40, y * 80, 7, 255))
            write_png(b, 5, 3, lambda x, y: (x * 40, y * 80, 7, 255), filter_type=1)
            write_png(c, 5, 3, lambda x, y: (x * 40, y * 80, 9 if (x, y) in ((1, 1), (4, 2)) else 7, 255))
            self.assertEqual(pngdiff.compare(a, b)["identical"], True)
            d = pngdiff.compare(a, c)
            self.assertEqual((d["identical"], d["differing_pixels"], d["max_channel_difference"]), (False, 2, 2))
            self.assertIn("error", pngdiff.compare(a, os.path.join(tmp, "missing.png")))
        finally:
            shutil.rmtree(tmp)

    def test_svg_is_well_formed(self):
        line = svg.line_plot([{"label": "a & b", "points": [(1, 1.0), (4, 3.5), (64, 40)], "marker": "dot"},
                              {"label": "ref", "points": [(64, 58)], "marker": "hollow", "line": False}],
                             "t", "x", "y", ylo=0, diagonal=True)
        ET.fromstring(line)
        ET.fromstring(svg.bar_chart([("g1", [1, 2]), ("g2", [3, None])], ["s1", "s2"], "t", "y",
                                    references=[(0, 1, 2.5)]))
        self.assertIn("no data", svg.line_plot([], "empty", "x", "y"))
        self.assertEqual(svg.nice_ticks(0, 1.0)[-1] >= 1.0, True)


class PageTest(unittest.TestCase):
    def test_page_from_fixture(self):
        with open(FIXTURE) as f:
            doc = json.load(f)
        tmp = tempfile.mkdtemp()
        try:
            shutil.copy(FIXTURE, tmp)
            d64 = scaled_copy(doc, 64, lambda i: 8 if i else 40)
            with open(os.path.join(tmp, "nurbs-n64.json"), "w") as f:
                json.dump(d64, f)
            d64["architecture"] = "sort-middle-interleaved"
            d64["render_passes"][0]["traffic"] = {"geometry": [100] * 64, "fragment": [50] * 64}
            with open(os.path.join(tmp, "nurbs-n64-sort-middle-interleaved.json"), "w") as f:
                json.dump(d64, f)
            write_png(os.path.join(tmp, "nurbs-native.png"), 4, 4, lambda x, y: (x, y, 0, 255))
            write_png(os.path.join(tmp, "nurbs-n4.png"), 4, 4, lambda x, y: (x, y, 0, 255))
            write_png(os.path.join(tmp, "nurbs-n64.png"), 4, 4, lambda x, y: (x, y, 1, 255))
            with open(os.path.join(tmp, "nurbs-native.log"), "w") as f:
                f.write("input      8 patches\noutput     4 x 4\nframe      10.00 ms  (median of 1)\n")
            with open(os.path.join(tmp, "nurbs-n4.log"), "w") as f:
                f.write("frame      500.00 ms  (median of 1)\n")
            page, runs, scenes, images = report.build(tmp, ["a note"])
            self.assertEqual(scenes, ["nurbs"])
            self.assertEqual(len(runs), 3)
            for needle in ("Tables 3 and 4", "0.98/1.02", "model bound", "worse than the paper",
                           "no <code>traffic</code> fields", "sort-middle interleaved", "a note",
                           "rendered by the driver", "n=4: 500 ms (50x)", "16 of 16 pixels differ"):
                self.assertIn(needle, page)
            self.assertEqual([(label, d["identical"]) for _, label, d in images], [("n4", True), ("n64", False)])
            self.assertIsNotNone(plots.architecture_table(runs, "nurbs"))
            out = os.path.join(tmp, "out", "report.html")
            self.assertEqual(report.main(["--dir", tmp, "--out", out]), 0)
            self.assertTrue(os.path.getsize(out) > 1000)
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main()
