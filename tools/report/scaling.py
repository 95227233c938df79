"""A scalability model: a bound on speedup from measured per-unit work and the paper's
unit rates (paper.RATES, sections 3.1-3.5).

Every unit of a stage works at the paper's rate; the stages are perfectly pipelined, so
a frame takes at least as long as the busiest unit of the slowest stage needs for its
own work:

    T(n) = max over stages s of  max over units i of  work[s][i] / rate[s]

and the speedup over one pipeline is at most  S(n) = T(1) / T(n), where T(1) puts all of
each stage's work on one unit.  Stalls, latency, FIFO sizes and ordering waits are not
modelled, so the real speedup can only be lower: this is an upper bound, not a
simulation.

Geometry has three readings (`mode`).  Our samples submit everything from one context, so one
geometry unit does all the vertex work at every n (the paper's Tex3D, Table 4's
"0.00/n" row): the "one interface" bound.  The paper's March and Nurbs submit from n
application threads, one per geometry unit; the "parallel interface" bound divides the
vertex work evenly over the n geometry units.  The "fill" bound leaves geometry out and
shows what the measured imbalance of the rasterizer, texture and fragment stages alone
allows (the stages the paper's Tables 3 and 4 measure; our scenes have far fewer
fragments per triangle than the paper's, so geometry hides them otherwise).  Geometry
work is the statistics' vertex count (vertex shader invocations: 3 per triangle of a
list); the paper's meshes send about one vertex per triangle, so geometry time is
overstated up to 3x for March and Nurbs.

Between measured n the per-stage imbalance (max over average) is interpolated linearly
in log2 n (1.0 at n = 1) to draw the curves for n = 1..64; the measured points are
marked.
"""

import math

from paper import RATES
import runstats

STAGES = ("geometry", "rasterizer", "texture", "fragment", "network")
MODES = ("one", "parallel", "fill")
MODE_LABELS = {"one": "one interface", "parallel": "parallel interface", "fill": "fill stages only"}


def stage_work(run, mode="one"):
    """Per-unit busy time in seconds for each stage of one measured run."""
    n = max(run.n, 1)
    work = {}
    vertices = run.geometry.get("vertices", 0.0)
    if mode == "fill":
        pass
    elif run.geometry_units:
        work["geometry"] = [u.get("vertices", 0.0) / RATES["geometry_vertices_per_s"] for u in run.geometry_units]
    elif mode == "parallel":
        work["geometry"] = [vertices / n / RATES["geometry_vertices_per_s"]] * n
    else:
        work["geometry"] = [vertices / RATES["geometry_vertices_per_s"]] + [0.0] * (n - 1)
    setup = RATES["rasterizer_setup_cycles"]
    work["rasterizer"] = [(u.get("quads", 0.0) + setup * u.get("primitives", 0.0)) / RATES["rasterizer_clock_hz"]
                          for u in run.units["rasterizers"]]
    work["texture"] = [u.get("quads", 0.0) / RATES["texture_quads_per_s"] for u in run.units["textures"]]
    work["fragment"] = [u.get("quads", 0.0) * 4 / RATES["fragment_pixels_per_s"] for u in run.units["fragments"]]
    per_pipe = runstats.traffic_per_pipeline(run)
    if per_pipe and n > 1:
        work["network"] = [b / RATES["network_bytes_per_s"] for b in per_pipe]
    return work


def serial_time(baseline, mode="one"):
    """T(1): every stage's total work on one unit (no network at n = 1)."""
    work = stage_work(baseline, mode)
    totals = {s: sum(v) for s, v in work.items() if s != "network"}
    return max(totals.values()) if totals else 0.0, totals


def bound_at(run, t1, mode="one"):
    """(speedup bound, limiting stage, per-stage busiest times) for one measured run;
    t1 is serial_time(baseline, mode)[0]."""
    work = stage_work(run, mode)
    busiest = {s: max(v) for s, v in work.items() if v}
    if not busiest:
        return None, None, busiest
    limiter = max(busiest, key=busiest.get)
    t = busiest[limiter]
    return (t1 / t if t > 0 else None), limiter, busiest


def _interp_log2(points, n):
    """Linear interpolation in log2 n through sorted (n, value) points."""
    x = math.log2(n)
    for (n0, v0), (n1, v1) in zip(points, points[1:]):
        if n0 <= n <= n1:
            x0, x1 = math.log2(n0), math.log2(n1)
            return v0 if x1 == x0 else v0 + (v1 - v0) * (x - x0) / (x1 - x0)
    return points[-1][1] if n > points[-1][0] else points[0][1]


def curve(runs, mode="one", ns=None):
    """The bound for n = 1..64 (or `ns`) from the pomegranate runs of one scene.

    Returns a list of (n, bound, limiting stage) and the measured points as
    (n, bound, limiting stage)."""
    runs = sorted([r for r in runs if r.units["rasterizers"]], key=lambda r: r.n)
    if not runs:
        return [], []
    t1, totals = serial_time(runs[0], mode)
    if t1 <= 0:
        return [], []
    ratios = {s: [(1, 1.0)] for s in ("rasterizer", "texture", "fragment")}
    network = [(1, 0.0)]
    measured = []
    for r in runs:
        work = stage_work(r, mode)
        for s in ratios:
            b = runstats.balance(work.get(s, []))
            if b and r.n > 1:
                ratios[s].append((r.n, b[1]))
        if work.get("network"):
            network.append((r.n, max(work["network"])))
        bound, limiter, _ = bound_at(r, t1, mode)
        measured.append((r.n, bound, limiter))
    out = []
    for n in ns or range(1, 65):
        times = {}
        if "geometry" in totals:
            times["geometry"] = totals["geometry"] / n if mode == "parallel" else totals["geometry"]
        for s, pts in ratios.items():
            times[s] = totals.get(s, 0.0) / n * _interp_log2(sorted(pts), n)
        if len(network) > 1:
            times["network"] = _interp_log2(sorted(network), n)
        limiter = max(times, key=times.get)
        out.append((n, t1 / times[limiter] if times[limiter] > 0 else None, limiter))
    return out, measured


def architecture_bounds(scene_runs):
    """Speedup bound of every (architecture, n) measured for one scene, against the
    serial time of the scene's pomegranate run with the smallest n (the work a single
    pipeline would do, without any architecture's duplication)."""
    pom = sorted([r for r in scene_runs if r.arch == "pomegranate"], key=lambda r: r.n)
    base = pom[0] if pom else min(scene_runs, key=lambda r: r.n)
    out = {}
    for mode in MODES:
        t1, _ = serial_time(base, mode)
        for r in scene_runs:
            bound, limiter, _ = bound_at(r, t1, mode)
            out.setdefault(r.arch, []).append((r.n, mode, bound, limiter))
    return out
