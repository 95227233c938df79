"""The report's figures: load balance versus n, speedup bound versus n (Figure 10's
axes), traffic by type, and the architectures' bounds (Figure 11's comparison)."""

import paper
import runstats
import scaling
import svg
import tables


def balance_plot(runs, scenes):
    """Max over average (solid) and min over average (dashed) of rasterizer and fragment
    quads per scene against n, with the paper's published points as hollow markers."""
    series = []
    for k, scene in enumerate(scenes):
        pom = tables.pomegranate_runs(runs, scene)
        if not pom:
            continue
        for unit, marker in (("rasterizer", "dot"), ("fragment", "square")):
            color = svg.PALETTE[(2 * k + (unit == "fragment")) % len(svg.PALETTE)]
            pts = [(r.n, runstats.unit_balance(r).get(unit)) for r in pom]
            pts = [(n, b) for n, b in pts if b]
            if not pts:
                continue
            series.append({"label": "%s %s max" % (scene, unit), "points": [(n, b[1]) for n, b in pts],
                           "color": color, "marker": marker})
            series.append({"label": "%s %s min" % (scene, unit), "points": [(n, b[0]) for n, b in pts],
                           "color": color, "dash": "5 3", "marker": None})
            pub = paper.PUBLISHED_BALANCE.get(scene, {}).get(unit)
            if pub:
                series.append({"label": "paper %s %s max" % (scene, unit),
                               "points": sorted((n, b[1]) for n, b in pub.items()),
                               "color": color, "marker": "hollow", "line": False})
    return svg.line_plot(series, "Load balance vs pipelines (quads per unit)", "pipelines n (log scale)",
                         "min or max over average")


DASH = {"one": "", "parallel": "6 3", "fill": "2 2"}


def speedup_plot(runs, scenes):
    """The model's speedup bound for n = 1..64 per scene in its three readings (solid:
    one interface, dashed: parallel interface, dotted: fill stages only); the measured n
    as dots; the paper's Figure 10 speedups at 64 as hollow circles."""
    series = []
    for k, scene in enumerate(scenes):
        pom = tables.pomegranate_runs(runs, scene)
        color = svg.PALETTE[k % len(svg.PALETTE)]
        for mode in scaling.MODES:
            curve, measured = scaling.curve(pom, mode)
            if not curve:
                continue
            series.append({"label": "%s, %s" % (scene, scaling.MODE_LABELS[mode]),
                           "points": [(n, s) for n, s, _ in curve], "color": color, "dash": DASH[mode]})
            series.append({"label": "", "points": [(n, s) for n, s, _ in measured], "color": color,
                           "marker": "dot", "line": False, "legend": False})
        pub = paper.FIGURE10_SPEEDUP_64.get(scene)
        if pub and pom:
            series.append({"label": "paper %s (Fig. 10)" % scene, "points": [(64, pub)], "color": color,
                           "marker": "hollow", "line": False})
    return svg.line_plot(series, "Model bound on speedup vs pipelines (dots: measured n)",
                         "pipelines n (log scale)", "speedup bound T(1)/T(n)", ylo=0, diagonal=True)


def architecture_plot(runs, scene):
    """Speedup bound per architecture against n (a point where only one n was run)."""
    scene_runs = [r for r in runs if r.scene == scene]
    archs = scaling.architecture_bounds(scene_runs)
    if len(archs) < 2:
        return None
    groups, labels = [], [scaling.MODE_LABELS[m] for m in scaling.MODES]
    for arch, pts in sorted(archs.items(), key=lambda a: (a[0] != "pomegranate", a[0])):
        top = max(n for n, _, _, _ in pts)
        groups.append(("%s n=%d" % (paper.architecture_label(arch).split(" (")[0], top),
                       [next((b for n, m, b, _ in pts if n == top and m == mode), None) for mode in scaling.MODES]))
    return svg.bar_chart(groups, labels, "%s: model bound per architecture (cf. Fig. 11)" % scene, "speedup bound")


def architecture_table(runs, scene):
    scene_runs = [r for r in runs if r.scene == scene]
    archs = scaling.architecture_bounds(scene_runs)
    if len(archs) < 2:
        return None
    rows = []
    for arch, pts in sorted(archs.items(), key=lambda a: (a[0] != "pomegranate", a[0])):
        run_by_n = {r.n: r for r in scene_runs if r.arch == arch}
        for n in sorted({p[0] for p in pts}):
            b = runstats.unit_balance(run_by_n[n])
            row = [paper.architecture_label(arch), str(n), tables.pair(b.get("rasterizer")),
                   tables.pair(b.get("fragment"))]
            for mode in scaling.MODES:
                p = next(p for p in pts if p[0] == n and p[1] == mode)
                row.append("%.1f (%s)" % (p[2], p[3]) if p[2] else "&ndash;")
            rows.append(row)
    return tables.table(["architecture", "n", "rasterizer balance", "fragment balance"] +
                        ["bound, %s (limit)" % scaling.MODE_LABELS[m] for m in scaling.MODES], rows)


def traffic_plot(runs, scenes):
    groups, types = tables.traffic_groups(runs, scenes)
    if not groups:
        return None
    return svg.bar_chart(groups, types, "Traffic by type at n = 64 (average per pipeline)", "KB per pipeline")
