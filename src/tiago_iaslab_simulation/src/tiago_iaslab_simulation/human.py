"""The human of the course: hands out the IDs of the objects to pick, in random order.

Mirrors ``tiago_iaslab_simulation/src/Human.cpp`` of the course: ``ready=false`` is an error that shuts the
node down; ``all_objs=true`` gives the three pickable IDs 1..3, distinct, in random order; otherwise one ID.
The order comes from :class:`random.Random`, seeded when a seed is given so runs can be reproduced.
"""
import random

PICKABLE_IDS = (1, 2, 3)


class NotReadyError(RuntimeError):
    """The caller said it is not ready (``ready=false``): the course node treats that as fatal."""


class Human:
    """Decides which object IDs to ask for.

    :param seed: int or None. With a seed the sequence of answers is reproducible; without one it is random
        per run (seeded from the OS).
    """

    def __init__(self, seed=None):
        self.seed = seed
        self._rng = random.Random(seed)

    def ids(self, ready, all_objs):
        """Answer one request.

        :returns: list of int, three distinct IDs in random order when ``all_objs``, else one ID.
        :raises NotReadyError: when ``ready`` is false.
        """
        if not ready:
            raise NotReadyError("the robot called /human_objects_srv with ready=false: it must be ready first")
        if all_objs:
            order = list(PICKABLE_IDS)
            self._rng.shuffle(order)
            return order
        return [self._rng.choice(PICKABLE_IDS)]
