"""Shared set-up for crackle's plotting scripts: argument check, matplotlib import, saving."""
import json
import sys


def start(usage):
    """Returns (data, png_path, pyplot); exits 2 on bad usage, 3 without matplotlib/numpy."""
    if len(sys.argv) != 3:
        sys.stderr.write("usage: %s\n" % usage)
        sys.exit(2)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy  # noqa: F401  (the scripts use it)
    except ImportError as err:
        sys.stderr.write("error: the figures need matplotlib and numpy (%s)\n" % err)
        sys.exit(3)
    with open(sys.argv[1]) as f:
        data = json.load(f)
    return data, sys.argv[2], plt


def save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=100)
