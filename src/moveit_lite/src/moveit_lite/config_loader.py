"""moveit_lite's planning config, built from a MoveIt config package (e.g. tiago_moveit_config).

The core (``RobotModel``, ``PlanningPipeline``, the move_group node) reads one dict with the keys
``planning_frame``, ``groups``, ``named_targets``, ``joint_limits``, ``controllers``, ``execution``, ``planning``,
``kinematics``, ``collision``, ``grasping_frame`` and ``gripper_touch_links``. This module builds it from what MoveIt
reads, laid out as MoveIt lays it out:

- ``/robot_description_semantic``: the SRDF text (groups, group states, end effectors, disabled collision pairs);
- ``/robot_description_planning``: ``joint_limits.yaml`` (velocity and acceleration limits, default scaling factors);
- ``/move_group``: ``kinematics.yaml``, ``ompl_planning.yaml``, ``controllers.yaml`` and
  ``trajectory_execution.yaml`` at its top level, ``moveit_lite.yaml`` (settings MoveIt has no key for) under
  ``/move_group/moveit_lite``.

With the URDF (``robot_description``) every joint and link the config names is checked against it, groups given by
chains, links or fixed joints are reduced to their movable joints, and a group gets the end effector link MoveIt's
commander would report (the parent link of an end effector attached to it). Without the URDF only joint lists are
understood and a group's end effector link is that of an end effector naming it as ``parent_group``.

Group joints keep the SRDF's order (the order of named targets and plans). Bad input raises ConfigError (a
ValueError) naming the file or parameter and the entry. ``from_parameter_server`` needs rospy; the rest is plain.
"""
import os

import yaml
from srdfdom.srdf import SRDF

from moveit_lite.errors import ModelError
from moveit_lite.planner import planner_name
from moveit_lite.robot_model import RobotModel

# The files of a MoveIt config directory: what each parameter namespace holds (see the package's move_group.launch).
JOINT_LIMITS_FILE = "joint_limits.yaml"                # -> /robot_description_planning
MOVE_GROUP_FILES = ("kinematics.yaml", "ompl_planning.yaml", "controllers.yaml", "trajectory_execution.yaml")
MOVEIT_LITE_FILE = "moveit_lite.yaml"                  # -> /move_group/moveit_lite
MOVEIT_LITE_NS = "moveit_lite"

PLANNING_KEYS = ("planning_time", "num_planning_attempts", "check_resolution", "try_direct_connection",
                 "via_named_targets", "experience_size", "simplify", "goal_ik_solutions", "trajectory_sample_time")
EXECUTION_KEYS = ("allowed_start_tolerance", "goal_tolerance", "goal_time_tolerance", "settle_velocity",
                  "start_delay")
CONTROLLER_TYPE = "FollowJointTrajectory"
CONTROLLER_ACTION_NS = "follow_joint_trajectory"


class ConfigError(ValueError):
    """The MoveIt config cannot be used: the message names the file or parameter and the entry."""


# ---- entry points
def from_parameter_server(ns="/move_group", robot_description="robot_description"):
    """The config from the parameter server: ``<robot_description>_semantic``, ``<robot_description>_planning``,
    ``ns`` (the move_group node's parameters) and, for the checks, ``<robot_description>`` itself."""
    import rospy

    try:
        srdf_xml = rospy.get_param(robot_description + "_semantic")
    except KeyError:
        raise ConfigError("no %s_semantic (the SRDF) on the parameter server: start move_group with "
                          "tiago_moveit_config's move_group.launch" % robot_description) from None
    return build_config(srdf_xml, rospy.get_param(robot_description + "_planning", {}), rospy.get_param(ns, {}),
                        rospy.get_param(robot_description, None))


