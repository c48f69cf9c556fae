"""The end-of-mission summary table for the log (pure: the report dict in, text out).

One row per object in the human node's order: outcome, the cylinder chosen (sector index, -1 = none), the sim
and wall seconds spent in each phase kind, and the object's total; a last row for the whole mission (set-up
phases, object 0, included). Times in seconds.
"""
from node_a_mission.report import PHASE_KINDS

SHORT = {"navigation": "nav", "detection": "detect", "manipulation": "manip", "perception": "percep",
         "other": "other"}


def _cell(sim, wall):
    return "%.1f/%.1f" % (sim, wall)


def summary_table(report):
    """The table as lines joined by newlines; each time cell is ``sim/wall`` seconds."""
    phases = report.get("phases", [])
    header = ["object", "outcome", "cyl"] + [SHORT[k] for k in PHASE_KINDS] + ["total"]
    rows = []
    outcomes = {int(o["object_id"]): o for o in report.get("objects", [])}
    for oid in [int(i) for i in report.get("ids", [])]:
        o = outcomes.get(oid, {})
        mine = [p for p in phases if int(p["object_id"]) == oid]
        outcome = "placed" if o.get("placed") else ("picked, not placed" if o.get("picked_at") else "not placed")
        cells = []
        for k in PHASE_KINDS:
            ks = [p for p in mine if p["kind"] == k]
            cells.append(_cell(sum(p["sim_duration"] for p in ks), sum(p["wall_duration"] for p in ks)))
        cells.append(_cell(sum(p["sim_duration"] for p in mine), sum(p["wall_duration"] for p in mine)))
        rows.append(["ID %d" % oid, outcome, str(o.get("cylinder_index", -1))] + cells)
    t = report.get("totals", {})
    rows.append(["mission", "SUCCESS" if report.get("success") else "FAILED", ""]
                + [_cell(t.get(k, {}).get("sim", 0.0), t.get(k, {}).get("wall", 0.0)) for k in PHASE_KINDS]
                + [_cell(t.get("mission", {}).get("sim", 0.0), t.get("mission", {}).get("wall", 0.0))])
    widths = [max(len(r[i]) for r in [header] + rows) for i in range(len(header))]

    def fmt(row):
        return "  ".join(c.ljust(w) if i < 2 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths)))
    lines = ["times: sim/wall s", fmt(header), fmt(["-" * w for w in widths])] + [fmt(r) for r in rows]
    if not report.get("success") and report.get("reason"):
        lines.append("reason: %s" % report["reason"])
    return "\n".join(lines)
