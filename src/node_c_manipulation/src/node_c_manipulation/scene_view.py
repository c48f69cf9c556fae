"""The planning scene a goal plans in: the known static geometry (table, walls) and the objects of the goal's view,
or the placing cylinders. World objects are kept in base_footprint, so each goal clears those of earlier views
(their poses were relative to where the robot stood then) and adds the current ones."""
import math
import time

import rospy
import tf2_ros

from node_c_manipulation.collision_objects import CollisionObject, place_cylinder, table_box
from node_c_manipulation.object_estimate import estimate_object
from node_c_manipulation.outcomes import StageError

STAGE = "collision_objects"
KNOWN_TF_WAIT = 60.0       # s (wall) to wait for TF map -> base_footprint to place the known objects
TF_ERRORS = (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException)


def known_objects(cfg):
    """The table and the walls of the config as collision objects in map."""
    t = cfg.table
    known = [table_box(t.centre_map, t.size, t.surface_z, t.margin_xy, t.margin_z, "map")]
    for w in cfg.walls:
        known.append(CollisionObject(w.name, "box", w.size, (w.centre_map[0], w.centre_map[1], w.size[2] / 2.0),
                                     math.radians(w.yaw_deg), "map"))
    return known


def add_known_objects(scene, cfg):
    """Add the table and the walls where they are now relative to the robot, waiting up to KNOWN_TF_WAIT for TF."""
    deadline = time.time() + KNOWN_TF_WAIT
    while True:
        try:
            for obj in known_objects(cfg):
                scene.add(obj)
            return
        except TF_ERRORS as e:
            if time.time() > deadline or rospy.is_shutdown():
                raise RuntimeError("node_c: no TF map -> %s to place the table: %s" % (scene.frame, e))
            rospy.logwarn_throttle(10.0, "node_c: waiting for TF map -> %s: %s" % (scene.frame, e))
            time.sleep(0.5)


def view_objects(ctx, ids, sizes, poses, viewpoints):
    """Clear earlier views, re-add the known objects, add this view's objects but the held one; returns
    {tag ID: ObjectEstimate}. ``poses`` are already in base_footprint, so nothing here fails half-way for a bad
    frame."""
    ctx.progress.report(STAGE)
    estimates = {}
    try:
        ctx.arm.scene.clear_world()
        add_known_objects(ctx.arm.scene, ctx.cfg)
        for tag_id, size, pose, viewpoint in zip(ids, sizes, poses, viewpoints):
            if ctx.held is not None and int(tag_id) == ctx.held.tag_id:
                continue
            estimates[int(tag_id)] = estimate = estimate_object(tag_id, size, pose, viewpoint, ctx.cfg)
            ctx.arm.scene.add(estimate.collision)
    except (ValueError, RuntimeError, tf2_ros.TransformException) as err:
        raise StageError(STAGE, str(err))
    return estimates


def place_scene(ctx, cylinder_tops):
    """Clear earlier views, re-add the known objects and add the placing cylinders (their top centres, x y z)."""
    ctx.progress.report(STAGE)
    c = ctx.cfg.cylinder
    try:
        ctx.arm.scene.clear_world()
        add_known_objects(ctx.arm.scene, ctx.cfg)
        for i, top in enumerate(cylinder_tops):
            ctx.arm.scene.add(place_cylinder(i, top, c.radius, c.height, c.margin))
    except (ValueError, tf2_ros.TransformException) as err:
        raise StageError(STAGE, str(err))
