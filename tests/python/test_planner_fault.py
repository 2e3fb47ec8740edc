"""A planner that raises a Python exception is a planner fault, as a C++ one is, and the suite
goes on: through run_suite, `run --planner python:...` and Simulator.step."""
import os

from common import finish, SMOKE, check, invdrive, load, run, tmpdir

base = tmpdir("fault")
calls = []


def raising(obs):
    calls.append(obs["time"])
    if len(calls) % 2 == 0:
        raise ValueError("no plan today")
    return [[obs["speed"] * 0.5 * k, 0.0] for k in range(1, 7)]


raising.cameras = False

res = invdrive.run_suite(SMOKE, raising, out=os.path.join(base, "api"))
check(len(res["scenarios"]) == 3, "every run is in the suite")
for r in res["scenarios"]:
    check(r["status"] == "ok", f"{r['name']}: status {r['status']} ({r.get('error')})")
    check(r["metrics"]["planner_faults"] > 0, f"{r['name']}: no planner fault")
    check("ValueError: no plan today" in r["first_planner_fault"], r["first_planner_fault"])
    check(r["metrics"]["success"] == 0, f"{r['name']}: success despite faults")

module = os.path.join(base, "always_raises.py")
with open(module, "w") as f:
    f.write("def plan(obs):\n    raise RuntimeError('boom')\n\nplan.cameras = False\n")
out = os.path.join(base, "cli")
check(run("run", SMOKE, "--planner", f"python:{module}:plan", "--out", out) == 0, "cli run")
for r in load(os.path.join(out, "results.json"))["scenarios"]:
    check(r["status"] == "ok" and r["metrics"]["planner_faults"] > 0, f"cli: {r['name']}")
    check("RuntimeError: boom" in r["first_planner_fault"], r["first_planner_fault"])
check(run("run", SMOKE, "--planner", f"python:{module}:missing", "--out", out) == 2,
      "a name the module lacks is bad input (exit 2)")

scenario = invdrive.Scenario.load(os.path.join(os.path.dirname(SMOKE), "..", "smoke",
                                               "smoke-arterial-straight.yaml"))
sim = invdrive.Simulator(scenario, seed=0, cameras=False)
sim.reset()
obs, done, info = sim.step("not a plan")
check(info["planner_fault"] and "cannot be read" in info["planner_fault"], str(info))
obs, done, info = sim.step([[float("nan"), 0.0], [1.0, 0.0]])
check("not finite" in info["planner_fault"], str(info))
finish()
