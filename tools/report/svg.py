"""Plots as inline SVG, written by hand (no plotting library): a line plot with a
log2 or linear x axis and optional reference markers, and a grouped bar chart."""

import math
from html import escape

PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]
W, H = 660, 360
LEFT, RIGHT, TOP, BOTTOM = 62, 215, 34, 48


def _fmt(v):
    if v == 0:
        return "0"
    if abs(v) >= 100:
        return "%d" % round(v)
    if abs(v) >= 10:
        return ("%.1f" % v).rstrip("0").rstrip(".")
    return ("%.2f" % v).rstrip("0").rstrip(".")


def nice_ticks(lo, hi, count=5):
    """About `count` round tick values covering [lo, hi]."""
    if hi <= lo:
        hi = lo + 1.0
    raw = (hi - lo) / count
    mag = 10 ** math.floor(math.log10(raw))
    step = min((s * mag for s in (1, 2, 2.5, 5, 10) if s * mag >= raw), default=10 * mag)
    start = math.floor(lo / step) * step
    ticks = []
    v = start
    while v <= hi + step * 1e-9:
        ticks.append(round(v, 10))
        v += step
    return ticks


class _Frame:
    def __init__(self, xlo, xhi, ylo, yhi, xlog):
        self.xlo, self.xhi, self.ylo, self.yhi, self.xlog = xlo, xhi, ylo, yhi, xlog

    def x(self, v):
        if self.xlog:
            a, b, v = math.log2(self.xlo), math.log2(self.xhi), math.log2(max(v, 1e-12))
        else:
            a, b = self.xlo, self.xhi
        return LEFT + (v - a) / ((b - a) or 1) * (W - LEFT - RIGHT)

    def y(self, v):
        return H - BOTTOM - (v - self.ylo) / ((self.yhi - self.ylo) or 1) * (H - TOP - BOTTOM)


