"""Simulator: reset() images equal `invdrive render --at 0`'s PNGs; the observation's shapes;
step() to the end; result() as run-one writes it; scene() only when privileged."""
import os
import struct
import zlib

import numpy as np
from common import finish, SOURCE, check, comparable, invdrive, load, run, tmpdir

SCENARIO = os.path.join(SOURCE, "scenarios", "smoke", "smoke-arterial-straight.yaml")


def read_png(path):
    """8-bit RGB, non-interlaced PNG (what OpenCV writes) -> (H, W, 3) uint8."""
    data = open(path, "rb").read()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour == 2 and interlace == 0, (depth, colour, interlace)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), w * 3
    out = np.zeros((h, stride), np.int32)
    for y in range(h):
        f, line = raw[y * (stride + 1)], np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1)
        prev = out[y - 1] if y else np.zeros(stride, np.int32)
        cur = line.astype(np.int32)
        if f == 2:
            cur = (cur + prev) & 255
        elif f in (1, 3, 4):
            for x in range(stride):
                a = cur[x - 3] if x >= 3 else 0
                b, c = prev[x], (prev[x - 3] if x >= 3 else 0)
                if f == 1:
                    pred = a
                elif f == 3:
                    pred = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[x] = (cur[x] + pred) & 255
        out[y] = cur
    return out.reshape(h, w, 3).astype(np.uint8)


scenario = invdrive.Scenario.load(SCENARIO)
sim = invdrive.Simulator(scenario, seed=0, cameras=True)
obs = sim.reset()
images = obs["images"]
check(images.dtype == np.uint8 and images.shape == (6, 99, 176, 3), f"images {images.shape}")
check(obs["rig"]["K"].shape == (6, 3, 3) and obs["rig"]["camera_to_ego"].shape == (6, 4, 4),
      "rig shapes")
check(obs["target"].shape == (2,) and obs["command"] in ("left", "right", "straight"), "target")
check(obs["route"].shape == (6, 2) and np.allclose(obs["route"][-1], obs["target"]),
      "the route ahead ends at the target point")

png = tmpdir("render")
check(run("render", SCENARIO, "--at", "0", "--seed", "0", "--out", png) == 0, "invdrive render")
for k, cam in enumerate(obs["cameras"]):
    want = read_png(os.path.join(png, cam + ".png"))
    diff = int(np.abs(want.astype(int) - images[k].astype(int)).max())
    check(diff == 0, f"{cam}: reset() image differs from render's PNG by up to {diff}")
rig = load(os.path.join(png, "rig.json"))["cameras"]
check(np.allclose(np.array([c["K"] for c in rig]), obs["rig"]["K"]), "K equals rig.json's")

try:
    sim.scene()
    check(False, "scene() without privileged=True")
except RuntimeError:
    pass
sim.close()

# The drive to its end, planner-free (cameras off): result() as run-one writes it.
sim = invdrive.Simulator(scenario, seed=0, cameras=False, privileged=True)
obs, done, steps = sim.reset(), False, 0
check(obs["images"] is None, "no images without cameras")
scene = sim.scene()
check("agents" in scene and len(scene["ego"]["pose"]) == 3, "the privileged scene")
while not done:
    obs, done, info = sim.step(np.stack([obs["speed"] * 0.5 * np.arange(1, 7), np.zeros(6)], 1))
    check(info["planner_fault"] is None and len(info["ticks"]) >= 1, str(info)[:200])
    steps += 1
result = sim.result()
check(result["privileged"] is True and result["camera_only"] is False, "privileged marks")
out = tmpdir("one")
check(run("run-one", SCENARIO, "--planner", "constant-velocity", "--seed", "0", "--out",
          os.path.join(out, "scenarios", "r.json")) == 0, "run-one")
want = comparable(load(os.path.join(out, "scenarios", "r.json")))
check(want.pop("privileged") is False, "run-one marks constant-velocity as not privileged")
got = comparable({k: v for k, v in result.items() if k not in ("privileged", "camera_only")})
check(got == want, "Simulator result differs from run-one's")
finish(f"ok ({steps} steps)")
