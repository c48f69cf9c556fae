"""Recording stand-ins for the ROS side of MoveGroupCommander (move_group client, joint_states)."""

# A current state of TIAGo: arm folded ("home"), torso 0.15 m, fingers open.
HOME = {"torso_lift_joint": 0.15, "arm_1_joint": 0.2, "arm_2_joint": -1.34, "arm_3_joint": -0.2,
        "arm_4_joint": 1.94, "arm_5_joint": -1.57, "arm_6_joint": 1.37, "arm_7_joint": 0.0,
        "gripper_left_finger_joint": 0.044, "gripper_right_finger_joint": 0.044, "head_1_joint": 0.0,
        "head_2_joint": -0.3}


class FakeState:
    """Stands for CurrentStateMonitor: fixed joint positions."""

    def __init__(self, positions):
        self.values = dict(positions)

    def positions(self, names, timeout=5.0):
        return dict(self.values)

    def robot_state(self, names, timeout=5.0):
        from moveit_msgs.msg import RobotState
        s = RobotState()
        s.joint_state.name = list(names)
        s.joint_state.position = [self.values[n] for n in names]
        return s


class FakeClient:
    """Stands for MoveGroupClient: records what would be sent, answers with preset responses."""

    def __init__(self, ns=""):
        from moveit_msgs.msg import MoveItErrorCodes
        self.sent = []
        self.code = MoveItErrorCodes(val=MoveItErrorCodes.SUCCESS)
        self.ik_response = None
        self.cartesian_response = None
        self.applied = []
        self.scene = None

    def wait_for_servers(self, timeout):
        pass

    def move(self, request, options, wait=True):
        from moveit_msgs.msg import MoveGroupResult
        self.sent.append(("move", request, options, wait))
        result = MoveGroupResult(error_code=self.code, planning_time=0.25)
        result.planned_trajectory.joint_trajectory.joint_names = ["j"]
        return self.code, result

    def execute(self, trajectory, wait=True):
        self.sent.append(("execute", trajectory, wait))
        return self.code

    def stop(self):
        self.sent.append(("stop",))

    def ik(self, ik_request):
        self.sent.append(("ik", ik_request))
        return self.ik_response

    def fk(self, frame_id, links, robot_state):
        self.sent.append(("fk", frame_id, links, robot_state))
        return None

    def cartesian_path(self, request):
        self.sent.append(("cartesian", request))
        return self.cartesian_response

    def apply_planning_scene(self, scene):
        self.applied.append(scene)
        return True

    def get_planning_scene(self, components):
        return self.scene

    def query_planner_interface(self):
        from moveit_msgs.msg import PlannerInterfaceDescription
        return PlannerInterfaceDescription(name="OMPL", planner_ids=["RRTConnect"])
