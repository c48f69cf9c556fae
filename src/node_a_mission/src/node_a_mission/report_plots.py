"""The mission report's pictures, pure functions of the report dict (``MissionReport.to_dict``) and the world.

* :func:`draw_topdown`: the course in map (walls, pick table, cylinders, cones), each pickable object's start
  position (the report's ``start_positions_map``, recorded by mission_report_truth)
  and end position (``final_positions_map``), the robot's path coloured by the phase kind it was driven in, a
  legend, and the outcome and mission times in the title.
* :func:`draw_timeline`: one row per object, a bar per phase over sim time (s from the first phase's start),
  coloured by phase kind, with the total sim and wall time in the title.

Positions in map (m) = world + ``map_offset``; times in seconds.
"""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Polygon  # noqa: E402


# Phase kind -> colour (also used by the tests to find the bars and path segments in the PNG).
KIND_COLOURS = {"navigation": "#1f77b4", "detection": "#d62728", "manipulation": "#2ca02c",
                "perception": "#9467bd", "other": "#7f7f7f"}
UNTIMED_COLOUR = "#ff7f0e"   # path points recorded without a time (older reports) or outside every phase


def title(report):
    """Two lines: IDs, mode, seed and outcome; mission sim and wall time (s)."""
    t = report.get("totals", {}).get("mission", {"sim": 0.0, "wall": 0.0})
    state = "all placed" if report.get("success") else "FAILED: %s" % (report.get("reason") or "unknown")
    return "mission %s (%s, seed %d): %s\nsim %.1f s, wall %.1f s" % (
        report.get("ids"), report.get("place_mode"), int(report.get("seed", 0)), state, t["sim"], t["wall"])


def start_positions(report):
    """{object name: [x, y]} in map where the objects started, as mission_report_truth recorded them from ground
    truth (none before it annotated the report)."""
    return {k: list(v) for k, v in (report.get("start_positions_map") or {}).items()}


def phase_kind_at(phases, t):
    """The kind of the phase whose sim interval [start, end) contains ``t`` (s), or None.

    Phases follow one another, so a time on a boundary belongs to the phase that starts there; the mission's
    very last instant belongs to the last phase (closed at its end).
    """
    for ph in phases:
        if ph["sim_start"] <= t < ph["sim_end"]:
            return ph["kind"]
    if phases and phases[-1]["sim_start"] <= t <= phases[-1]["sim_end"]:
        return phases[-1]["kind"]
    return None


def path_segments(report):
    """[(kind or None, [(x, y), ...])]: the path cut into runs of one phase kind (points are [x, y(, sim t)])."""
    runs = []
    phases = report.get("phases", [])
    prev = None
    for p in report.get("path", []):
        kind = phase_kind_at(phases, p[2]) if len(p) > 2 else None
        if runs and runs[-1][0] == kind:
            runs[-1][1].append((p[0], p[1]))
        else:
            runs.append((kind, ([prev] if prev else []) + [(p[0], p[1])]))
        prev = (p[0], p[1])
    return runs


def _rect(cx, cy, length, width, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2),
                           (-length / 2, width / 2))]


def _draw_world(ax, world):
    ox, oy = world.get("map_offset", [0.0, 0.0])
    walls = world.get("walls", {})
    for w in walls.get("segments", []):
        ax.add_patch(Polygon(_rect(w["x"] + ox, w["y"] + oy, w["length"], walls.get("thickness", 0.15), w["yaw"]),
                             closed=True, color="0.3"))
    for m in world.get("static_models", []):
        px, py = m["pose"]["x"] + ox, m["pose"]["y"] + oy
        colour = m.get("rgba", [0.5, 0.5, 0.5, 1.0])[:3]
        for part in m.get("parts", []):
            shape = part["shape"]
            if shape["type"] == "cylinder":
                ax.add_patch(Circle((px, py), shape["radius"], color=colour, alpha=0.8))
            elif shape["type"] == "box" and part.get("name") in ("top", "body"):
                ax.add_patch(Polygon(_rect(px, py, shape["size"][0], shape["size"][1], m["pose"].get("yaw", 0.0)),
                                     closed=True, color=colour, alpha=0.6))


