"""Dense replay of a timed trajectory against the scene: what the tests assert about every plan.

The replay checks the exact geometry (no padding): a separate collision world with the scene's objects."""
import numpy as np

from moveit_lite.collision import CollisionWorld


def exact_world(pipeline):
    """A CollisionWorld without padding holding the pipeline scene's world and attached objects."""
    world = CollisionWorld(pipeline.model, world_padding=0.0,
                           allowed_penetration=pipeline.collision.allowed_penetration)
    for o in pipeline.scene.world.values():
        world.set_world_object(o.id, o.shapes(), o.pose)
    for a in pipeline.scene.attached.values():
        world.set_attached_object(a.obj.id, a.obj.shapes(), a.link, a.obj.pose, a.touch_links)
    return world


def replay_violations(pipeline, group, state, traj, velocity_scaling=1.0, acceleration_scaling=1.0, step=0.005):
    """List of problems (empty = fine): collisions at any point on the polyline of the trajectory sampled every
    ``step`` rad, joint limits, velocity and acceleration limits x scaling (reported and finite-differenced)."""
    model = pipeline.model
    joints = traj.joint_names
    lo, hi, vmax, amax = model.limits(joints)
    problems = []
    world = exact_world(pipeline)
    fn = world.make_collision_fn(joints, pipeline.full_state(state))
    P = traj.positions
    for a, b in zip(P[:-1], P[1:]):
        n = max(1, int(np.ceil(np.max(np.abs(b - a)) / step)))
        for k in range(n + 1):
            q = a + (b - a) * k / n
            if fn(q):
                problems.append("collision at %s: %s" % (np.round(q, 3), world.collisions()))
                world.close()
                return problems
    world.close()
    if np.any(P < lo - 1e-9) or np.any(P > hi + 1e-9):
        problems.append("joint limits violated")
    vlim, alim = vmax * velocity_scaling * (1 + 1e-6), amax * acceleration_scaling * (1 + 1e-6)
    if np.any(np.abs(traj.velocities) > vlim):
        problems.append("reported velocity over the limit")
    if np.any(np.abs(traj.accelerations) > alim):
        problems.append("reported acceleration over the limit")
    dt = np.diff(traj.times)
    if np.any(dt <= 0):
        problems.append("times not increasing")
        return problems
    fd_v = np.diff(P, axis=0) / dt[:, None]
    if np.any(np.abs(fd_v) > vlim):
        problems.append("finite-difference velocity over the limit: %.3f" % np.max(np.abs(fd_v) / vlim))
    fd_a = np.diff(traj.velocities, axis=0) / dt[:, None]
    if np.any(np.abs(fd_a) > alim):
        problems.append("finite-difference acceleration over the limit: %.3f" % np.max(np.abs(fd_a) / alim))
    if np.any(np.abs(traj.velocities[0]) > 1e-9) or np.any(np.abs(traj.velocities[-1]) > 1e-9):
        problems.append("trajectory does not start and end at rest")
    return problems
