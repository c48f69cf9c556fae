"""The gripper's fingers as the robot senses them: /joint_states -> :func:`pick_place_msgs.gripper.finger_gap`."""
import rospy
from pick_place_msgs import gripper
from sensor_msgs.msg import JointState

from node_a_mission.errors import MissionError


class Fingers:
    def gap(self):
        """The finger gap (m) from one /joint_states message; MissionError when there is none in 5 s."""
        try:
            msg = rospy.wait_for_message("/joint_states", JointState, timeout=5.0)
            return gripper.finger_gap(msg.name, msg.position)
        except (rospy.ROSException, ValueError) as err:
            raise MissionError("cannot read the gripper's fingers: %s" % err)
