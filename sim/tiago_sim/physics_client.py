"""`PhysicsClient`: one PyBullet client (DIRECT, or GUI with a window) set up for the simulation, and a scratch
directory for the files generated for it; :meth:`PhysicsClient.close` (or leaving a ``with`` block) ends both."""
from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import pybullet as pb


class PhysicsClient:
    """A connected PyBullet client with gravity and a fixed time step.

    :param gui: open the PyBullet window, its camera aimed at ``look_at`` (world x, y, z)
    :param timestep: s of sim time per physics step
    :param solver_iterations: the constraint solver's iterations per step
    :param scratch_prefix: name prefix of the scratch directory (``self.scratch``)
    """

    def __init__(self, gui: bool, look_at, timestep: float, solver_iterations: int, scratch_prefix: str):
        self.cid = pb.connect(pb.GUI if gui else pb.DIRECT)
        if gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=self.cid)
            # shadows cost the GUI thread most of its frame time, and every API call waits for that thread
            pb.configureDebugVisualizer(pb.COV_ENABLE_SHADOWS, 0, physicsClientId=self.cid)
            pb.resetDebugVisualizerCamera(4.0, 30, -45, list(look_at), physicsClientId=self.cid)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.cid)
        pb.setPhysicsEngineParameter(fixedTimeStep=timestep, numSolverIterations=solver_iterations,
                                     physicsClientId=self.cid)
        self.scratch = Path(tempfile.mkdtemp(prefix=scratch_prefix))

    def close(self) -> None:
        """Disconnect the client and remove the scratch directory (again: no effect)."""
        if self.cid is not None and pb.isConnected(self.cid):
            pb.disconnect(self.cid)
        shutil.rmtree(self.scratch, ignore_errors=True)
        self.cid = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
