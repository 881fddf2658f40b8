"""Examples of extending rbso from Python (README "Python")."""

import numpy as np


class RandomWalk:
    """The built-in random_walk strategy, ported: for each robot, up to `attempts` uniform points in
    the bounds shrunk by the robot radius, the first free one kept. It draws from the engine's
    generator in the built-in's order, so a mission with it is the built-in's mission (a test checks
    it). (The built-in moves a goal that found no free point to the nearest free one; this port
    raises instead.)

        rbso.register_strategy("py_random_walk", rbso.examples.RandomWalk)
    """

    def __init__(self, attempts="1000"):
        self.attempts = int(attempts)

    def decide(self, view, rng):
        (x0, y0), (x1, y1) = view.bounds
        r = view.robot_radius
        goals = []
        for _ in range(len(view.positions)):
            for _ in range(self.attempts):
                g = (rng.uniform(x0 + r, x1 - r), rng.uniform(y0 + r, y1 - r))
                if view.is_free(g):
                    break
            else:
                raise RuntimeError("random walk: no free goal in %d attempts" % self.attempts)
            goals.append(g)
        return np.array(goals)
