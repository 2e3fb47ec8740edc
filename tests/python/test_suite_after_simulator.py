"""run_suite after a camera Simulator in the same process: it finishes (the module renders on
the calling thread, so a forked worker does not wait for render threads it lacks), and with
LP_NUM_THREADS set by the user it refuses at once with the reason. Each in a subprocess with a
timeout: a hang fails the test instead of stalling it."""
import os
import subprocess
import sys

from common import SOURCE, check, finish, tmpdir

SCRIPT = r"""
import sys, time
import invdrive
scenario = sys.argv[1]
sim = invdrive.Simulator(invdrive.Scenario.load(scenario), seed=0, cameras=True)
obs = sim.reset()
assert obs["images"].shape[0] == 6
sim.close()
t0 = time.time()
try:
    res = invdrive.run_suite(scenario, lambda o: {"points": [[2.0 * i, 0.0] for i in range(1, 7)]},
                             out=sys.argv[2], cameras=True)
except RuntimeError as e:
    print("REFUSED", e)
    sys.exit(3)
print("DONE", len(res["scenarios"]), res["scenarios"][0]["status"], round(time.time() - t0, 1))
"""

scenario = os.path.join(SOURCE, "scenarios", "smoke", "smoke-arterial-straight.yaml")
for threads, want in ((None, 0), ("2", 3)):
    env = dict(os.environ)
    env.pop("LP_NUM_THREADS", None)
    if threads:
        env["LP_NUM_THREADS"] = threads
    try:
        p = subprocess.run([sys.executable, "-c", SCRIPT, scenario, tmpdir("after-sim")], env=env,
                           capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        check(False, f"LP_NUM_THREADS={threads}: run_suite after a Simulator hung (120 s)")
    check(p.returncode == want, f"LP_NUM_THREADS={threads}: exit {p.returncode}, want {want}\n"
          f"{p.stdout}\n{p.stderr[-2000:]}")
    if want == 0:
        check("DONE 1 ok" in p.stdout, f"one run, ok: {p.stdout}")
    else:
        check("render threads" in p.stdout, f"the reason is given: {p.stdout}")
finish()
