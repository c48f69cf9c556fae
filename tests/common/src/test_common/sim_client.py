"""Helpers for the sim_node integration tests: waiting on sim-time conditions, teleporting the robot,
commanding joints, reading ground truth. Deadlines are wall time so a slow machine fails loudly, not forever."""
import math
import time

import rospy
from geometry_msgs.msg import Point, Pose, Quaternion
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from tiago_pybullet.msg import ModelStates
from tiago_pybullet.srv import SetModelState

OPEN_FLOOR = (2.0, 0.5, 0.0)   # world pose in the pick room > 1.2 m from anything: the arm moves freely


def wait_for(pred, wall_timeout=30.0, what="condition"):
    deadline = time.monotonic() + wall_timeout
    while time.monotonic() < deadline:
        v = pred()
        if v:
            return v
        time.sleep(0.01)
    raise AssertionError(f"timed out waiting for {what}")


class SimClient:
    def __init__(self):
        rospy.wait_for_message("/clock", Clock, timeout=60.0)
        self.joints = None
        self.models = None
        rospy.Subscriber("/joint_states", JointState, self._on_js, queue_size=1)
        rospy.Subscriber("/sim/model_states", ModelStates, self._on_models, queue_size=1)
        rospy.wait_for_service("/sim/set_model_state", timeout=60.0)
        self._set = rospy.ServiceProxy("/sim/set_model_state", SetModelState)
        self._cmd = {}
        wait_for(lambda: self.joints is not None and self.models is not None, what="joint and model states")

    def _on_js(self, msg):
        self.joints = msg

    def _on_models(self, msg):
        self.models = msg

    def now(self):
        return rospy.Time.now().to_sec()

    def sleep_sim(self, seconds):
        """Wait ``seconds`` of sim time, and until the joint states received are stamped that late too: /clock and
        /joint_states come on separate connections, and the latter's receive thread can lag by more than a short
        sleep on a loaded machine (the last message would then be from before the sleep)."""
        t_end = self.now() + seconds
        wait_for(lambda: self.now() >= t_end, 30.0 + seconds * 5, f"{seconds} s of sim time")
        wait_for(lambda: self.joints.header.stamp.to_sec() >= t_end, 30.0, f"joint states stamped {t_end:.2f} s")

    def q(self):
        js = self.joints
        return dict(zip(js.name, js.position))

    def model(self, name):
        m = self.models
        return m.pose[m.name.index(name)], m.twist[m.name.index(name)]

    def teleport(self, name, x, y, z=0.0, yaw=0.0, wait=True):
        """Set a model's pose via /sim/set_model_state; ``wait`` until model states show it (<= 0.2 s sim)."""
        pose = Pose(Point(x, y, z), Quaternion(0, 0, math.sin(yaw / 2), math.cos(yaw / 2)))
        resp = self._set(model_name=name, pose=pose)
        assert resp.success, resp.status_message
        if not wait:
            return resp
        t = self.now()
        wait_for(lambda: self.models.pose[self.models.name.index(name)].position.x == x or self.now() > t + 0.2,
                 what=f"{name} teleported")
        return resp

    def command(self, controller, targets, duration):
        """Move joints of ``controller`` to ``targets`` (dict) in ``duration`` s via its command topic; wait."""
        if controller not in self._cmd:
            self._cmd[controller] = rospy.Publisher(f"/{controller}/command", JointTrajectory, queue_size=1)
            wait_for(lambda: self._cmd[controller].get_num_connections() > 0, what=f"{controller}/command")
        msg = JointTrajectory(joint_names=list(targets))
        msg.points = [JointTrajectoryPoint(positions=list(targets.values()),
                                           time_from_start=rospy.Duration(duration))]
        self._cmd[controller].publish(msg)
        self.sleep_sim(duration + 1.0)
