"""A scripted stand-in for Node C's ArmAdapter (no ROS master): every call is logged with the stage it was made
in, motions succeed unless the script fails them, and the fingers close on an object of a given width."""
import rospy
from geometry_msgs.msg import PoseStamped
from moveit_msgs.msg import RobotTrajectory
from trajectory_msgs.msg import JointTrajectoryPoint

from node_c_manipulation.object_estimate import estimate_object
from node_c_manipulation.outcomes import Preempted
from node_c_manipulation.progress import Progress
from node_c_manipulation.routine_context import RoutineContext
from node_c_manipulation.settings import ManipulationSettings
from ros_support.settings import parse_settings
from test_common.packages import package_yaml


JOINTS = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]
SETTINGS = parse_settings(ManipulationSettings, package_yaml("node_c_manipulation", "config", "manipulation.yaml"))
TABLE_Z = SETTINGS.table.surface_z
OPS = ("plan", "execute", "cartesian", "ik", "fingers", "attach", "detach")


def trajectory(start, end):
    traj = RobotTrajectory()
    traj.joint_trajectory.joint_names = list(JOINTS)
    traj.joint_trajectory.points = [
        JointTrajectoryPoint(positions=list(start), velocities=[0.0] * len(JOINTS), time_from_start=rospy.Duration(0)),
        JointTrajectoryPoint(positions=list(end), velocities=[0.0] * len(JOINTS), time_from_start=rospy.Duration(1))]
    return traj


class FakeScene:
    frame = "base_footprint"

    def __init__(self):
        self.world = set()

    def add(self, obj):
        self.world.add(obj.name)

    def remove(self, name):
        self.world.discard(name)

    def clear_world(self):
        self.world.clear()


class FakeArm:
    """The ArmAdapter's methods, scripted.

    :param fail: stages in which every operation fails, or (stage, op) pairs (op one of OPS) that fail; (stage,
        "timeout") makes its failed plans TIMED_OUT, (stage, "collision") every plan GOAL_IN_COLLISION.
    :param raise_in: {(stage, op): exception} raised by that operation (an unexpected error).
    :param object_width: m, the finger gap when closed on the object (0: the object is missed).
    :param slip_in: the stage in which a held object slips out (the fingers then close to 3 mm).
    :param unreachable: tool poses no plan reaches.
    """
    default_planner = "RRTConnect"

    def __init__(self, progress, fail=(), raise_in=None, object_width=0.05, slip_in=None, unreachable=()):
        self.progress = progress
        self.fail = set(fail)
        self.raise_in = dict(raise_in or {})
        self.object_width = object_width
        self.slip_in = slip_in
        self.slipped = False
        self.unreachable = list(unreachable)
        self.calls = []
        self.q = [0.15] + [0.0] * 7
        self.gap = 0.0
        self.speeds = {j: 1.0 for j in JOINTS}
        self.scene = FakeScene()
        self.attached = None

    def _call(self, op, detail=None):
        """Log the call; True when the script fails it."""
        stage = self.progress.stage_name
        self.calls.append((stage, op, detail))
        if (stage, op) in self.raise_in:
            raise self.raise_in[(stage, op)]
        return stage in self.fail or (stage, op) in self.fail

    def stages_of(self, op):
        return [stage for stage, o, _ in self.calls if o == op]

    def plan(self, target, planner, seconds):
        if (self.progress.stage_name, "collision") in self.fail:     # the stage's target state is in collision
            self._call("plan", target)
            return None, "GOAL_IN_COLLISION"
        if self._call("plan", target) or getattr(target, "pose", None) in self.unreachable:
            return None, "TIMED_OUT" if (self.progress.stage_name, "timeout") in self.fail else "NO_IK_SOLUTION"
        return trajectory(self.q, [v + 0.1 for v in self.q]), None

    def restore_planner(self):
        pass

    def set_velocity_scaling(self, factor):
        pass

    def cartesian_path(self, poses, start=None):
        if self._call("cartesian", start is not None):
            return trajectory(self.q, self.q), 0.0
        return trajectory(self.q, [v + 0.1 for v in self.q]), 1.0

    def ik(self, pose, seed=None):
        return None if self._call("ik", seed) else list(self.q)

    def active_joints(self):
        return list(JOINTS)

    def current_joints(self, names=None):
        return list(self.q)

    def run_trajectory(self, traj, stop_requested):
        if self.attached is not None and self.progress.stage_name == self.slip_in:
            self.slipped = True
        if self._call("execute"):
            return "CONTROL_FAILED"
        self.q = list(traj.joint_trajectory.points[-1].positions)
        return None

    def move_fingers(self, opening, stop_requested):
        if self._call("fingers", opening):
            raise TimeoutError("the gripper controller did not finish within 11 s")
        if stop_requested():
            raise Preempted()
        self.gap = self.object_width if opening < SETTINGS.gripper_open / 2 and self.object_width else 2 * opening
        if opening >= SETTINGS.gripper_open / 2:
            self.slipped = False

    def finger_gap(self):
        return 0.003 if self.slipped else self.gap

    def link_attacher(self, attach, tag_id):
        op = "attach" if attach else "detach"
        if self._call(op, tag_id):
            raise RuntimeError("/link_attacher_node/%s refused the object" % op)
        self.attached = tag_id if attach else None

    def attach_box(self, obj, size):
        self._call("attach_box", obj.name)

    def forget_object(self, tag_id):
        self._call("forget", tag_id)


class Recorder:
    """The goal's feedback and cancel: ``cancel_on`` a feedback text (or stage name) cancels the goal then."""

    def __init__(self, cancel_on=None):
        self.feedback = []
        self.cancel_on = cancel_on
        self.cancelled = False
        self.clock = 0.0

    def publish(self, stage):
        self.feedback.append(stage)
        if self.cancel_on in (stage, stage.split(":")[0]):
            self.cancelled = True

    def now(self):
        self.clock += 1.0
        return self.clock

    def stages(self):
        """The feedback's stage names, repeats in a row merged."""
        out = []
        for stage in self.feedback:
            name = stage.split(":")[0]
            if not out or out[-1] != name:
                out.append(name)
        return out


def setup(cancel_on=None, **script):
    """(context, fake arm, recorder) for one goal."""
    rec = Recorder(cancel_on)
    progress = Progress(rec.publish, lambda: rec.cancelled, rec.now)
    progress.start()
    arm = FakeArm(progress, **script)
    return RoutineContext.over(arm, progress, SETTINGS), arm, rec


def tag_pose(x, y, z):
    ps = PoseStamped()
    ps.header.frame_id = "base_footprint"
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    ps.pose.orientation.w = 1.0
    return ps


def estimate(tag_id, height):
    """The estimate of a standing object of ``tag_id`` whose top tag is ``height`` above the table, 0.65 m ahead."""
    return estimate_object(tag_id, 0.026, tag_pose(0.65, 0.0, TABLE_Z + height), None, SETTINGS)
