"""A small CNN driving model on the front camera (plus speed and command): six ego-frame points.
Shared by train_cnn.py (training) and cnn_planner.py (driving)."""
import numpy as np
import torch
from torch import nn

COMMANDS = ("left", "right", "straight")
STEPS = 6


class FrontCnn(nn.Module):
    def __init__(self):
        super().__init__()
        self.conv = nn.Sequential(
            nn.Conv2d(3, 16, 5, stride=2, padding=2), nn.ReLU(),
            nn.Conv2d(16, 32, 3, stride=2, padding=1), nn.ReLU(),
            nn.Conv2d(32, 64, 3, stride=2, padding=1), nn.ReLU(),
            nn.AdaptiveAvgPool2d((2, 4)), nn.Flatten())
        self.head = nn.Sequential(nn.Linear(64 * 8 + 1 + len(COMMANDS), 128), nn.ReLU(),
                                  nn.Linear(128, STEPS * 2))

    def forward(self, image, speed, command):
        """image (B, 3, H, W) in [0, 1], speed (B, 1) m/s, command (B, 3) one-hot."""
        f = torch.cat([self.conv(image), speed / 10.0, command], dim=1)
        return self.head(f).view(-1, STEPS, 2) * 10.0  # metres


def inputs(images_front, speeds, commands):
    """numpy (B, H, W, 3) uint8, (B,) and command names -> the model's tensors."""
    image = torch.from_numpy(np.ascontiguousarray(images_front)).permute(0, 3, 1, 2).float() / 255
    speed = torch.tensor(np.asarray(speeds, np.float32)).view(-1, 1)
    command = torch.zeros(len(commands), len(COMMANDS))
    for i, c in enumerate(commands):
        command[i, COMMANDS.index(c)] = 1
    return image, speed, command
