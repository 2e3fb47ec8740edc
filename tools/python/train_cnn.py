"""Trains the front-camera CNN (cnn_model.py) on InvDrive dataset shards, read through the
invdrive module, to imitate the expert's future (6 points at 0.5 s):

    PYTHONPATH=build/python python3 tools/python/train_cnn.py DATASET_DIR cnn.pt [--steps N]
"""
import argparse
import random

import numpy as np
import torch

import invdrive
from cnn_model import FrontCnn, inputs


def samples(dataset):
    out = []
    for path in invdrive.list_shards(dataset):
        shard = invdrive.read_shard(path)
        front = shard["cameras"].index("CAM_FRONT")
        for s in shard["samples"]:
            if "images" in s:
                out.append((s["images"][front], s["speed"], s["command"], s["ego_future"],
                            s["ego_future_valid"].astype(np.float32)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataset")
    ap.add_argument("out")
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--batch", type=int, default=16)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    torch.manual_seed(a.seed)
    random.seed(a.seed)
    torch.set_num_threads(2)
    data = samples(a.dataset)
    if not data:
        raise SystemExit(f"{a.dataset}: no samples (invdrive dataset SUITE --out {a.dataset})")
    model = FrontCnn()
    opt = torch.optim.Adam(model.parameters(), lr=1e-3)
    for step in range(1, a.steps + 1):
        batch = random.sample(data, min(a.batch, len(data)))
        image, speed, command = inputs(np.stack([b[0] for b in batch]), [b[1] for b in batch],
                                       [b[2] for b in batch])
        future = torch.tensor(np.stack([b[3] for b in batch]), dtype=torch.float32)
        valid = torch.tensor(np.stack([b[4] for b in batch])).unsqueeze(-1)
        loss = ((model(image, speed, command) - future).abs() * valid).sum() / valid.sum().clamp(min=1)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if step % 50 == 0 or step == a.steps:
            print(f"step {step}: L1 {loss.item():.3f} m", flush=True)
    torch.save({"model": model.state_dict(), "samples": len(data)}, a.out)
    print(f"{len(data)} samples; weights in {a.out}")


if __name__ == "__main__":
    main()
