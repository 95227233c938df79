#!/usr/bin/env python3
"""Pomegranate-VK report generator: reads the layer's statistics JSON files (one per
scene x n x architecture) and the samples' PNGs and logs from one directory, and writes
one self-contained HTML page with the paper's Tables 1, 3, 4 and 5 next to ours, plots
drawn as inline SVG, a scalability model and a pixel-difference summary.

Usage:
    python3 tools/report/report.py --dir out/demo/samples --out out/report.html [--notes FILE]

Files in --dir (written by scripts/demo.sh):
    <scene>-n<N>.json, <scene>-n<N>-<arch>.json   statistics (POMEGRANATE_STATS)
    <scene>-native.png, <scene>-n<N>[-<arch>].png, <scene>-vis*.png   images
    <scene>-native.log, <scene>-n<N>.log          the samples' Table-1 report (stdout)
Standard library only.
"""

import argparse
import base64
import os
import re
import sys
from html import escape

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import paper  # noqa: E402
import plots  # noqa: E402
import pngdiff  # noqa: E402
import runstats  # noqa: E402
import scaling  # noqa: E402
import tables  # noqa: E402

SCENE_ORDER = ("march", "nurbs", "tex3d")

STYLE = """
body { font-family: sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: right; }
th { background: #f2f2f2; } td:first-child, th:first-child { text-align: left; }
.muted { color: #666; font-size: 13px; } .bad { color: #b00; } .good { color: #070; }
figure { display: inline-block; margin: 0 8px 8px 0; text-align: center; font-size: 12px; }
figure img { border: 1px solid #ccc; image-rendering: pixelated; width: 200px; }
.model { border-left: 4px solid #e0a000; padding-left: 10px; }
"""


def parse_sample_log(path):
    """The sample's Table-1 lines: input, output, triangles, fragments, frame ms."""
    out = {}
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for line in f:
                m = re.match(r"^(input|output|triangles|fragments|frame)\s+(.*)$", line.rstrip())
                if not m:
                    continue
                key, value = m.groups()
                if key == "frame":
                    t = re.match(r"([\d.]+) ms", value)
                    if t:
                        out["frame_ms"] = float(t.group(1))
                else:
                    out[key] = value.strip()
    except OSError:
        pass
    return out


def sample_logs(directory, scenes):
    logs = {}
    for scene in scenes:
        native = parse_sample_log(os.path.join(directory, "%s-native.log" % scene))
        entry = {"input": native.get("input", ""), "output": native.get("output", ""),
                 "native_ms": native.get("frame_ms"), "layer_ms": {}}
        for name in os.listdir(directory):
            m = re.match(r"^%s-n(\d+)\.log$" % re.escape(scene), name)
            if m:
                t = parse_sample_log(os.path.join(directory, name)).get("frame_ms")
                if t:
                    entry["layer_ms"][int(m.group(1))] = t
        logs[scene] = entry
    return logs


def image_sets(directory, scenes):
    """scene -> (native path or None, [(label, path)]) of the other PNGs, ordered."""
    out = {}
    names = sorted(os.listdir(directory))
    for scene in scenes:
        native = os.path.join(directory, "%s-native.png" % scene)
        others = []
        for name in names:
            m = re.match(r"^%s-(.+)\.png$" % re.escape(scene), name)
            if m and m.group(1) != "native":
                others.append((m.group(1), os.path.join(directory, name)))

        def order(item):
            m = re.match(r"n(\d+)(-(.*))?$", item[0])
            return (0, int(m.group(1)), m.group(3) or "") if m else (1, 0, item[0])
        others.sort(key=order)
        out[scene] = (native if os.path.exists(native) else None, others)
    return out


def data_uri(path):
    with open(path, "rb") as f:
        return "data:image/png;base64," + base64.b64encode(f.read()).decode("ascii")


