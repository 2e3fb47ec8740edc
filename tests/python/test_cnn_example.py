"""The PyTorch example: train_cnn.py on a small expert dataset read through the module, then
cnn_planner.py drives a smoke scenario from its weights file (run-one --planner python:...)."""
import os
import subprocess
import sys

from common import BINARY, SKIP, SOURCE, check, finish, load, run, tmpdir

try:
    import torch  # noqa: F401
except ImportError:
    print("SKIP: PyTorch for Python is not installed (apt-get install python3-torch)")
    sys.exit(SKIP)

SCENARIO = os.path.join(SOURCE, "scenarios", "smoke", "smoke-arterial-straight.yaml")
EXAMPLES = os.path.join(SOURCE, "tools", "python")
base = tmpdir("cnn")
data, weights = os.path.join(base, "data"), os.path.join(base, "cnn.pt")
check(run("dataset", SCENARIO, "--out", data) == 0, "invdrive dataset")
env = dict(os.environ, PYTHONPATH=os.path.join(BINARY, "python") + os.pathsep + EXAMPLES)
train = subprocess.run([sys.executable, os.path.join(EXAMPLES, "train_cnn.py"), data, weights,
                        "--steps", "20", "--batch", "4"], env=env)
check(train.returncode == 0 and os.path.exists(weights), "train_cnn.py")
result = os.path.join(base, "run", "scenarios", "r.json")
spec = "python:" + os.path.join(EXAMPLES, "cnn_planner.py") + ":CnnPlanner"
check(run("run-one", SCENARIO, "--planner", spec, "--weights", weights, "--seed", "0", "--out",
          result) == 0, "run-one with the CNN planner")
r = load(result)
check(r["status"] == "ok" and r["metrics"]["planner_faults"] == 0, str(r.get("metrics")))
finish()