def _axes(parts, f, xticks, yticks, title, xlabel, ylabel):
    x0, x1, y0, y1 = LEFT, W - RIGHT, TOP, H - BOTTOM
    parts.append('<rect x="%d" y="%d" width="%d" height="%d" fill="white" stroke="#888"/>' % (x0, y0, x1 - x0, y1 - y0))
    for t in yticks:
        y = f.y(t)
        parts.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#e6e6e6"/>' % (x0, y, x1, y))
        parts.append('<text x="%d" y="%.1f" font-size="11" text-anchor="end">%s</text>' % (x0 - 5, y + 4, _fmt(t)))
    for t in xticks:
        x = f.x(t)
        parts.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#e6e6e6"/>' % (x, y0, x, y1))
        parts.append('<text x="%.1f" y="%d" font-size="11" text-anchor="middle">%s</text>' % (x, y1 + 15, _fmt(t)))
    parts.append('<text x="%d" y="18" font-size="13" font-weight="bold">%s</text>' % (x0, escape(title)))
    parts.append('<text x="%d" y="%d" font-size="12" text-anchor="middle">%s</text>'
                 % ((x0 + x1) // 2, H - 10, escape(xlabel)))
    parts.append('<text x="14" y="%d" font-size="12" text-anchor="middle" transform="rotate(-90 14 %d)">%s</text>'
                 % ((y0 + y1) // 2, (y0 + y1) // 2, escape(ylabel)))


def _legend(parts, entries):
    x, y = W - RIGHT + 10, TOP + 6
    for label, color, dash, marker in entries:
        if dash is not None:
            parts.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"%s/>'
                         % (x, y, x + 22, y, color, ' stroke-dasharray="%s"' % dash if dash else ""))
        if marker:
            parts.append(_marker(x + 11, y, color, marker))
        parts.append('<text x="%d" y="%d" font-size="11">%s</text>' % (x + 27, y + 4, escape(label)))
        y += 16


def _marker(x, y, color, kind):
    if kind == "hollow":
        return '<circle cx="%.1f" cy="%.1f" r="4" fill="white" stroke="%s" stroke-width="1.8"/>' % (x, y, color)
    if kind == "square":
        return '<rect x="%.1f" y="%.1f" width="8" height="8" fill="%s"/>' % (x - 4, y - 4, color)
    if kind == "diamond":
        return ('<path d="M %.1f %.1f l 5 5 l -5 5 l -5 -5 z" fill="white" stroke="%s" stroke-width="1.8"/>'
                % (x, y - 5, color))
    return '<circle cx="%.1f" cy="%.1f" r="3.5" fill="%s"/>' % (x, y, color)


def line_plot(series, title, xlabel, ylabel, xlog=True, ylo=None, yhi=None, diagonal=False):
    """series: list of dicts {label, points: [(x, y)], color?, dash?, marker?, line?}.
    marker: None, "dot", "hollow", "square", "diamond"; line False draws markers only."""
    xs = [p[0] for s in series for p in s["points"] if p[1] is not None]
    ys = [p[1] for s in series for p in s["points"] if p[1] is not None]
    if not xs:
        return '<p class="muted">(no data to plot: %s)</p>' % escape(title)
    xlo, xhi = min(xs), max(xs)
    if xlog:
        xlo, xhi = 2 ** math.floor(math.log2(xlo)), 2 ** math.ceil(math.log2(xhi))
        if xhi == xlo:
            xhi = xlo * 2
        xticks = [2 ** k for k in range(int(math.log2(xlo)), int(math.log2(xhi)) + 1)]
    else:
        xticks = nice_ticks(xlo, xhi)
        xlo, xhi = xticks[0], xticks[-1]
    lo = min(ys) if ylo is None else ylo
    hi = max(ys) if yhi is None else yhi
    if diagonal:
        hi = max(hi, xhi)
    pad = (hi - lo) * 0.05 or 0.05
    yticks = nice_ticks(lo - (pad if ylo is None else 0), hi + pad)
    f = _Frame(xlo, xhi, yticks[0], yticks[-1], xlog)
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
             'font-family="sans-serif">' % (W, H, W, H)]
    _axes(parts, f, xticks, yticks, title, xlabel, ylabel)
    legend = []
    if diagonal:
        parts.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#aaa" stroke-dasharray="2 3"/>'
                     % (f.x(xlo), f.y(max(xlo, f.ylo)), f.x(xhi), f.y(min(xhi, f.yhi))))
        legend.append(("linear (ideal)", "#aaa", "2 3", None))
    for k, s in enumerate(series):
        color = s.get("color", PALETTE[k % len(PALETTE)])
        pts = [(f.x(x), f.y(y)) for x, y in s["points"] if y is not None]
        dash = s.get("dash", "")
        if s.get("line", True) and len(pts) > 1:
            d = " ".join(("M" if i == 0 else "L") + " %.1f %.1f" % p for i, p in enumerate(pts))
            parts.append('<path d="%s" fill="none" stroke="%s" stroke-width="2"%s/>'
                         % (d, color, ' stroke-dasharray="%s"' % dash if dash else ""))
        marker = s.get("marker")
        if marker:
            for x, y in pts:
                parts.append(_marker(x, y, color, marker))
        if s.get("legend", True):
            legend.append((s["label"], color, dash if s.get("line", True) else None, marker))
    _legend(parts, legend)
    parts.append("</svg>")
    return "\n".join(parts)


def bar_chart(groups, series_labels, title, ylabel, references=None):
    """groups: list of (group label, [value per series]); references: optional list of
    (group index, series index, value) drawn as hollow diamonds (e.g. published values)."""
    values = [v for _, vs in groups for v in vs if v is not None]
    if not values:
        return '<p class="muted">(no data to plot: %s)</p>' % escape(title)
    hi = max(values + [r[2] for r in references or [] if r[2] is not None])
    yticks = nice_ticks(0, hi * 1.05 or 1)
    f = _Frame(0, len(groups), 0, yticks[-1], False)
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
             'font-family="sans-serif">' % (W, H, W, H)]
    _axes(parts, f, [], yticks, title, "", ylabel)
    slot = (W - LEFT - RIGHT) / max(len(groups), 1)
    bar = slot * 0.8 / max(len(series_labels), 1)
    for g, (label, vs) in enumerate(groups):
        gx = LEFT + g * slot + slot * 0.1
        for k, v in enumerate(vs):
            if v is None:
                continue
            y = f.y(v)
            parts.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="%s"><title>%s</title></rect>'
                         % (gx + k * bar, y, bar * 0.92, H - BOTTOM - y, PALETTE[k % len(PALETTE)],
                            escape("%s, %s: %s" % (label, series_labels[k], _fmt(v)))))
        parts.append('<text x="%.1f" y="%d" font-size="11" text-anchor="middle">%s</text>'
                     % (LEFT + (g + 0.5) * slot, H - BOTTOM + 15, escape(label)))
    for g, k, v in references or []:
        if v is not None:
            parts.append(_marker(LEFT + g * slot + slot * 0.1 + (k + 0.46) * bar, f.y(v), "#000", "diamond"))
    legend = [(s, PALETTE[k % len(PALETTE)], None, "square") for k, s in enumerate(series_labels)]
    if references:
        legend.append(("paper", "#000", None, "diamond"))
    _legend(parts, legend)
    parts.append("</svg>")
    return "\n".join(parts)