def images_section(sets):
    parts, summary = [], []
    for scene, (native, others) in sets.items():
        if not native and not others:
            continue
        parts.append("<h3>%s</h3><div>" % escape(scene))
        if native:
            parts.append('<figure><img src="%s" alt="native"><figcaption>native lavapipe</figcaption></figure>'
                         % data_uri(native))
        rows = []
        for label, path in others:
            is_vis = "vis" in label
            diff = pngdiff.compare(native, path) if native else {"identical": False, "error": "no native image"}
            if diff.get("error"):
                verdict = '<span class="bad">not compared: %s</span>' % escape(diff["error"])
            elif diff["identical"]:
                verdict = '<span class="good">identical</span> (%d pixels)' % diff["pixels"]
            else:
                verdict = ('<span class="%s">%d of %d pixels differ</span>, largest channel difference %d'
                           % ("muted" if is_vis else "bad", diff["differing_pixels"], diff["pixels"],
                              diff["max_channel_difference"]))
            if is_vis:
                verdict += " (a visualisation: differences expected)"
            else:
                summary.append((scene, label, diff))
            caption = ("layer, " + label.replace("n", "n = ", 1)) if label.startswith("n") else label
            parts.append('<figure><img src="%s" alt="%s"><figcaption>%s</figcaption></figure>'
                         % (data_uri(path), escape(label), escape(caption)))
            rows.append([escape(label), verdict])
        parts.append("</div>")
        if rows:
            parts.append(tables.table(["layer image", "against native"], rows))
    return "\n".join(parts), summary


def model_section(runs, scenes):
    parts = ['<div class="model"><p><b>This is a model bound, not a measurement of time.</b> '
             "Each unit is taken to run at the paper's rate and the stages to overlap perfectly, so a frame "
             "takes at least as long as the busiest unit of the slowest stage needs for its measured work: "
             "T(n) = max over stages of the busiest unit's work / rate, and speedup &le; T(1)/T(n), where T(1) "
             "puts each stage's whole work on one unit. FIFO sizes, latency and ordering stalls are ignored, so "
             "a real Pomegranate could only be slower. <i>One interface</i>: our samples submit from one "
             "context, so one geometry unit transforms every vertex (as in the paper's Tex3D); <i>parallel "
             "interface</i>: the vertices split evenly over n geometry units, as the paper's March and Nurbs "
             "submit from n threads; <i>fill stages only</i>: geometry left out, the bound the measured "
             "rasterizer, texture and fragment imbalance alone allows. Geometry work is the statistics' vertex "
             "count (3 per triangle of a list; the paper's meshes need about 1), so it is overstated for March "
             "and Nurbs. Curves between the measured n interpolate each stage's imbalance in "
             "log n.</p>"]
    parts.append(tables.table(["stage", "rate used", "paper"],
                              [[s, escape(r), c] for s, r, c in paper.RATE_CITATIONS]))
    rows = []
    model_times = {}
    for scene in scenes:
        pom = tables.pomegranate_runs(runs, scene)
        if not pom:
            continue
        t1 = {mode: scaling.serial_time(pom[0], mode)[0] for mode in scaling.MODES}
        for r in pom:
            _, limiter, busiest = scaling.bound_at(r, t1["parallel"], "parallel")
            if r.n == 64 and limiter:
                model_times[scene] = busiest[limiter]
            _, limiter, busiest = scaling.bound_at(r, t1["one"], "one")
            b = runstats.unit_balance(r)
            row = [escape(scene), str(r.n), "%.1f" % (t1["one"] * 1e6)]
            row += ["%.1f" % (busiest[s] * 1e6) if s in busiest else "&ndash;" for s in scaling.STAGES]
            row += [tables.pair(b.get("rasterizer")), tables.pair(b.get("fragment"))]
            for mode in scaling.MODES:
                bound, lim, _ = scaling.bound_at(r, t1[mode], mode)
                row.append("%.1f (%.0f%%, %s)" % (bound, 100 * bound / r.n, lim) if bound else "&ndash;")
            rows.append(row)
    parts.append(tables.table(["scene", "n", "T(1) &micro;s"] +
                              ["%s busiest &micro;s" % s for s in scaling.STAGES] +
                              ["measured rasterizer balance", "measured fragment balance"] +
                              ["<i>model bound</i>, %s (efficiency, limit)" % scaling.MODE_LABELS[m]
                               for m in scaling.MODES], rows))
    parts.append(plots.speedup_plot(runs, scenes))
    parts.append("<p>Paper (Figure 10, section 5.1): March 58x, Nurbs 99% efficiency (about 63x), Tex3D 56x at "
                 "64 pipelines &mdash; measured by simulation of the full scenes, which our bound can be compared "
                 "with only loosely.</p></div>")
    return "\n".join(parts), model_times


