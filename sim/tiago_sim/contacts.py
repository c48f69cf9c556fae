"""Collision monitor: reports each robot contact that *begins* with anything but the floor or a grasped object.

A contact pair (robot link, other body, other link) counts as begun when it appears after having been absent
for at least ``gap`` s of sim time, so a resting or sliding contact that flickers between steps is reported once.
"""
from __future__ import annotations

from dataclasses import dataclass

import pybullet as pb


@dataclass(frozen=True)
class ContactEvent:
    """A contact that began at sim time ``time`` (s) at world ``position`` (m)."""
    model_a: str
    link_a: str
    model_b: str
    link_b: str
    position: tuple
    time: float


class ContactMonitor:
    def __init__(self, cid: int, robot_body: int, names, gap: float = 0.1):
        """``names`` is a :class:`~tiago_sim.world_builder.BodyRegistry`-like object with ``name_of``/``link_name``;
        the robot's link names come from ``robot_links`` (index -> name)."""
        self.cid, self.robot_body, self.names, self.gap = cid, robot_body, names, gap
        self._last_seen: dict = {}
        self.robot_links: dict = {}

    def update(self, now: float, ignore_bodies: set, grasp_links: set, graspable: set) -> list:
        """New contact events at sim time ``now``.

        ``ignore_bodies``: bodies never reported (the floor, attached objects); ``grasp_links``: robot links
        (fingers, gripper) whose contacts with a body in ``graspable`` are a grasp, not a collision.
        """
        events = []
        seen = set()
        for c in pb.getContactPoints(bodyA=self.robot_body, physicsClientId=self.cid):
            other, link_r, link_o = c[2], c[3], c[4]
            if c[8] > 0.0:        # within the contact margin but not touching
                continue
            if other == self.robot_body or other in ignore_bodies:
                continue
            if link_r in grasp_links and other in graspable:
                continue
            key = (link_r, other, link_o)
            if key in seen:
                continue
            seen.add(key)
            last = self._last_seen.get(key)
            if last is None or now - last > self.gap:
                events.append(ContactEvent("tiago", self.robot_links.get(link_r, str(link_r)),
                                           self.names.name_of(other), self.names.link_name(other, link_o),
                                           tuple(c[6]), now))
            self._last_seen[key] = now
        return events

    def report(self, now: float, key, event: ContactEvent) -> list:
        """A contact found outside the physics (a refused base step): ``[event]`` if it begins now, else []."""
        last = self._last_seen.get(key)
        self._last_seen[key] = now
        return [event] if last is None or now - last > self.gap else []

    def clear(self) -> None:
        self._last_seen.clear()
