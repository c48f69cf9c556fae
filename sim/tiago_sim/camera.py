"""The head's RGB camera (simulated Xtion): 640 x 480 with the K of facts/tiago.md, rendered by TinyRenderer.

The projection reproduces the pinhole K (ROS convention: pixel i's centre at coordinate i), so a point X in
xtion_rgb_optical_frame lands at column u = fx X/Z + cx, row v = fy Y/Z + cy. Rendering costs tens of ms:
the caller renders only on demand, and may pass a ``scene_key`` (the state of what is in view that may move and of
what poses the camera, see :meth:`tiago_sim.sensors.Sensors.render_camera`): while the key is unchanged the
previous image is returned again (a copy), which is what a fresh render draws.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb


@dataclass(frozen=True)
class CameraSpec:
    width: int = 640
    height: int = 480
    fx: float = 522.191
    fy: float = 522.191
    cx: float = 320.5
    cy: float = 240.5
    near: float = 0.3              # m (Xtion clip)
    far: float = 8.0

    def K(self) -> np.ndarray:
        return np.array([[self.fx, 0, self.cx], [0, self.fy, self.cy], [0, 0, 1.0]])

    def projection(self) -> list:
        """OpenGL projection (column-major, 16 floats) equivalent to K."""
        w, h, n, f = self.width, self.height, self.near, self.far
        # TinyRenderer puts pixel centres on integer coordinates and flips rows as row = H - 1 - y (measured by
        # tests/unit/tiago_sim/test_camera.py): these offsets make row/column indices follow K exactly.
        cx_gl, cy_gl = self.cx, self.cy + 1.0
        m = np.array([
            [2 * self.fx / w, 0, (w - 2 * cx_gl) / w, 0],
            [0, 2 * self.fy / h, (2 * cy_gl - h) / h, 0],
            [0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)],
            [0, 0, -1, 0]])
        return m.T.flatten().tolist()


class Camera:
    """Renders RGB images from an optical-frame pose (x right, y down, z forward) in the world frame."""

    def __init__(self, cid: int, spec: CameraSpec = CameraSpec()):
        self.cid, self.spec = cid, spec
        self._proj = spec.projection()
        self._cached = None        # (key, image) of the last render made with a scene key
        self.renders = 0           # frames rendered, and frames answered from the cache (for profiling)
        self.reused = 0

    def render(self, position, quaternion, scene_key=None) -> np.ndarray:
        """RGB uint8 image (height x width x 3) seen from the optical frame at ``position``/``quaternion``.

        :param scene_key: hashable state of what is in view that may move and of what poses the camera
            (so it determines ``position`` and ``quaternion``); None = always render.
        """
        if scene_key is not None and self._cached is not None and self._cached[0] == scene_key:
            self.reused += 1
            return self._cached[1].copy()
        rgb = self._render(position, quaternion)
        self.renders += 1
        self._cached = None if scene_key is None else (scene_key, rgb.copy())
        return rgb

    def _render(self, position, quaternion) -> np.ndarray:
        rot = np.array(pb.getMatrixFromQuaternion(quaternion)).reshape(3, 3)
        eye = np.asarray(position)
        view = pb.computeViewMatrix(eye.tolist(), (eye + rot[:, 2]).tolist(), (-rot[:, 1]).tolist())
        _, _, rgba, _, _ = pb.getCameraImage(
            self.spec.width, self.spec.height, view, self._proj, renderer=pb.ER_TINY_RENDERER,
            flags=pb.ER_NO_SEGMENTATION_MASK, shadow=0, lightDirection=[0.4, 0.3, 1.0],
            physicsClientId=self.cid)
        return np.asarray(rgba, dtype=np.uint8).reshape(self.spec.height, self.spec.width, 4)[:, :, :3]