def architectures_section(runs, scenes, notes):
    parts = []
    for scene in scenes:
        t = plots.architecture_table(runs, scene)
        if t:
            parts.append("<h3>%s</h3>%s%s" % (escape(scene), t, plots.architecture_plot(runs, scene) or ""))
    if not parts:
        parts.append("<p>No comparison-architecture runs in the inputs (files <code>&lt;scene&gt;-n64-&lt;arch&gt;"
                     ".json</code>). %s</p>" % escape(" ".join(n for n in notes if "ARCH" in n)))
    else:
        parts.insert(0, "<p>The same model bound for each architecture (section 5.4) from its measured per-unit "
                     "work, against the scene's single-pipeline time. The paper gave the other architectures an "
                     "ideal network; the bound likewise ignores the network unless traffic is measured.</p>")
    return "\n".join(parts)


def build(directory, notes):
    """The page for a directory the demo wrote (statistics, images and sample logs)."""
    runs, problems = runstats.load_dir(directory)
    scenes = scene_order(runs)
    logs = sample_logs(directory, scenes) if os.path.isdir(directory) else {}
    sets = image_sets(directory, scenes) if os.path.isdir(directory) else {}
    inputs = "%d statistics files in <code>%s</code>" % (len(runs), escape(directory))
    return build_page(runs, problems, scenes, logs, sets, inputs, notes)


def scene_order(runs):
    found = sorted({r.scene for r in runs})
    return [s for s in SCENE_ORDER if s in found] + [s for s in found if s not in SCENE_ORDER]


