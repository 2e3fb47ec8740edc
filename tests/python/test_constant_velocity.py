"""The Python constant-velocity planner gives the built-in constant-velocity's results on the
smoke suite (timings aside), through run_suite and through `run --planner python:...`."""
import glob
import os
import sys

from common import finish, SMOKE, SOURCE, check, comparable, invdrive, load, run, tmpdir

sys.path.insert(0, os.path.join(SOURCE, "tools", "python"))
import constant_velocity  # noqa: E402

base = tmpdir("cv")
cpp, api, cli = (os.path.join(base, n) for n in ("cpp", "api", "cli"))
check(run("run", SMOKE, "--planner", "constant-velocity", "--out", cpp, "--workers", "2") == 0,
      "invdrive run --planner constant-velocity")
res = invdrive.run_suite(invdrive.Suite.load(SMOKE), constant_velocity.plan, out=api, workers=2)
check(len(res["scenarios"]) == 3, "three smoke runs")
spec = "python:" + os.path.join(SOURCE, "tools/python/constant_velocity.py") + ":plan"
check(run("run", SMOKE, "--planner", spec, "--out", cli, "--workers", "2") == 0,
      "invdrive run --planner python:...")

want = comparable(load(os.path.join(cpp, "results.json")))
for name, out in (("run_suite", api), ("python: planner", cli)):
    got = comparable(load(os.path.join(out, "results.json")))
    check(got == want, f"{name}: results.json differs from constant-velocity's")
    for f in sorted(glob.glob(os.path.join(cpp, "traces", "*.json"))):
        other = os.path.join(out, "traces", os.path.basename(f))
        check(load(other) == load(f), f"{name}: {os.path.basename(f)} differs")
    for f in ("report.md", "results.csv", "report.html"):
        check(os.path.exists(os.path.join(out, f)), f"{name}: no {f}")
check(load(os.path.join(api, "results.json"))["planner"] == "python:constant_velocity.plan",
      "the planner's name")

# --resume keeps every result: nothing reruns, the outputs stay the same.
again = invdrive.run_suite(SMOKE, constant_velocity.plan, out=api, workers=2, resume=True)
check(comparable(again) == want, "resumed run_suite")
finish()