def from_config_dir(path, urdf_xml=None):
    """The config from a MoveIt config directory on disk (one ``*.srdf`` and the YAML files the launch file loads),
    without a master. ``urdf_xml``: the URDF text, for the checks and the URDF-derived values (see the module)."""
    if not os.path.isdir(path):
        raise ConfigError("%s is not a directory" % path)
    srdfs = sorted(f for f in os.listdir(path) if f.endswith(".srdf"))
    if len(srdfs) != 1:
        raise ConfigError("%s must hold exactly one .srdf file, found %s" % (path, srdfs or "none"))
    with open(os.path.join(path, srdfs[0])) as f:
        srdf_xml = f.read()
    move_group = {}
    for name in MOVE_GROUP_FILES:
        merge_params(move_group, _load_yaml(os.path.join(path, name)))
    move_group[MOVEIT_LITE_NS] = _load_yaml(os.path.join(path, MOVEIT_LITE_FILE))
    return build_config(srdf_xml, _load_yaml(os.path.join(path, JOINT_LIMITS_FILE)), move_group, urdf_xml)


def package_config_dir(package="tiago_moveit_config"):
    """``config/`` of a MoveIt config package, found with rospkg (on ROS_PACKAGE_PATH, no master needed)."""
    import rospkg

    return os.path.join(rospkg.RosPack().get_path(package), "config")


def merge_params(dst, src):
    """Merge dict ``src`` into ``dst`` as ``rosparam load`` does into one namespace (nested dicts merge)."""
    for key, value in src.items():
        if isinstance(value, dict) and isinstance(dst.get(key), dict):
            merge_params(dst[key], value)
        else:
            dst[key] = value
    return dst


