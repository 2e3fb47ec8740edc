"""The front-camera CNN as an InvDrive planner; its weights come from train_cnn.py:

    invdrive run SUITE --planner python:tools/python/cnn_planner.py:CnnPlanner \
        --weights cnn.pt --out DIR
"""
import os
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cnn_model import FrontCnn, inputs  # noqa: E402


class CnnPlanner:
    cameras = True  # the loop renders the six views; the model reads CAM_FRONT

    def __init__(self, weights):
        torch.set_num_threads(1)
        self.model = FrontCnn()
        self.model.load_state_dict(torch.load(weights, map_location="cpu")["model"])
        self.model.eval()

    def __call__(self, obs):
        front = obs["cameras"].index("CAM_FRONT")
        with torch.no_grad():
            image, speed, command = inputs(obs["images"][front:front + 1], [obs["speed"]],
                                           [obs["command"]])
            return self.model(image, speed, command)[0].numpy().astype("float64")
