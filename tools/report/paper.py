"""The Pomegranate paper's published numbers and unit rates (Eldridge, Igehy, Hanrahan,
SIGGRAPH 2000; /work/shared/pomegranate-paper.txt), transcribed by hand with the section
or table each comes from, so the report can print them next to what we measure.

Balance entries are (min/average, max/average) pairs; traffic entries are
(average, maximum) GB/s per pipeline.
"""

# Unit rates of one pipeline.  Every rate names the sentence of the paper it comes from.
RATES = {
    "geometry_vertices_per_s": 20e6,   # 3.2: "The T&L engine has a maximum performance of
                                       # 20 million transformed and lit vertices per second."
    "rasterizer_quads_per_s": 100e6,   # 3.3: "emits 2x2 fragment quads at 100 MHz"
    "rasterizer_setup_cycles": 3,      # 3.3: "requires 3 cycles for triangle setup"
    "rasterizer_clock_hz": 100e6,      # 3.3: the same 100 MHz clock (peak 400 Mpixel/s)
    "texture_quads_per_s": 100e6,      # 3.4: "At 100 Mquad/sec, the texture processor sends
                                       # 4 GB/sec of traffic to the fragment processors."
    "fragment_pixels_per_s": 400e6,    # 3.5: "At 400 Mpixel/sec ... fragment processing
                                       # utilizes 3.2 to 4.8 GB/sec" (one quad per cycle)
    "network_bytes_per_s": 10e9,       # 3.1: "each channel runs at 10 GB/sec"
    "host_bytes_per_s": 1e9,           # 3.2: "the host interface bandwidth is 1 GB/sec"
}

RATE_CITATIONS = [
    ("geometry", "20 Mvertex/s per T&L engine", "section 3.2"),
    ("rasterizer", "one 2x2 quad per 100 MHz cycle (400 Mpixel/s peak) plus 3 cycles of "
     "setup per primitive", "section 3.3"),
    ("texture", "100 Mquad/s (the rate the texture processor is fed at)", "section 3.4"),
    ("fragment", "400 Mpixel/s = 100 Mquad/s (one quad per cycle)", "section 3.5"),
    ("network", "10 GB/s per channel (per pipeline port)", "section 3.1"),
]

# Table 1: benchmark scenes.
TABLE1 = {
    "march": {"input": "400^3 volume", "output": "2.5K x 2K", "triangles": 1.53e6, "fragments": 10.4e6},
    "nurbs": {"input": "1632 patches, 8 passes", "output": "2.5K x 2K", "triangles": 6.68e6, "fragments": 5.81e6},
    "tex3d": {"input": "256^3 volume", "output": "1K x 1K", "triangles": 512, "fragments": 92.5e6},
}

# Table 3 (Nurbs) and Table 4 (Tex3D): min/max over average at n = 4, 16, 64.
# Section 5.2: "The results for March are not shown, but they are qualitatively similar"
# (to Nurbs), so the paper publishes no March balance.
TABLE3_NURBS = {
    "geometry": {4: (1.00, 1.00), 16: (1.00, 1.00), 64: (1.00, 1.00)},
    "rasterizer": {4: (1.00, 1.00), 16: (1.00, 1.00), 64: (0.98, 1.02)},
    "fragment": {4: (1.00, 1.00), 16: (0.99, 1.01), 64: (0.99, 1.01)},
    "network": {4: (0.98, 1.04), 16: (0.97, 1.27), 64: (0.95, 2.63)},
}
TABLE4_TEX3D = {
    "geometry": {4: (0.00, 4.00), 16: (0.00, 16.0), 64: (0.00, 64.0)},
    # "1.03/1.00" at n = 4 is printed so in the paper (a minimum above the maximum).
    "rasterizer": {4: (1.03, 1.00), 16: (1.00, 1.00), 64: (1.00, 1.00)},
    "texture": {4: (1.00, 1.00), 16: (1.00, 1.00), 64: (0.99, 1.00)},
    "fragment": {4: (1.00, 1.00), 16: (1.00, 1.00), 64: (1.00, 1.01)},
    "network": {4: (1.00, 1.01), 16: (1.00, 1.04), 64: (0.99, 1.15)},
}
PUBLISHED_BALANCE = {"nurbs": TABLE3_NURBS, "tex3d": TABLE4_TEX3D}
PUBLISHED_BALANCE_NOTE = {
    "march": "not published (section 5.2: 'qualitatively similar' to Nurbs)",
}

# Table 5: network traffic by type, 64 pipelines, average/maximum GB/s per pipeline.
TABLE5 = {
    "march": {"geometry": (0.84, 0.85), "sequencer": (0.02, 1.06), "texture": (0.0, 0.0),
              "fragment": (1.82, 1.84), "total": (2.68, 3.71)},
    "nurbs": {"geometry": (0.54, 0.58), "sequencer": (0.05, 2.95), "texture": (0.0, 0.0),
              "fragment": (1.19, 1.20), "total": (1.78, 4.67)},
    "tex3d": {"geometry": (0.01, 0.93), "sequencer": (0.00, 0.14), "texture": (3.00, 3.01),
              "fragment": (3.31, 3.32), "total": (6.33, 7.26)},
}
TRAFFIC_TYPES = ["geometry", "sequencer", "texture", "fragment", "display"]

# Figure 10 / section 5.1: measured speedup at 64 pipelines.
FIGURE10_SPEEDUP_64 = {
    "march": 58.0,         # "a 58x speedup over a single pipeline architecture"
    "nurbs": 0.99 * 64,    # "At 64 processors the hardware is operating at 99% efficiency"
    "tex3d": 56.0,         # "a 56x speedup over a single pipeline architecture"
}

# Section 5.4: the comparison architectures of Figure 11.
ARCHITECTURE_LABELS = {
    "pomegranate": "Pomegranate",
    "sort-first": "sort-first (32x32 tiles)",
    "sort-middle-tiled": "sort-middle tiled (32x32)",
    "sort-middle-interleaved": "sort-middle interleaved (2x2)",
    "sort-last": "sort-last fragment",
    "sort-last-fragment": "sort-last fragment",
}


def architecture_label(name):
    key = (name or "pomegranate").replace("_", "-").lower()
    return ARCHITECTURE_LABELS.get(key, name)
