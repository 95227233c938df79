"""Reading the layer's statistics JSON (runtime/stats/render_statistics.cpp to_json(),
docs/statistics.md) into one Run per file: the work of every unit summed over the render
passes the layer rendered, the geometry counters, and the traffic by type when the file
has it.  Written defensively: every field but the per-unit arrays is optional, and
unknown fields are ignored, so files from older or newer layer builds still load.

File names carry what the JSON does not (the scene): <scene>-n<N>[-<arch>].json.  The
JSON's own "pipelines" and "architecture" win over the name where present.
"""

import json
import os
import re

UNIT_KINDS = ("rasterizers", "textures", "fragments")
NAME_RE = re.compile(r"^(?P<scene>[A-Za-z0-9]+)-n(?P<n>\d+)(?:-(?P<arch>[A-Za-z0-9_.-]+))?\.json$")


class Run:
    """One statistics file: one scene at one n on one architecture."""

    def __init__(self, path, scene, n, arch):
        self.path = path
        self.scene = scene
        self.n = n
        self.arch = arch
        self.layer_passes = 0
        self.driver_passes = 0
        self.fallback_reasons = []
        self.units = {k: [] for k in UNIT_KINDS}   # per unit: {field: summed value}
        self.geometry = {}                         # summed counters
        self.geometry_units = []                   # per geometry unit, when the file has them
        self.ordering = {}
        self.traffic = {}                          # type -> per-pipeline bytes (list) or total (float)
        self.warnings = []

    def column(self, kind, field):
        return [float(u.get(field, 0)) for u in self.units.get(kind, [])]

    def has_traffic(self):
        return bool(self.traffic)

    def __repr__(self):
        return "Run(%s n=%d %s)" % (self.scene, self.n, self.arch)


def balance(values):
    """(min/average, max/average) of per-unit work, None when there is no work."""
    values = [float(v) for v in values]
    if not values:
        return None
    total = sum(values)
    if total <= 0:
        return None
    average = total / len(values)
    return (min(values) / average, max(values) / average)


def _number(v):
    if isinstance(v, bool):
        return None
    if isinstance(v, (int, float)):
        return float(v)
    return None


def _add_units(into, units):
    if not isinstance(units, list):
        return
    while len(into) < len(units):
        into.append({})
    for i, u in enumerate(units):
        if not isinstance(u, dict):
            continue
        for key, value in u.items():
            x = _number(value)
            if x is not None:
                into[i][key] = into[i].get(key, 0.0) + x


def _add_counters(into, counters):
    if not isinstance(counters, dict):
        return
    for key, value in counters.items():
        x = _number(value)
        if x is not None:
            into[key] = into.get(key, 0.0) + x


def _per_pipeline(value):
    """One traffic entry as a per-pipeline list or a total (float); None if unreadable.

    Accepts a number (total bytes), a list of numbers or of {"bytes": ...} objects (per
    pipeline), or an object holding one of those under a telling key."""
    x = _number(value)
    if x is not None:
        return x
    if isinstance(value, list):
        out = []
        for v in value:
            y = _number(v)
            if y is None and isinstance(v, dict):
                y = _per_pipeline(v)
                if isinstance(y, list):
                    y = sum(y)
            if y is None:
                return None
            out.append(float(y))
        return out
    if isinstance(value, dict):
        for key in ("per_pipeline", "pipelines", "bytes_per_pipeline", "sent", "sent_bytes",
                    "out", "bytes", "per_unit"):
            if key in value:
                y = _per_pipeline(value[key])
                if y is not None:
                    return y
        for key in ("total", "total_bytes", "bytes_total"):
            y = _number(value.get(key))
            if y is not None:
                return y
    return None


def _add_traffic(into, traffic):
    if not isinstance(traffic, dict):
        return
    items = traffic.get("by_type", traffic)
    if not isinstance(items, dict):
        return
    for name, value in items.items():
        # docs/statistics.md TRAFFIC: {"bytes_per_flit", "<type>_bytes"..., "total_bytes",
        # "geometry_ring_bytes"}: totals over the pass, by the paper's five types.
        if name in ("total", "unit", "units", "packet_bytes", "bytes_per_flit", "total_bytes",
                    "geometry_ring_bytes"):
            continue
        if name.endswith("_bytes"):
            name = name[:-len("_bytes")]
        v = _per_pipeline(value)
        if v is None:
            continue
        old = into.get(name)
        if old is None:
            into[name] = v
        elif isinstance(old, list) and isinstance(v, list):
            while len(old) < len(v):
                old.append(0.0)
            for i, b in enumerate(v):
                old[i] += b
        else:
            into[name] = traffic_total(old) + traffic_total(v)


def traffic_total(v):
    """One traffic entry (per-pipeline list or total) as its total bytes."""
    return sum(v) if isinstance(v, list) else float(v)


