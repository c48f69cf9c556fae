"""RobotCommander: the robot as a whole (groups, joints, links, current state), as in moveit_commander.

Structure comes from the URDF and SRDF (robot_description), positions from joint_states, link poses from
move_group's ``compute_fk``. ``robot.<group>``, ``robot.<joint>`` and ``robot.<link>`` work as in MoveIt.
"""
from rosgraph.names import ns_join

from moveit_commander.exception import MoveItCommanderException
from moveit_commander.forward_kinematics import link_pose
from moveit_commander.move_group import MoveGroupCommander
from moveit_commander.move_group_client import MoveGroupClient
from moveit_commander.robot_description import load as load_robot_description
from moveit_commander.state_monitor import shared_state_monitor


class RobotCommander(object):
    """Groups, joints and links of the robot in ``robot_description``, served by the move_group in ``ns``."""

    class Joint(object):
        """One joint: name, limits, current value; move() moves it with the smallest group holding it."""

        def __init__(self, robot, name):
            self._robot = robot
            self._name = name

        def name(self):
            return self._name

        def variable_count(self):
            return 1 if self._robot._desc.joints[self._name].movable else 0

        def bounds(self):
            """[lower, upper] position limits (rad or m)."""
            return list(self._robot._desc.bounds(self._name))

        def min_bound(self):
            return self.bounds()[0]

        def max_bound(self):
            return self.bounds()[1]

        def value(self):
            """Current position (rad or m) from joint_states."""
            return self._robot._state.positions([self._name])[self._name]

        def move(self, position, wait=True):
            """Move this joint to ``position`` with the smallest group that holds it; True on success."""
            group = self._robot.get_default_owner_group(self._name)
            if group is None:
                raise MoveItCommanderException("There is no known group containing joint %s. Cannot move."
                                               % self._name)
            gc = self._robot.get_group(group)
            gc.set_joint_value_target(gc.get_current_joint_values())
            gc.set_joint_value_target(self._name, position)
            return gc.go(wait=wait)

    class Link(object):
        """One link: name, current pose."""

        def __init__(self, robot, name):
            self._robot = robot
            self._name = name

        def name(self):
            return self._name

        def pose(self):
            """PoseStamped of the link in the planning frame, at the current joint positions (compute_fk)."""
            r = self._robot
            return link_pose(r._client, r.get_planning_frame(), self._name, r.get_current_state())

    def __init__(self, robot_description="robot_description", ns=""):
        self._robot_description = robot_description
        self._ns = ns
        self._desc = load_robot_description(robot_description)
        self._state = shared_state_monitor(ns_join(ns, "joint_states"))
        self._client = MoveGroupClient(ns)
        self._groups = {}
        self._joint_owner_groups = {}

    def get_planning_frame(self):
        """The frame planning is done in (and the world is kept in)."""
        return self._desc.planning_frame

    def get_root_link(self):
        """The URDF's root link."""
        return self._desc.root_link

    def get_robot_markers(self, *args):
        raise MoveItCommanderException("get_robot_markers() is not supported by this moveit_commander")

    def get_group_names(self):
        """Names of the SRDF's planning groups."""
        return list(self._desc.groups)

    def has_group(self, name):
        return name in self._desc.groups

    def _group_info(self, group):
        if not self.has_group(group):
            raise MoveItCommanderException("There is no group named %s (known: %s)"
                                           % (group, ", ".join(self.get_group_names())))
        return self._desc.groups[group]

    def get_active_joint_names(self, group=None):
        """Movable, non-mimic joints of ``group`` (all groups' when None)."""
        if group is not None:
            return list(self._group_info(group).active_joints)
        return self._desc.active_joint_names()

    def get_joint_names(self, group=None):
        """Joints of ``group`` (every joint of the robot when None), fixed ones included."""
        if group is not None:
            return list(self._group_info(group).joints)
        return self._desc.joint_names()

    def get_link_names(self, group=None):
        """Links of ``group`` (every link of the robot when None)."""
        if group is not None:
            return list(self._group_info(group).links)
        return list(self._desc.links)

    def get_current_state(self):
        """moveit_msgs/RobotState of every movable joint, from joint_states."""
        return self._state.robot_state(self._desc.movable_joint_names())

    def get_current_variable_values(self):
        """{joint: position} of every movable joint."""
        names = self._desc.movable_joint_names()
        values = self._state.positions(names)
        return {n: values[n] for n in names}

    def get_joint(self, name):
        if name not in self._desc.joints:
            raise MoveItCommanderException("There is no joint named %s" % name)
        return self.Joint(self, name)

    def get_link(self, name):
        if name not in self._desc.links:
            raise MoveItCommanderException("There is no link named %s" % name)
        return self.Link(self, name)

    def get_group(self, name):
        """The MoveGroupCommander of group ``name`` (created once, then reused)."""
        if name not in self._groups:
            self._group_info(name)
            self._groups[name] = MoveGroupCommander(name, self._robot_description, self._ns)
        return self._groups[name]

    def get_default_owner_group(self, joint_name):
        """The group with the fewest links among those holding ``joint_name`` (None if no group does)."""
        if joint_name not in self._joint_owner_groups:
            owners = [g for g in self._desc.groups.values() if joint_name in g.joints]
            best = min(owners, key=lambda g: len(g.links)) if owners else None
            self._joint_owner_groups[joint_name] = best.name if best else None
        return self._joint_owner_groups[joint_name]

    def __getattr__(self, name):
        # only reached for names that are not attributes: groups, joints and links by name
        if name.startswith("_"):
            raise AttributeError(name)
        desc = self.__dict__.get("_desc")
        if desc is not None:
            if name in desc.groups:
                return self.get_group(name)
            if name in desc.joints:
                return self.Joint(self, name)
            if name in desc.links:
                return self.Link(self, name)
        raise AttributeError("RobotCommander has no attribute, group, joint or link '%s'" % name)
