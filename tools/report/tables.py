"""The report's tables as HTML, and the sentences that explain them: Table 1 (scenes),
Tables 3 and 4 (load balance against the paper), Table 5 (traffic by type), and the
reasons the report can see when our balance is worse than the paper's."""

import math
from html import escape

import paper
import runstats

BALANCE_ROWS = ("geometry", "rasterizer", "texture", "fragment", "network")


def pair(b):
    return "&ndash;" if b is None else "%.2f/%.2f" % b


def num(v):
    if v is None:
        return "&ndash;"
    if isinstance(v, float) and not v.is_integer():
        return "%.2f" % v if abs(v) < 100 else "{:,.0f}".format(v)
    return "{:,}".format(int(v))


def si(v):
    for unit, scale in (("G", 1e9), ("M", 1e6), ("K", 1e3)):
        if abs(v) >= scale:
            return "%.3g%s" % (v / scale, unit)
    return "%.3g" % v


def table(header, rows, cls=""):
    out = ['<table class="%s"><tr>%s</tr>' % (cls, "".join("<th>%s</th>" % h for h in header))]
    for r in rows:
        out.append("<tr>%s</tr>" % "".join("<td>%s</td>" % c for c in r))
    out.append("</table>")
    return "\n".join(out)


def pomegranate_runs(runs, scene):
    return sorted([r for r in runs if r.scene == scene and r.arch == "pomegranate"], key=lambda r: r.n)


def scene_counts(run):
    g = run.geometry
    quads = sum(run.column("rasterizers", "quads"))
    frags = sum(run.column("rasterizers", "fragments"))
    return {"triangles": g.get("input_primitives"), "fragments": frags, "quads": quads,
            "pieces": g.get("pieces", g.get("setup_primitives")), "vertices": g.get("vertices"),
            "next_r": run.ordering.get("next_r"), "draws": g.get("draws")}


def table1(runs, scenes, sample_logs):
    """Our scenes next to the paper's Table 1, with frame times from the samples' logs."""
    rows = []
    for scene in scenes:
        pom = pomegranate_runs(runs, scene)
        if not pom:
            continue
        c = scene_counts(pom[0])
        p = paper.TABLE1.get(scene, {})
        log = sample_logs.get(scene, {})
        fpt = c["fragments"] / c["triangles"] if c["triangles"] else None
        pfpt = p["fragments"] / p["triangles"] if p else None
        native = log.get("native_ms")
        layer = log.get("layer_ms", {})
        times = ", ".join("n=%d: %.0f ms (%.0fx)" % (n, t, t / native) if native else "n=%d: %.0f ms" % (n, t)
                          for n, t in sorted(layer.items()))
        rows.append([escape(scene), escape(log.get("input", "")), escape(log.get("output", "")),
                     "%s (paper %s)" % (si(c["triangles"] or 0), si(p["triangles"]) if p else "&ndash;"),
                     "%s (paper %s)" % (si(c["fragments"]), si(p["fragments"]) if p else "&ndash;"),
                     "%.1f (paper %.1f)" % (fpt or 0, pfpt or 0),
                     "%.2f" % (c["fragments"] / c["quads"]) if c["quads"] else "&ndash;",
                     "%.0f ms" % native if native else "&ndash;", times or "&ndash;"])
    return table(["scene", "input", "output", "triangles", "fragments", "fragments / triangle",
                  "fragments / quad (paper 1.34-3.95)", "native frame", "layer frame (x native)"], rows)


