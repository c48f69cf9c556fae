"""One line per finished mission phase, for a person watching the run (pure: values in, text out).

Node A publishes each line on ``/mission/progress`` (std_msgs/String) as a phase ends; the mission launcher
(``run_mission``) prints them instead of roslaunch's output. A line says which object of how many, the phase and
whether it went well, and the sim and wall time since the mission started.
"""

TOPIC = "/mission/progress"


def progress_line(ids, object_id, stage, ok, sim, wall, detail=""):
    """``"object 2/3 (ID 1)  navigation S0->T0          ok    sim   35.2 s  wall    8.1 s"``.

    :param ids: the objects in the human node's order (empty before the human node answered).
    :param object_id: the phase's object, 0 or None for the mission's own phases (start-up, the end).
    :param sim, wall: seconds since the mission started.
    """
    if object_id and object_id in ids:
        who = "object %d/%d (ID %d)" % (ids.index(object_id) + 1, len(ids), object_id)
    else:
        who = "mission"
    line = "%-18s %-34s %-4s sim %7.1f s  wall %6.1f s" % (who, stage, "ok" if ok else "FAIL", sim, wall)
    return line + ("  " + detail if detail and not ok else "")