def parse_name(path):
    m = NAME_RE.match(os.path.basename(path))
    if not m:
        return None
    return m.group("scene").lower(), int(m.group("n")), (m.group("arch") or "pomegranate").lower()


def load_run(path):
    """A Run from one statistics file; raises ValueError with the reason if unusable."""
    named = parse_name(path)
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError("%s: %s" % (path, e))
    if not isinstance(doc, dict):
        raise ValueError("%s: not a JSON object" % path)
    scene, n, arch = named if named else (os.path.splitext(os.path.basename(path))[0], 0, "pomegranate")
    if isinstance(doc.get("pipelines"), int) and doc["pipelines"] > 0:
        n = doc["pipelines"]
    if isinstance(doc.get("architecture"), str) and doc["architecture"]:
        arch = doc["architecture"].lower()
    run = Run(path, scene, n, arch.replace("_", "-"))
    passes = doc.get("render_passes", [])
    if not isinstance(passes, list):
        passes = []
    for p in passes:
        if not isinstance(p, dict):
            continue
        if p.get("rendered_by", "layer") != "layer":
            run.driver_passes += 1
            reason = p.get("fallback_reason")
            if isinstance(reason, str) and reason not in run.fallback_reasons:
                run.fallback_reasons.append(reason)
            continue
        run.layer_passes += 1
        for kind in UNIT_KINDS:
            _add_units(run.units[kind], p.get(kind))
        _add_counters(run.geometry, p.get("geometry"))
        for key in ("geometry_units", "geometries"):
            _add_units(run.geometry_units, p.get(key))
        _add_counters(run.ordering, p.get("ordering"))
        _add_traffic(run.traffic, p.get("traffic"))
    if not run.traffic:
        summary = doc.get("summary") if isinstance(doc.get("summary"), dict) else {}
        _add_traffic(run.traffic, doc.get("traffic", summary.get("traffic")))
    if run.n <= 0:
        run.n = max([len(run.units[k]) for k in UNIT_KINDS] + [1])
    for kind in UNIT_KINDS:
        if run.units[kind] and len(run.units[kind]) != run.n:
            run.warnings.append("%s: %d %s for n = %d" % (path, len(run.units[kind]), kind, run.n))
    return run


def load_dir(directory):
    """Every <scene>-n<N>[-<arch>].json under `directory` (sorted); unusable files are
    returned as (path, reason) in the second list."""
    runs, problems = [], []
    if not os.path.isdir(directory):
        return runs, [(directory, "no such directory")]
    for name in sorted(os.listdir(directory)):
        if not name.endswith(".json") or not parse_name(name):
            continue
        try:
            runs.append(load_run(os.path.join(directory, name)))
        except ValueError as e:
            problems.append((os.path.join(directory, name), str(e)))
    runs.sort(key=lambda r: (r.scene, r.arch != "pomegranate", r.arch, r.n))
    return runs, problems


def unit_balance(run):
    """Balance per unit type as the paper measures it (Tables 3, 4): geometry in
    triangles, rasterization and composition in fragment quads, texture in texel-block
    requests by owning pipeline (texture quads in statistics without them), network in
    bytes per pipeline.  Missing types are absent."""
    out = {}
    if run.geometry_units:
        tri = [u.get("input_primitives", u.get("triangles", 0)) for u in run.geometry_units]
        b = balance(tri)
        if b:
            out["geometry"] = b
    elif run.geometry.get("input_primitives"):
        # One application context feeds one geometry unit: all of it on unit 0.
        out["geometry"] = (0.0, float(run.n)) if run.n > 1 else (1.0, 1.0)
    for kind, name in (("rasterizers", "rasterizer"), ("textures", "texture"), ("fragments", "fragment")):
        b = balance(run.column(kind, "quads"))
        if b:
            out[name] = b
    requests = run.column("textures", "texel_requests")
    if requests and sum(requests) > 0:
        out["texture"] = balance(requests)
    per_pipe = traffic_per_pipeline(run)
    if per_pipe:
        b = balance(per_pipe)
        if b:
            out["network"] = b
    return out


def traffic_per_pipeline(run):
    """Bytes per pipeline over all traffic types, when every type is given per pipeline."""
    lists = [v for v in run.traffic.values() if isinstance(v, list)]
    if not lists or len(lists) != len(run.traffic):
        return None
    width = max(len(v) for v in lists)
    out = [0.0] * width
    for v in lists:
        for i, b in enumerate(v):
            out[i] += b
    return out


def traffic_avg_max(value, n):
    """(average, maximum) bytes per pipeline of one traffic entry."""
    if isinstance(value, list):
        if not value:
            return (0.0, 0.0)
        return (sum(value) / max(n, len(value)), max(value))
    return (float(value) / max(n, 1), None)
