"""The constant-velocity baseline as a Python planner: straight ahead at the current speed.

    invdrive run SUITE --planner python:tools/python/constant_velocity.py:plan --out DIR
    invdrive.run_suite(suite, constant_velocity.plan, out=DIR)
"""
import numpy as np

STEPS, DT = 6, 0.5  # six ego-frame points 0.5 s apart (3 s)


def plan(obs):
    """obs: the observation dict (images, rig, speed, accel, yaw_rate, command, target)."""
    x = obs["speed"] * DT * np.arange(1, STEPS + 1)
    return np.stack([x, np.zeros(STEPS)], axis=1)  # (N, 2): x forward, y left, metres


plan.cameras = False  # it reads no image: the loop need not render the six views
