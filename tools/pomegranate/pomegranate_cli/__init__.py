"""The `pomegranate` command: run a program under the Pomegranate-VK layer with a summary
of what the model did, compare a program or a gfxreconstruct trace with native
lavapipe frame by frame, and turn statistics files into the HTML report.

Modules: main (arguments, dispatch, exit statuses), errors, settings (the layer's
settings as options), launch (programs, drivers, environments), display (a private Xvfb
when there is no display), progress (step lines, a live line on a terminal), summary
(statistics to text), and one module per subcommand.
"""