def balance_table(runs, scene):
    """Our min/max over average per unit type at every measured n, and the paper's at
    4, 16, 64 (Table 3 for Nurbs, Table 4 for Tex3D; none for March)."""
    pom = pomegranate_runs(runs, scene)
    ours = {r.n: runstats.unit_balance(r) for r in pom}
    published = paper.PUBLISHED_BALANCE.get(scene, {})
    pns = sorted({n for row in published.values() for n in row})
    header = ["unit (work measured in)"] + ["ours n=%d" % n for n in sorted(ours)] + ["paper n=%d" % n for n in pns]
    measure = {"geometry": "triangles", "rasterizer": "quads", "texture": "texel requests or quads",
               "fragment": "quads", "network": "bytes per pipeline"}
    rows = []
    for unit in BALANCE_ROWS:
        mine = [ours[n].get(unit) for n in sorted(ours)]
        theirs = [published.get(unit, {}).get(n) for n in pns]
        if all(b is None for b in mine + theirs):
            continue
        rows.append(["%s (%s)" % (unit, measure[unit])] + [pair(b) for b in mine] + [pair(b) for b in theirs])
    note = paper.PUBLISHED_BALANCE_NOTE.get(scene)
    html = table(header, rows, "balance")
    if note:
        html += '<p class="muted">Paper: %s.</p>' % escape(note)
    if any(b.get("geometry", (1, 1))[0] == 0 for b in ours.values()) and published.get("geometry", {}).get(4) == (1.0, 1.0):
        html += ('<p class="muted">Geometry: our sample submits from one context, so one geometry unit does all '
                 'of it (0/n); the paper\'s %s submits from n threads, one per geometry unit.</p>' % escape(scene))
    if not any("network" in b for b in ours.values()):
        html += ('<p class="muted">No network row for our runs: the statistics give traffic totals, not bytes '
                 'per pipeline (see the traffic section).</p>')
    return html


def headline_balance(runs, scenes, n=64):
    """The Tables 3 and 4 summary: rasterizer and fragment balance at n, ours vs paper."""
    rows = []
    for scene in scenes:
        run = next((r for r in pomegranate_runs(runs, scene) if r.n == n), None)
        pub = paper.PUBLISHED_BALANCE.get(scene, {})
        b = runstats.unit_balance(run) if run else {}
        rows.append([escape(scene),
                     pair(b.get("rasterizer")), pair(pub.get("rasterizer", {}).get(n)),
                     pair(b.get("fragment")), pair(pub.get("fragment", {}).get(n))])
    return table(["scene (n = %d)" % n, "rasterizer ours", "rasterizer paper", "fragment ours", "fragment paper"],
                 rows, "balance")


def _worse(ours, theirs):
    return ours is not None and theirs is not None and (round(ours[1], 2) > theirs[1] or round(ours[0], 2) < min(theirs))


