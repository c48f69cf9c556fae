"""The camera: projection equals the K of facts/tiago.md, and the tags on the objects decode in a frame
rendered from a table-side pose (Debian's AprilTag library, the detector's settings)."""
import math

import apriltag
import cv2
import numpy as np
import pybullet as pb
import pytest

from tiago_sim.camera import Camera, CameraSpec
from tiago_sim.simulation import Simulation
from tiago_sim.tags import tag_image


def test_projection_matches_K():
    cid = pb.connect(pb.DIRECT)
    try:
        vis = pb.createVisualShape(pb.GEOM_SPHERE, radius=0.01, rgbaColor=[1, 1, 1, 1], physicsClientId=cid)
        points = [(0.1, 0.05, 1.0), (-0.2, -0.1, 1.2), (0.0, 0.0, 1.0), (0.3, 0.2, 1.5)]
        ids = [pb.createMultiBody(0, -1, vis, p, physicsClientId=cid) for p in points]
        spec = CameraSpec()
        view = pb.computeViewMatrix([0, 0, 0], [0, 0, 1], [0, -1, 0])   # optical frame = world frame
        _, _, _, _, seg = pb.getCameraImage(spec.width, spec.height, view, spec.projection(),
                                            renderer=pb.ER_TINY_RENDERER, physicsClientId=cid)
        seg = np.asarray(seg).reshape(spec.height, spec.width)
        for body, p in zip(ids, points):
            rows, cols = np.nonzero(seg == body)
            uv = spec.K() @ np.array(p)
            assert cols.mean() == pytest.approx(uv[0] / uv[2], abs=0.3)
            assert rows.mean() == pytest.approx(uv[1] / uv[2], abs=0.3)
        rgb = Camera(cid, spec).render([0, 0, 0], [0, 0, 0, 1])
        assert rgb.shape == (480, 640, 3) and rgb.dtype == np.uint8
    finally:
        pb.disconnect(cid)


def test_tag_image_has_a_white_margin_and_decodes():
    im = tag_image(4)
    assert im.shape == (160, 160)
    assert (im[:16] == 255).all() and (im[:, :16] == 255).all()        # one white cell around
    assert (im[16:32, 16:144] == 0).all()                              # then the black border
    det = apriltag.apriltag("tag36h11").detect(np.pad(im, 20, constant_values=255))
    assert [d["id"] for d in det] == [4]


@pytest.fixture(scope="module")
def table_frame():
    with Simulation() as sim:
        sim.run(1.0)
        sim.set_model_state("tiago", (1.245, -0.70, 0), pb.getQuaternionFromEuler([0, 0, -math.pi / 2]))
        sim.set_joint_targets({"head_2_joint": -0.75, "torso_lift_joint": 0.3})
        sim.run(2.0)
        rgb = sim.render_camera()
        cam_p, cam_q = sim.robot.link_pose("xtion_rgb_optical_frame")
        tags = {}
        for o in sim.world.objects:
            st = pb.getLinkState(sim.bodies.ids[o.name], 0, computeForwardKinematics=True, physicsClientId=sim.cid)
            tags[o.tag.id] = np.array(st[4])
        yield rgb, cam_p, np.array(pb.getMatrixFromQuaternion(cam_q)).reshape(3, 3), tags, sim.camera.spec


def test_tags_decode_where_they_project(table_frame):
    rgb, cam_p, R, tags, spec = table_frame
    det = apriltag.apriltag("tag36h11", threads=2, decimate=1.0, refine_edges=True, maxhamming=2)
    found = {d["id"]: d for d in det.detect(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY))}
    assert {1, 4, 7} <= set(found)              # the tags facing this side of the table
    for tag_id, d in found.items():
        assert d["hamming"] == 0
        pc = R.T @ (tags[tag_id] - cam_p)
        uv = spec.K() @ pc
        assert np.linalg.norm(np.asarray(d["center"]) - uv[:2] / uv[2]) < 1.5, tag_id
