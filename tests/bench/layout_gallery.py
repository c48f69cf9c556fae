#!/usr/bin/env python3
"""Draws drawn table layouts (``layout:=random``) next to the course's, one panel per seed, to a PNG.

    python tests/bench/layout_gallery.py --seeds 6 --out docs/images/random_layouts.png

Each panel: the pick table's top, every body's footprint in its colour (objects labelled with their tag ID,
obstacles gold), the 0.25 m edge band the objects' centres lie in, and the smallest gap between two bodies.
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from shapely.geometry import Point  # noqa: E402

from tiago_sim.layout import EDGE_BAND, footprint, load_layout, min_gap, table_top  # noqa: E402
from tiago_sim.paths import WORLD_PATH  # noqa: E402


def draw(ax, world, title):
    top = table_top(world)
    ax.fill(*top.exterior.xy, color="#c8b08a")
    ax.plot(*top.buffer(-EDGE_BAND).exterior.xy, color="#8a7350", lw=0.8, ls="--")
    for o in world.objects:
        ax.fill(*footprint(o).exterior.xy, color=o.rgba[:3], ec="black", lw=0.5)
        if o.role == "object":
            ax.annotate(str(o.tag.id), (o.x, o.y), ha="center", va="center", color="white", fontsize=8)
    ax.set_title("%s\nmin gap %.0f mm" % (title, min_gap(world) * 1000), fontsize=9)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=6, help="random layouts drawn (seeds 1..N)")
    ap.add_argument("--out", default="random_layouts.png")
    args = ap.parse_args()
    panels = [(load_layout(WORLD_PATH, 0), "course layout")]
    panels += [(load_layout(WORLD_PATH, s, "random"), "layout:=random seed:=%d" % s) for s in range(1, args.seeds + 1)]
    fig, axes = plt.subplots(1, len(panels), figsize=(2.3 * len(panels), 2.8))
    for ax, (world, title) in zip(axes, panels):
        draw(ax, world, title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print("wrote %s (%d layouts)" % (args.out, len(panels)))


if __name__ == "__main__":
    main()