def balance_verdict(runs, scene, n=64):
    """Sentences saying whether our balance at n is worse than the paper's, and why."""
    run = next((r for r in pomegranate_runs(runs, scene) if r.n == n), None)
    if run is None:
        return "<p>No n = %d run for %s.</p>" % (n, escape(scene))
    ours = runstats.unit_balance(run)
    pub = paper.PUBLISHED_BALANCE.get(scene)
    if pub is None:
        ref = paper.PUBLISHED_BALANCE["nurbs"]
        basis = "the paper publishes no %s balance; compared with its Nurbs figures, which it calls similar" % scene
    else:
        ref, basis = pub, "compared with the paper's table"
    worse = [u for u in ("rasterizer", "fragment") if _worse(ours.get(u), ref.get(u, {}).get(n))]
    c = scene_counts(run)
    p = paper.TABLE1.get(scene)
    text = []
    if not worse:
        text.append("At n = %d our rasterizer and fragment balance is as good as the paper's (%s)." % (n, basis))
        return "<p>%s</p>" % " ".join(text)
    text.append("At n = %d our %s balance is <b>worse than the paper's</b> (%s)." % (n, " and ".join(worse), basis))
    reasons = []
    if p:
        per_unit, paper_per_unit = c["fragments"] / n, p["fragments"] / n
        reasons.append("the scene is smaller: %s fragments per pipeline against the paper's %s (%.0fx fewer), so "
                       "the same absolute variation is a larger fraction of the average"
                       % (si(per_unit), si(paper_per_unit), paper_per_unit / max(per_unit, 1)))
    if "rasterizer" in worse:
        blocks = c["next_r"] or (c["pieces"] or 0) / 16.0
        if p and blocks:
            paper_blocks = max(p["triangles"] / 16.0, p["fragments"] / 4096.0)
            reasons.append("the rasterizers receive work in round-robin blocks (16 triangles or 4096 fragments, "
                           "section 3.2); we have about %.0f blocks per rasterizer, the paper's scene at least "
                           "%.0f, and the imbalance of a sum of random block sizes shrinks only with the square "
                           "root of their number" % (blocks / n, paper_blocks / n))
        if c["pieces"] and c["triangles"] and c["pieces"] > 1.5 * c["triangles"]:
            reasons.append("large primitives are cut into 64x64-stamp pieces of very different sizes (%d pieces "
                           "from %d triangles), each a block of its own" % (c["pieces"], c["triangles"]))
            draws = c.get("draws") or 0
            if draws > 1 and c["pieces"] % draws == 0 and math.gcd(c["pieces"] // draws, n) > 1:
                per_draw = c["pieces"] // draws
                reasons.append("every draw is cut into the same %d pieces, and %d and n = %d have the common factor "
                               "%d, so round robin hands a rasterizer the same few screen stamps draw after draw and "
                               "their different coverage never averages out (a larger frame gives each rasterizer "
                               "more, different stamps per draw)" % (per_draw, per_draw, n, math.gcd(per_draw, n)))
    if "fragment" in worse:
        reasons.append("the fragment processors own interleaved 2x2 quads of the screen; with %s quads per "
                       "fragment processor, the covered region's edges are a larger part of each one's share"
                       % si(sum(run.column("fragments", "quads")) / n))
    text.append("Reasons visible in the statistics: " + "; ".join(reasons) + ".")
    return "<p>%s</p>" % " ".join(text)


def traffic_table(runs, scenes, model_times, n=64):
    """Table 5 from the traffic fields, or a sentence saying they are absent."""
    have = [r for r in runs if r.arch == "pomegranate" and r.n == n and r.has_traffic() and r.scene in scenes]
    if not have:
        return None
    rows = []
    types = [t for t in paper.TRAFFIC_TYPES if any(t in r.traffic for r in have)]
    types += sorted({t for r in have for t in r.traffic} - set(types))
    for t in types + ["total"]:
        row = [escape(t)]
        for scene in scenes:
            run = next((r for r in have if r.scene == scene), None)
            if run is None:
                row += ["&ndash;", "&ndash;"]
                continue
            if t == "total":
                per = runstats.traffic_per_pipeline(run)
                value = per if per else sum(runstats.traffic_total(v) for v in run.traffic.values())
            else:
                value = run.traffic.get(t)
            if value is None:
                row += ["&ndash;", "&ndash;"]
                continue
            avg, mx = runstats.traffic_avg_max(value, run.n)
            seconds = model_times.get(scene)
            rate = ("%.2f/%s" % (avg / seconds / 1e9, "%.2f" % (mx / seconds / 1e9) if mx is not None else "?")
                    if seconds else "&ndash;")
            row.append("%s/%s" % (si(avg), si(mx) if mx is not None else "?"))
            pub = paper.TABLE5.get(scene, {}).get(t)
            row.append("%s (paper %s)" % (rate, "%.2f/%.2f" % pub if pub else "&ndash;"))
        rows.append(row)
    header = ["traffic type"]
    for scene in scenes:
        header += ["%s bytes/pipeline avg/max" % scene, "%s GB/s at the model's frame time" % scene]
    return table(header, rows, "traffic")


def traffic_groups(runs, scenes, n=64):
    """(groups, series labels) for a bar chart of average bytes per pipeline by type."""
    have = {r.scene: r for r in runs if r.arch == "pomegranate" and r.n == n and r.has_traffic()}
    types = [t for t in paper.TRAFFIC_TYPES if any(t in r.traffic for r in have.values())]
    groups = []
    for scene in scenes:
        if scene in have:
            groups.append((scene, [runstats.traffic_avg_max(have[scene].traffic[t], n)[0] / 1e3
                                   if t in have[scene].traffic else None for t in types]))
    return groups, types
