"""`Grasping`: the link attacher's attach and detach of an object to a robot link, the grasp slip fault that
releases an attachment later, and what the fingers hold.

A slipped object is let go by the gripper: its collisions with the gripper's links are off for SLIP_CLEAR s at
least, and until it is SLIP_SEPARATION clear of them (the fingers close through an object that is still between
them, as a slipping object slides out of a real hand). Times are sim seconds.
"""
from __future__ import annotations

import pybullet as pb

from .attachments import Attachments
from .faults import SLIP_CLEAR, SLIP_SEPARATION, GraspSlip
from .robot import ROBOT_MODEL, Robot
from .world_builder import wake
from .world_model import World

GRASP_LINKS = ("gripper_link", "gripper_left_finger_link", "gripper_right_finger_link")


class Grasping:
    """Attachments between the robot and the objects as the link attacher service makes them.

    :param object_ids: the body ids of the objects (what can be attached and held)
    """

    def __init__(self, cid: int, robot: Robot, bodies, world: World, attachments: Attachments, grasp_slip: GraspSlip,
                 object_ids: set):
        self.cid, self.robot, self.bodies, self.world = cid, robot, bodies, world
        self.attachments, self.grasp_slip, self._object_ids = attachments, grasp_slip, object_ids
        # body links of the gripper: their contacts with objects are grasps, not collisions
        self.grasp_links = {robot.link_index[robot.body_link_of[n]] for n in GRASP_LINKS}
        self._slips: dict = {}       # object -> sim time at which its attachment releases (grasp slip)
        self._clearing: dict = {}    # object -> sim time until which the gripper does not collide with it
        self._fault_events: list = []
        self._slipped: set = set()   # objects whose attachment slipped and was not detached since

    def attach(self, model_1: str, link_1: str, model_2: str, link_2: str, now: float) -> tuple[bool, str]:
        """Fix ``model_2``/``link_2`` to ``model_1``/``link_1`` (either order of robot and object) at sim time
        ``now``; (ok, reason)."""
        if model_2 == ROBOT_MODEL and model_1 != ROBOT_MODEL:
            model_1, link_1, model_2, link_2 = model_2, link_2, model_1, link_1
        problem = self._check_pair(model_1, link_1, model_2, link_2)
        if problem:
            return False, problem
        if model_2 in self.attachments.attached():
            return False, f"{model_2} is already attached"
        wake(self.bodies.ids[model_2], self.cid)
        self._slipped.discard(model_2)
        self.attachments.attach(self.robot.body, self.robot.link_index[self.robot.body_link_of[link_1]], model_2,
                                self.bodies.ids[model_2])
        reason = f"attached {model_2}/{link_2} to {model_1}/{link_1}"
        delay = self.grasp_slip.release_delay(model_2)
        if delay is not None:
            self._slips[model_2] = now + delay
            reason += f" (grasp slip fault: it will release at t={now + delay:.2f} s)"
        return True, reason

    def detach(self, model_1: str, link_1: str, model_2: str, link_2: str) -> tuple[bool, str]:
        """Remove the attachment made by :meth:`attach` with the same names; (ok, reason)."""
        if model_2 == ROBOT_MODEL and model_1 != ROBOT_MODEL:
            model_1, link_1, model_2, link_2 = model_2, link_2, model_1, link_1
        problem = self._check_pair(model_1, link_1, model_2, link_2)
        if problem:
            return False, problem
        if model_2 in self._slipped:
            self._slipped.discard(model_2)
            return True, f"detached {model_2} (it had already slipped: grasp slip fault)"
        if model_2 not in self.attachments.attached():
            return False, f"{model_2} is not attached"
        self._slips.pop(model_2, None)
        self.attachments.detach(model_2)
        wake(self.bodies.ids[model_2], self.cid)
        return True, f"detached {model_2}"

    def update(self, now: float) -> None:
        """Apply the grasp slips due at sim time ``now`` (after each physics step)."""
        if self._slips or self._clearing:
            self._apply_slips(now)

    def pop_fault_events(self) -> list:
        """Descriptions (str) of the injected fault events since the last call, for the log only."""
        events, self._fault_events = self._fault_events, []
        return events

    def finger_contacts(self) -> set:
        """Names of the objects touched by both gripper fingers (what a closing gripper holds)."""
        touched = []
        for finger in ("gripper_left_finger_link", "gripper_right_finger_link"):
            pts = pb.getContactPoints(bodyA=self.robot.body, linkIndexA=self.robot.link_index[finger],
                                      physicsClientId=self.cid)
            touched.append({p[2] for p in pts} & self._object_ids)
        return {self.bodies.name_of(b) for b in touched[0] & touched[1]}

    def reset(self) -> None:
        """No attachments, no slip pending, the gripper colliding with every object again."""
        self.attachments.detach_all()
        for name in self._clearing:
            for link in self.grasp_links:
                pb.setCollisionFilterPair(self.robot.body, self.bodies.ids[name], link, -1, 1,
                                          physicsClientId=self.cid)
        self._slips.clear()
        self._clearing.clear()
        self._slipped.clear()
        self.grasp_slip.reset()

    def _apply_slips(self, now: float) -> None:
        """Release the attachments whose slip time has come and let the gripper go of them; restore the gripper's
        collisions with the released objects that are clear of it (see the module)."""
        body = self.robot.body
        for name, t in list(self._slips.items()):
            if now >= t:
                del self._slips[name]
                self.attachments.detach(name)
                self._slipped.add(name)
                obj = self.bodies.ids[name]
                for link in self.grasp_links:
                    pb.setCollisionFilterPair(body, obj, link, -1, 0, physicsClientId=self.cid)
                wake(obj, self.cid)
                self._clearing[name] = now + SLIP_CLEAR
                self._fault_events.append(f"grasp slip fault: {name} released from the gripper at t={now:.2f} s")
        for name, t in list(self._clearing.items()):
            if now >= t and not self._near_grasp_links(self.bodies.ids[name]):
                del self._clearing[name]
                for link in self.grasp_links:
                    pb.setCollisionFilterPair(body, self.bodies.ids[name], link, -1, 1, physicsClientId=self.cid)

    def _near_grasp_links(self, obj: int) -> bool:
        """Whether the gripper's links are within SLIP_SEPARATION of ``obj``. A released object that is still
        between (or inside) the closed fingers when its collisions come back is pushed out of the penetration at
        once: it was thrown, or wedged between fingers and table so hard that the arm stalled (node_c_slip.test)."""
        return any(pb.getClosestPoints(self.robot.body, obj, SLIP_SEPARATION, linkIndexA=link,
                                       physicsClientId=self.cid) for link in self.grasp_links)

    def _check_pair(self, model_1, link_1, model_2, link_2) -> str:
        """Why (``model_1``, ``link_1``) - (``model_2``, ``link_2``) is not a robot link and an object ("" if it is)."""
        if model_1 != ROBOT_MODEL:
            return f"one model must be '{ROBOT_MODEL}', got '{model_1}' and '{model_2}'"
        if link_1 not in self.robot.body_link_of:
            return f"'{ROBOT_MODEL}' has no link '{link_1}'"
        if model_2 not in self.bodies.objects:
            return f"unknown model '{model_2}' (attachable: {sorted(self.bodies.objects)})"
        expected = self.world.object(model_2).link
        if link_2 not in (expected, "link"):
            return f"model '{model_2}' has no link '{link_2}' (it has '{expected}')"
        return ""
