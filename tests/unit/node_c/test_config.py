"""config/manipulation.yaml holds what the server needs, with values it can use."""

from moveit_lite.planner import planner_name
from node_c_manipulation.grasp import Offsets
from pick_place_msgs.gripper import MIN_HOLDING_GAP
from test_common.packages import package_yaml

CFG = package_yaml("node_c_manipulation", "config", "manipulation.yaml")


def test_offsets_and_planning():
    Offsets(**CFG["top_offsets"])
    Offsets(**CFG["side_offsets"])
    plan = CFG["planning"]
    assert plan["times"] and all(t > 0 for t in plan["times"]) and plan["times"] == sorted(plan["times"])
    for p in plan["fallback_planners"]:
        assert planner_name(p) is not None, "moveit_lite has no OMPL planner %r" % p
    assert 0 < plan["velocity_scaling"] <= 1.0 and 0 < plan["acceleration_scaling"] <= 1.0
    assert CFG["approach_raises"][0] == 0.0 and CFG["side_place_raises"][0] == 0.0   # nominal first


def test_grasp_check_fits_the_objects():
    g = CFG["grasp_check"]
    narrowest = 0.05                                    # the cube; the hexagon is 0.052 across flats
    assert 0 < MIN_HOLDING_GAP < narrowest - g["max_closing"]
    assert 2 * CFG["gripper_open"] > 0.07               # the triangle's width fits the open gripper


def test_side_retreat_clears_the_hexagon():
    """The fingertips are 0.25 m along the tool, the held axis 0.20 (side_offsets p + q): going up must clear the
    hexagon's top (0.0475 above its origin, the tool 0.01 above its centre) with the fingers' half height."""
    from node_c_manipulation.grasp import Pose, side_retreat_poses
    r = CFG["side_retreat"]
    assert r["up"] > 0.0475 + 0.02
    up, back = side_retreat_poses(Pose((0.45, 0.0, 0.77), (0, 0, 0, 1)), r["up"], r["back"])
    assert up.position == (0.45, 0.0, 0.77 + r["up"])
    assert back.position[0] == 0.45 - r["back"] and back.position[2] == up.position[2]
