"""RobotCommander: the robot-level part of moveit_commander (groups, joints, links, current state)."""
from moveit_lite import conversions as cv
from moveit_lite.commander import JointStateListener, MoveGroupCommander, load_model
from moveit_lite.msg import RobotState


class RobotCommander:
    def __init__(self, robot_description="robot_description", ns=""):
        self._model, _ = load_model(robot_description)
        self._robot_description = robot_description
        self._ns = ns
        self._groups = {}

    def get_planning_frame(self):
        return self._model.planning_frame

    def get_root_link(self):
        return self._model.root_link

    def get_group_names(self):
        return sorted(self._model.groups)

    def get_group(self, name):
        """MoveGroupCommander of group ``name`` (created once)."""
        if name not in self._groups:
            self._groups[name] = MoveGroupCommander(name, self._robot_description, self._ns)
        return self._groups[name]

    def get_joint_names(self, group=None):
        return list(self._model.group(group).joints) if group else self._model.movable_joint_names()

    def get_link_names(self, group=None):
        if group:
            g = self._model.group(group)
            return sorted({link for j in g.joints for link in self._model.descendants(j)})
        return list(self._model.links)

    def get_current_state(self):
        names = self._model.movable_joint_names()
        values = JointStateListener.get().current(names)
        return RobotState(joint_state=cv.dict_to_joint_state({n: values[n] for n in names}))

    def get_current_variable_values(self):
        names = self._model.movable_joint_names()
        values = JointStateListener.get().current(names)
        return {n: values[n] for n in names}

    def __getattr__(self, name):
        # moveit_commander lets robot.arm stand for robot.get_group("arm")
        if name.startswith("_"):
            raise AttributeError(name)
        if name in self._model.groups:
            return self.get_group(name)
        raise AttributeError("RobotCommander has no attribute or group '%s'" % name)
