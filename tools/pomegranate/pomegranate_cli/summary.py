"""A statistics file (POMEGRANATE_STATS, docs/statistics.md) as a few lines of text: the
render passes on the machine and on the driver with the reasons, the load balance of each
unit type, the traffic of each network, and the layer's time against the program's.

Reading and checking the file is tools/report/runstats.py's; this module adds the check
that a file is ours at all (its "schema").
"""

import json
from collections import Counter

import runstats  # tools/report, on the path the launcher sets

from .errors import usage

SCHEMA_PREFIX = "pomegranate-stats/"
TRAFFIC_ORDER = ("geometry", "sequencer", "texture", "fragment", "display")
BALANCE_ROWS = (("rasterizer", "rasterizers", "quads", "rasterizer quads"),
                ("texture", "textures", "texel_requests", "texel requests"),
                ("fragment", "fragments", "quads", "fragment quads"))


def load_document(path):
    """The parsed file, or a usage error saying why it is not a statistics file of ours."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise usage("statistics file '%s' does not exist" % path)
    except (OSError, UnicodeDecodeError) as e:
        raise usage("cannot read statistics file '%s': %s" % (path, e))
    except ValueError as e:
        raise usage("'%s' is not a Pomegranate-VK statistics file (not JSON: %s)" % (path, e))
    schema = doc.get("schema") if isinstance(doc, dict) else None
    if not isinstance(schema, str) or not schema.startswith(SCHEMA_PREFIX):
        raise usage("'%s' is not a Pomegranate-VK statistics file (no \"schema\": \"%s1\"; write one with "
                    "pomegranate run --stats FILE)" % (path, SCHEMA_PREFIX))
    return doc


def _bytes(value):
    for unit, size in (("GB", 1e9), ("MB", 1e6), ("KB", 1e3)):
        if value >= size:
            return "%.2f %s" % (value / size, unit)
    return "%d B" % value


def _seconds(ns):
    return "%.2f s" % (ns / 1e9) if ns >= 1e8 else "%.1f ms" % (ns / 1e6)


def passes_lines(doc):
    passes = [p for p in doc.get("render_passes", []) if isinstance(p, dict)]
    by_layer = [p for p in passes if p.get("rendered_by", "layer") == "layer"]
    by_driver = [p for p in passes if p.get("rendered_by", "layer") != "layer"]
    lines = ["render passes: %d on the Pomegranate machine, %d on the driver" % (len(by_layer), len(by_driver))]
    reasons = Counter(str(p.get("fallback_reason", "no reason given")) for p in by_driver)
    for reason, count in reasons.most_common():
        lines.append("  driver, %d x: %s" % (count, reason))
    return lines, by_layer


def balance_lines(run):
    if not run.layer_passes:
        return []
    lines = ["load balance over n = %d (idlest/busiest unit over the average; 1.00/1.00 is perfect):" % run.n]
    balance = runstats.unit_balance(run)
    if "geometry" in balance:
        low, high = balance["geometry"]
        lines.append("  %-18s %14s  %.2f/%.2f%s" % ("geometry", "%d tris" % run.geometry.get("input_primitives", 0),
                                                      low, high,
                                                      "" if run.geometry_units else
                                                      "  (one context: one geometry unit does it all)"))
    for name, kind, field, label in BALANCE_ROWS:
        column = run.column(kind, field)
        if not sum(column):   # statistics without texel requests: the texture stage's quads
            field, label = "quads", name + " quads"
            column = run.column(kind, field)
        total = sum(column)
        pair = balance.get(name)
        lines.append("  %-18s %14d  %s" % (label, total, "%.2f/%.2f" % pair if pair else "no work"))
    return lines


def traffic_lines(run):
    if not run.traffic:
        return []
    parts = []
    for name in TRAFFIC_ORDER + tuple(k for k in sorted(run.traffic) if k not in TRAFFIC_ORDER):
        if name in run.traffic:
            parts.append("%s %s" % (name, _bytes(runstats.traffic_total(run.traffic[name]))))
    total = sum(runstats.traffic_total(v) for v in run.traffic.values())
    return ["network traffic (paper's 20-byte flits): %s; total %s" % (", ".join(parts), _bytes(total))]


def time_lines(by_layer, program_seconds):
    wall = sum(float(p.get("time_ns", {}).get("wall", 0) or 0) for p in by_layer if isinstance(p.get("time_ns"), dict))
    if not by_layer or wall <= 0:
        return []
    frames = len({p.get("frame") for p in by_layer})
    line = "time: the machine's render passes took %s" % _seconds(wall)
    if program_seconds:
        line += " of the program's %.2f s (%.0f%%)" % (program_seconds, 100.0 * wall / 1e9 / program_seconds)
    if frames > 1:
        line += ", %s a frame over %d frames" % (_seconds(wall / frames), frames)
    return [line]


def summary_lines(path, program_seconds=None):
    """The summary of one statistics file, as lines without a prefix."""
    doc = load_document(path)
    run = runstats.load_run(path)
    lines, by_layer = passes_lines(doc)
    lines += balance_lines(run)
    lines += traffic_lines(run)
    lines += time_lines(by_layer, program_seconds)
    return lines