def _object_colours(world):
    return {o["name"]: o.get("rgba", [0, 0, 0, 1])[:3] for o in (world or {}).get("objects", [])}


def draw_topdown(png_path, report, world):
    """Write the top-down picture (10 x 6 in at 100 dpi) of ``report`` over ``world`` (or None) to ``png_path``."""
    fig, ax = plt.subplots(figsize=(10, 6), dpi=100)
    if world:
        _draw_world(ax, world)
    handles = []
    kinds_seen = []
    for kind, pts in path_segments(report):
        xs, ys = zip(*pts)
        ax.plot(xs, ys, "-", color=KIND_COLOURS.get(kind, UNTIMED_COLOUR), lw=2.0)
        if kind not in kinds_seen:
            kinds_seen.append(kind)
    for kind in kinds_seen:
        handles.append(Line2D([], [], color=KIND_COLOURS.get(kind, UNTIMED_COLOUR), lw=2.0,
                              label="path: %s" % (kind or "untimed")))
    if report.get("path"):
        x0, y0 = report["path"][0][:2]
        ax.plot(x0, y0, "o", color="k", ms=6)
        handles.append(Line2D([], [], marker="o", color="k", ls="", label="robot start"))
    colours = _object_colours(world)
    starts = start_positions(report)
    for name, (x, y) in sorted(starts.items()):
        ax.plot(x, y, "o", mfc="none", mec=colours.get(name, "k"), mew=1.5, ms=8)
    finals = report.get("final_positions_map", {})
    for name, (x, y) in sorted(finals.items()):
        ax.plot(x, y, "*", color=colours.get(name, "k"), mec="k", ms=12)
        ax.annotate(name, (x, y), textcoords="offset points", xytext=(5, 5), fontsize=7)
        if name in starts:
            ax.annotate("", (x, y), xytext=starts[name], arrowprops=dict(arrowstyle="->", color="0.5", lw=0.8))
    if starts:
        handles.append(Line2D([], [], marker="o", mfc="none", mec="k", ls="", label="object start"))
    if finals:
        handles.append(Line2D([], [], marker="*", color="k", ls="", ms=10, label="object end"))
    ax.set_aspect("equal")
    ax.set_xlabel("map x (m)")
    ax.set_ylabel("map y (m)")
    ax.set_title(title(report), fontsize=9)
    ax.autoscale_view()
    if handles:
        ax.legend(handles=handles, loc="lower left", fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path)
    plt.close(fig)


def draw_timeline(png_path, report):
    """Write the timeline (10 x 4 in at 100 dpi): phases per object over sim time, coloured by kind."""
    phases = report.get("phases", [])
    t0 = min((p["sim_start"] for p in phases), default=0.0)
    rows = [0] + [int(i) for i in report.get("ids", [])]
    rows += sorted(set(int(p["object_id"]) for p in phases) - set(rows))
    fig, ax = plt.subplots(figsize=(10, 4), dpi=100)
    for p in phases:
        y = rows.index(int(p["object_id"]))
        ax.barh(y, max(p["sim_end"] - p["sim_start"], 1e-3), left=p["sim_start"] - t0, height=0.6,
                color=KIND_COLOURS.get(p["kind"], UNTIMED_COLOUR), edgecolor="white" if p["ok"] else "black",
                linewidth=0.5 if p["ok"] else 1.5)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(["setup" if r == 0 else "ID %d" % r for r in rows])
    ax.invert_yaxis()
    ax.set_xlabel("sim time since the first phase (s)")
    kinds = [k for k in KIND_COLOURS if any(p["kind"] == k for p in phases)]
    handles = [Patch(color=KIND_COLOURS[k], label=k) for k in kinds]
    if any(not p["ok"] for p in phases):
        handles.append(Patch(facecolor="white", edgecolor="black", label="failed phase (outlined)"))
    if handles:
        ax.legend(handles=handles, loc="upper right", fontsize=7)
    ax.set_title(title(report), fontsize=9)
    fig.tight_layout()
    fig.savefig(png_path)
    plt.close(fig)
