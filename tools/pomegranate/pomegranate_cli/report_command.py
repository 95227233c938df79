"""`pomegranate report`: statistics files (POMEGRANATE_STATS, from `pomegranate run
--stats`, `compare` or the demo) into the HTML report of tools/report: Tables 1, 3, 4
and 5 beside the paper's, plots, the scalability model. Each file is one run; its name
gives the scene (<scene>-n<N>[-<arch>].json as the demo writes them, otherwise the
file's name), its contents the pipeline count and architecture. With --images DIR the
images the demo names <scene>-native.png / <scene>-n<N>.png are compared and shown too.
"""

import argparse
import os
from html import escape

import report     # tools/report, on the path the launcher sets
import runstats

from . import summary
from .errors import EXIT_OK, EXIT_STATUS_TEXT, usage

EPILOG = """examples:
  pomegranate run --stats vkcube-n4.json -- vkcube --c 30
  pomegranate report vkcube-n4.json -o vkcube.html
  pomegranate report out/demo/samples/*.json --images out/demo/samples -o report.html

""" + EXIT_STATUS_TEXT


def add_parser(subparsers):
    p = subparsers.add_parser("report", help="turn statistics files into the HTML report",
                              description="Writes the HTML report (the paper's tables and plots beside ours) "
                                          "of one or more statistics files.",
                              epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("stats", nargs="*", metavar="STATS.json", help="statistics files (POMEGRANATE_STATS)")
    p.add_argument("-o", "--out", metavar="FILE", default="report.html", help="the page to write (default report.html)")
    p.add_argument("--images", metavar="DIR", help="a directory with the demo's images to compare and show")
    p.add_argument("--title", metavar="TEXT", default="Pomegranate-VK report", help="the page's title")
    p.set_defaults(handler=run)


def run(args, locations, progress):
    if not args.stats:
        raise usage("no statistics files given: pomegranate report STATS.json... [-o report.html]")
    if args.images and not os.path.isdir(args.images):
        raise usage("--images %s is not a directory" % args.images)
    out_dir = os.path.dirname(os.path.abspath(args.out))
    if not os.path.isdir(out_dir):
        raise usage("cannot write %s: directory %s does not exist" % (args.out, out_dir))
    runs = []
    for path in args.stats:
        summary.load_document(path)          # a clear error for a file that is not ours
        try:
            runs.append(runstats.load_run(path))
        except ValueError as e:
            raise usage(str(e))
    runs.sort(key=lambda r: (r.scene, r.arch != "pomegranate", r.arch, r.n))
    scenes = report.scene_order(runs)
    logs = report.sample_logs(args.images, scenes) if args.images else {}
    sets = report.image_sets(args.images, scenes) if args.images else {}
    inputs = ", ".join("<code>%s</code>" % escape(p) for p in args.stats)
    page, runs, scenes, image_summary = report.build_page(runs, [], scenes, logs, sets, inputs, [], args.title)
    with open(args.out, "w", encoding="utf-8") as f:
        f.write(page)
    progress.note("report of %d statistics file(s), scene(s) %s: %s" % (len(runs), ", ".join(scenes), args.out))
    identical = sum(1 for _, _, d in image_summary if d.get("identical"))
    if image_summary:
        progress.note("%d of %d layer images identical to native" % (identical, len(image_summary)))
    return EXIT_OK