def _load_yaml(path):
    if not os.path.isfile(path):
        raise ConfigError("%s is missing" % path)
    with open(path) as f:
        try:
            data = yaml.safe_load(f)
        except yaml.YAMLError as e:
            raise ConfigError("%s is not valid YAML: %s" % (path, e)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError("%s must hold a mapping, not %s" % (path, type(data).__name__))
    return data


# ---- the config
def build_config(srdf_xml, planning_params, move_group_params, urdf_xml=None):
    """The core's config dict from the SRDF text, the ``robot_description_planning`` dict and the ``/move_group``
    dict (see the module); ``urdf_xml`` (optional) is the URDF text."""
    try:
        srdf = SRDF.from_xml_string(srdf_xml)
    except ValueError as e:
        raise ConfigError(str(e)) from None
    urdf = RobotModel(urdf_xml, {}) if urdf_xml else None
    check = _Names(srdf, urdf)
    lite = move_group_params.get(MOVEIT_LITE_NS) or {}

    groups = {g.name: _group_joints(srdf, g.name, urdf, check) for g in srdf.groups}
    config = {}
    if urdf is not None:
        config["planning_frame"] = urdf.root_link
    config["groups"] = {name: {"joints": joints, "end_effector_link": _end_effector_link(srdf, name, joints, urdf)}
                        for name, joints in groups.items()}
    config["named_targets"] = _named_targets(srdf, groups)
    config["joint_limits"], scaling = _joint_limits(planning_params, check)
    config["controllers"] = _controllers(move_group_params.get("controller_list", []), check)
    config["execution"] = {k: v for k, v in (move_group_params.get("trajectory_execution") or {}).items()
                           if k in EXECUTION_KEYS}
    config["planning"] = _planning(move_group_params, lite.get("planning") or {}, groups, config["named_targets"],
                                   scaling)
    config["kinematics"] = _kinematics(move_group_params, lite.get("kinematics") or {}, groups)
    collision = dict(lite.get("collision") or {})
    pairs = []
    for d in srdf.disable_collisionss:
        check.link(d.link1, "SRDF disable_collisions")
        check.link(d.link2, "SRDF disable_collisions")
        pairs.append([d.link1, d.link2])
    collision["disabled_pairs"] = pairs
    config["collision"] = collision
    if "grasping_frame" in lite:
        config["grasping_frame"] = check.link(lite["grasping_frame"], "moveit_lite/grasping_frame")
    if "gripper_touch_links" in lite:
        config["gripper_touch_links"] = [check.link(n, "moveit_lite/gripper_touch_links")
                                         for n in lite["gripper_touch_links"]]
    return config


class _Names:
    """Checks names against the URDF when there is one (else against the joints the SRDF's groups list)."""

    def __init__(self, srdf, urdf):
        self.urdf = urdf
        if urdf is not None:
            if srdf.name != urdf.name:
                raise ConfigError("SRDF robot name '%s' differs from the URDF's '%s'" % (srdf.name, urdf.name))
            self.joints, self.links = set(urdf.joints), set(urdf.links)
        else:
            self.joints = {j.name for g in srdf.groups for j in g.joints} | {p.name for p in srdf.passive_joints}
            self.links = None
        if srdf.virtual_joints:
            v = srdf.virtual_joints[0]
            raise ConfigError("SRDF virtual_joint '%s' (parent_frame %s): moveit_lite plans in the URDF's root link "
                              "and supports no virtual joint" % (v.name, v.parent_frame))
        for p in srdf.passive_joints:
            self.joint(p.name, "SRDF passive_joint")
        for e in srdf.end_effectors:
            self.link(e.parent_link, "SRDF end_effector '%s' parent_link" % e.name)
        self.passive = {p.name for p in srdf.passive_joints}

    def joint(self, name, where):
        if name not in self.joints:
            known = "URDF" if self.urdf is not None else "SRDF's groups"
            raise ConfigError("%s: '%s' is not a joint of the %s" % (where, name, known))
        return name

    def link(self, name, where):
        if self.links is not None and name not in self.links:
            raise ConfigError("%s: '%s' is not a link of the URDF" % (where, name))
        return name


def _group_joints(srdf, name, urdf, check, seen=()):
    """Movable joints of group ``name`` in SRDF order: its joints, then chains, links and subgroups."""
    if name in seen:
        raise ConfigError("SRDF group '%s' contains itself through its subgroups" % name)
    group = next(g for g in srdf.groups if g.name == name)
    where = "SRDF group '%s'" % name
    out = [check.joint(j.name, where) for j in group.joints]
    if (group.chains or group.links) and urdf is None:
        raise ConfigError("%s is given by chains or links: building it needs the URDF" % where)
    for chain in group.chains:
        check.link(chain.base_link, where + " chain base_link")
        check.link(chain.tip_link, where + " chain tip_link")
        try:
            out += [j.name for j in urdf.chain(chain.tip_link, chain.base_link)]
        except ModelError:
            raise ConfigError("%s: link '%s' is not below '%s' in the URDF"
                              % (where, chain.tip_link, chain.base_link)) from None
    for link in group.links:
        check.link(link.name, where)
        if link.name in urdf.parent_joint:
            out.append(urdf.parent_joint[link.name].name)
    for sub in group.subgroups:
        out += _group_joints(srdf, sub.name, urdf, check, seen + (name,))
    unique = []
    for j in out:
        if j in unique or j in check.passive or (urdf is not None and not urdf.joints[j].movable):
            continue
        unique.append(j)
    return unique


def _group_links(urdf, joints):
    """Links a group of ``joints`` moves, as MoveIt counts them: the joints' child links and the links fixed to
    them."""
    links = {urdf.joints[j].child for j in joints}
    frontier = list(links)
    while frontier:
        link = frontier.pop()
        for j in urdf.joints.values():
            if j.parent == link and j.type == "fixed" and j.child not in links:
                links.add(j.child)
                frontier.append(j.child)
    return links


def _end_effector_link(srdf, group, joints, urdf):
    """The parent link of the end effector attached to ``group`` ('' when none): one naming the group as
    parent_group, else (with the URDF) one whose parent link the group moves, else the tip of the group's chain."""
    for e in srdf.end_effectors:
        if e.parent_group == group:
            return e.parent_link
    g = next(g for g in srdf.groups if g.name == group)
    if urdf is not None and joints:
        moved = _group_links(urdf, joints)
        for e in srdf.end_effectors:
            if e.group != group and e.parent_link in moved:
                return e.parent_link
    if g.chains:
        return g.chains[-1].tip_link
    return ""


def _named_targets(srdf, groups):
    """{group: {state: values in the group's joint order}} from the SRDF's group states."""
    out = {}
    for state in srdf.group_states:
        joints = groups[state.group]
        where = "SRDF group_state '%s' of group '%s'" % (state.name, state.group)
        values = {}
        for jv in state.joints:
            if jv.name not in joints:
                raise ConfigError("%s: joint '%s' is not in the group (%s)" % (where, jv.name, ", ".join(joints)))
            if len(jv.value) != 1:
                raise ConfigError("%s: joint '%s' has %d values, moveit_lite's joints have one"
                                  % (where, jv.name, len(jv.value)))
            values[jv.name] = jv.value[0]
        missing = [j for j in joints if j not in values]
        if missing:
            raise ConfigError("%s gives no value for %s" % (where, ", ".join(missing)))
        out.setdefault(state.group, {})[state.name] = [values[j] for j in joints]
    return out


def _positive(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value <= 0:
        raise ConfigError("%s must be a positive number, not %r" % (where, value))
    return float(value)


def _joint_limits(params, check):
    """({joint: {max_velocity, max_acceleration}}, {scaling defaults}) from robot_description_planning."""
    limits = {}
    where = "robot_description_planning (joint_limits.yaml)"
    for joint, spec in (params.get("joint_limits") or {}).items():
        check.joint(joint, where + " joint_limits")
        at = "%s joint_limits/%s" % (where, joint)
        if not isinstance(spec, dict):
            raise ConfigError("%s must be a mapping" % at)
        if spec.get("has_position_limits"):
            raise ConfigError("%s: has_position_limits is not supported (moveit_lite takes positions from the URDF)"
                              % at)
        out = {}
        if spec.get("has_velocity_limits"):
            out["max_velocity"] = _positive(spec.get("max_velocity"), at + "/max_velocity")
        if spec.get("has_acceleration_limits"):
            out["max_acceleration"] = _positive(spec.get("max_acceleration"), at + "/max_acceleration")
        limits[joint] = out
    scaling = {}
    for key, target in (("default_velocity_scaling_factor", "max_velocity_scaling_factor"),
                        ("default_acceleration_scaling_factor", "max_acceleration_scaling_factor")):
        if key in params:
            value = _positive(params[key], "%s %s" % (where, key))
            if value > 1.0:
                raise ConfigError("%s %s must be in (0, 1], not %r" % (where, key, value))
            scaling[target] = value
    return limits, scaling


def _controllers(controller_list, check):
    """{controller: joints} from /move_group/controller_list (moveit_simple_controller_manager's layout)."""
    out, owner = {}, {}
    for i, c in enumerate(controller_list or []):
        where = "/move_group/controller_list[%d]" % i
        if not isinstance(c, dict) or not c.get("name") or not c.get("joints"):
            raise ConfigError("%s needs a name and joints" % where)
        where += " (%s)" % c["name"]
        if c.get("type", CONTROLLER_TYPE) != CONTROLLER_TYPE:
            raise ConfigError("%s: type %s; moveit_lite drives only %s" % (where, c["type"], CONTROLLER_TYPE))
        if c.get("action_ns", CONTROLLER_ACTION_NS) != CONTROLLER_ACTION_NS:
            raise ConfigError("%s: action_ns %s; moveit_lite sends to /<name>/%s"
                              % (where, c["action_ns"], CONTROLLER_ACTION_NS))
        for j in c["joints"]:
            check.joint(j, where)
            if j in owner:
                raise ConfigError("%s: joint '%s' is also driven by %s" % (where, j, owner[j]))
            owner[j] = c["name"]
        out[c["name"]] = list(c["joints"])
    return out


def _group_params(move_group, groups, key):
    """{group: /move_group/<group>} for the groups that set ``key``; a mapping that sets it under another name is an
    unknown group."""
    out = {}
    for name, value in move_group.items():
        if isinstance(value, dict) and key in value:
            if name not in groups:
                raise ConfigError("/move_group/%s/%s: '%s' is not a group of the SRDF (groups: %s)"
                                  % (name, key, name, ", ".join(groups)))
            out[name] = value
    return out


def _one_value(values, what):
    distinct = sorted(set(values.values()), key=str)
    if len(distinct) > 1:
        raise ConfigError("%s differs between groups (%s); moveit_lite uses one for all"
                          % (what, ", ".join("%s: %s" % kv for kv in sorted(values.items()))))
    return distinct[0] if distinct else None


def _planning(move_group, lite, groups, named_targets, scaling):
    """The ``planning`` dict: defaults from ompl_planning.yaml, joint_limits.yaml and moveit_lite's settings."""
    if "rrt_range" in lite:
        raise ConfigError("/move_group/moveit_lite/planning/rrt_range: set the range of the default planner "
                          "configuration in ompl_planning.yaml instead")
    out = {k: v for k, v in lite.items() if k in PLANNING_KEYS}
    out.update(scaling)
    known_states = {s for targets in named_targets.values() for s in targets}
    for name in out.get("via_named_targets", []):
        if name not in known_states:
            raise ConfigError("/move_group/moveit_lite/planning/via_named_targets: '%s' is not a group_state of the "
                              "SRDF (%s)" % (name, ", ".join(sorted(known_states))))
    configs = {}
    for name, spec in (move_group.get("planner_configs") or {}).items():
        where = "/move_group/planner_configs/%s" % name
        if not isinstance(spec, dict):
            raise ConfigError("%s must be a mapping with a type" % where)
        cls = planner_name(spec.get("type"))
        if cls is None:
            raise ConfigError("%s: type %r is not a planner moveit_lite runs" % (where, spec.get("type")))
        if planner_name(name) not in (None, cls):
            raise ConfigError("%s: type %s, but moveit_lite runs %s for that name" % (where, spec["type"],
                                                                                      planner_name(name)))
        configs[name] = cls
    per_group = _group_params(move_group, groups, "default_planner_config")
    for group, spec in per_group.items():
        for name in [spec["default_planner_config"]] + list(spec.get("planner_configs", [])):
            if name not in configs:
                raise ConfigError("/move_group/%s: planner config '%s' is not in /move_group/planner_configs (%s)"
                                  % (group, name, ", ".join(configs)))
    default = _one_value({g: s["default_planner_config"] for g, s in per_group.items()}, "default_planner_config")
    if default is not None:
        # the MoveIt name where planner_name() reads it as the same planner, else the OMPL class
        out["default_planner_id"] = default if planner_name(default) == configs[default] else configs[default]
        spec = move_group["planner_configs"][default]
        if "range" in spec:
            out["rrt_range"] = float(spec["range"])
    out["planner_configs"] = configs
    return out


def _kinematics(move_group, lite, groups):
    """The ``kinematics`` dict: one timeout from kinematics.yaml, the tolerances from moveit_lite's settings."""
    out = {k: float(lite[k]) for k in ("position_tolerance", "orientation_tolerance") if k in lite}
    per_group = _group_params(move_group, groups, "kinematics_solver")
    timeout = _one_value({g: float(s["kinematics_solver_timeout"]) for g, s in per_group.items()
                          if "kinematics_solver_timeout" in s}, "kinematics_solver_timeout")
    if timeout is not None:
        out["timeout"] = _positive(timeout, "kinematics_solver_timeout")
    return out