def build_page(runs, problems, scenes, logs, sets, inputs, notes,
               title="Pomegranate-VK: the paper's scenes on the model"):
    """The page from loaded runs; `inputs` (HTML) says where they came from. Returns
    (page, runs, scenes, image summary)."""
    body = ["<h1>%s</h1>" % escape(title),
            '<p class="muted">Inputs: %s.</p>' % inputs]
    if notes:
        body.append("<ul>%s</ul>" % "".join("<li>%s</li>" % escape(n) for n in notes))
    for path, why in problems:
        body.append('<p class="bad">Skipped %s: %s</p>' % (escape(path), escape(why)))
    driver = [r for r in runs if r.driver_passes]
    for r in driver:
        body.append('<p class="bad">%s n=%d %s: %d render pass(es) rendered by the driver, not the model (%s); '
                    "their work is not in the statistics.</p>"
                    % (escape(r.scene), r.n, escape(r.arch), r.driver_passes, escape("; ".join(r.fallback_reasons))))
    for r in runs:
        for w in r.warnings:
            body.append('<p class="muted">Note: %s</p>' % escape(w))

    body.append("<h2>1. Images: native and through the layer</h2><p>Each sample renders the same frame natively on "
                "lavapipe and through the layer on the Pomegranate model; the layer's image must be identical "
                "(exact RGBA comparison of the PNGs).</p>")
    html, image_summary = images_section(sets)
    body.append(html)

    body.append("<h2>2. Scenes (Table 1)</h2><p>Our scenes are scaled down from the paper's so that a frame takes "
                "seconds through the layer; triangle and fragment counts come from the statistics, frame times "
                "from the samples' own reports (wall time of the software model, not the model's time).</p>")
    body.append(tables.table1(runs, scenes, logs))

    body.append("<h2>3. Load balance (Tables 3 and 4)</h2><p>Minimum and maximum work of any unit over the "
                "average, as in the paper: geometry in triangles, rasterization, texture and composition in "
                "fragment quads. 1.00/1.00 is a perfect balance.</p>")
    body.append(tables.headline_balance(runs, scenes))
    for scene in scenes:
        body.append("<h3>%s</h3>" % escape(scene))
        body.append(tables.balance_table(runs, scene))
        body.append(tables.balance_verdict(runs, scene))
    body.append(plots.balance_plot(runs, scenes))

    body.append("<h2>4. Scalability model (Figure 10)</h2>")
    html, model_times = model_section(runs, scenes)
    body.append(html)

    body.append("<h2>5. Network traffic by type (Table 5)</h2>")
    traffic = tables.traffic_table(runs, scenes, model_times)
    if traffic:
        body.append("<p>Bytes per pipeline by type at n = 64 over the frame, counted in the paper's packet sizes "
                    "(docs/statistics.md); the paper gives GB/s, so the bytes are also divided by the model's frame "
                    "time T(64) with a parallel interface (the paper's March and Nurbs use n threads) &mdash; a "
                    "<i>model</i> rate. Where the statistics give totals, not per-pipeline bytes, the maximum is "
                    "unknown ('?') and Tables 3 and 4 have no network row. Texture traffic is the texel-block "
                    "requests, counted once per quad and block (no reuse between quads), an upper bound of the "
                    "paper's cache misses (docs/statistics.md).</p>")
        body.append(traffic)
        body.append(plots.traffic_plot(runs, scenes) or "")
    else:
        body.append("<p>The statistics files have no <code>traffic</code> fields (this layer build does not "
                    "record them yet), so Table 5 and the network rows of Tables 3 and 4 cannot be given. "
                    "Paper, 64 pipelines, GB/s average/max per pipeline:</p>")
        rows = [[t] + ["%.2f/%.2f" % paper.TABLE5[s][t] for s in ("march", "nurbs", "tex3d")]
                for t in ("geometry", "sequencer", "texture", "fragment", "total")]
        body.append(tables.table(["type", "March", "Nurbs", "Tex3D"], rows))

    body.append("<h2>6. Comparison architectures (Figure 11)</h2>")
    body.append(architectures_section(runs, scenes, notes))

    page = ("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Pomegranate-VK report</title>"
            "<style>%s</style></head><body>%s</body></html>\n" % (STYLE, "\n".join(body)))
    return page, runs, scenes, image_summary


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dir", required=True, help="directory with the statistics, PNGs and logs")
    ap.add_argument("--out", required=True, help="the HTML file to write")
    ap.add_argument("--notes", help="a text file of notes to show (one per line)")
    args = ap.parse_args(argv)
    notes = []
    if args.notes and os.path.exists(args.notes):
        with open(args.notes, encoding="utf-8") as f:
            notes = [line.strip() for line in f if line.strip()]
    page, runs, scenes, image_summary = build(args.dir, notes)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(page)
    identical = sum(1 for _, _, d in image_summary if d.get("identical"))
    print("report: %d statistics files, %d scenes; %d of %d layer images identical to native"
          % (len(runs), len(scenes), identical, len(image_summary)))
    for scene, label, d in image_summary:
        if not d.get("identical"):
            print("report:   %s %s: %s" % (scene, label, d.get("error") or "%d pixels differ" % d["differing_pixels"]))
    def plain(b):
        return "-" if b is None else "%.2f/%.2f" % b
    for scene in scenes:
        run = next((r for r in tables.pomegranate_runs(runs, scene) if r.n == 64), None)
        if run:
            b = runstats.unit_balance(run)
            pub = paper.PUBLISHED_BALANCE.get(scene, {})
            print("report:   %s n=64 balance: rasterizer %s (paper %s), fragment %s (paper %s)"
                  % (scene, plain(b.get("rasterizer")), plain(pub.get("rasterizer", {}).get(64)),
                     plain(b.get("fragment")), plain(pub.get("fragment", {}).get(64))))
    print("report: wrote %s" % args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
