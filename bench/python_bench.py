#!/usr/bin/python3
"""What Python costs: the paper circle on MuJoCo run from Python against the same run by the
CLI, and a controller written in Python against the same law in C++ (its per-step overhead).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--repetitions 5]

Python code cannot be a Google Benchmark; this script keeps their rules: each case beside its
baseline, repetitions interleaved in a shuffled order (fixed seed), medians reported.
  cli        `skidpad run scenarios/paper-circle.toml --plant mujoco --out DIR` (a process)
  python     skidpad.run(..., plant="mujoco", out=DIR): the same run and the same files
  python_mem skidpad.run(..., plant="mujoco"): no files, the log as numpy views
  cpp_law    the C++ twisting law, no files, paper plant / MuJoCo
  py_law     the twisting law in Python (tests/python/test_controller.py), the same runs
  cpp_zero   a C++ law returning zero jerk (the extension's _ZeroController), no files
  py_zero    the same law in Python: the difference is the cost of calling into Python
"""

import argparse
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "python"))

import skidpad  # noqa: E402
from test_controller import Twisting  # noqa: E402

SCENARIO = os.path.join(ROOT, "scenarios", "paper-circle.toml")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repetitions", type=int, default=5)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "skidpad"))
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="skidpad_python_bench_")
    mujoco = skidpad.Scenario.load(SCENARIO, set={"simulation.plant": "mujoco"})
    paper = skidpad.Scenario.load(SCENARIO)
    steps = {"paper": None, "mujoco": None}

    def cli():
        subprocess.run([a.binary, "run", SCENARIO, "--plant", "mujoco", "--out",
                        os.path.join(work, "cli")], check=True, capture_output=True)

    def python():
        skidpad.run(mujoco, out=os.path.join(work, "py"))

    def python_mem():
        skidpad.run(mujoco)

    class Zero(skidpad.Controller):
        def step(self, t, body, ref):
            return skidpad.Command((0.0, 0.0))

    def law(scenario, plant, make):
        def go():
            r = skidpad.run(scenario, controller=make(scenario))
            steps[plant] = len(r.log["t_s"])
        return go

    cases = {"cli": cli, "python": python, "python_mem": python_mem,
             "cpp_law_paper": law(paper, "paper", lambda s: None),
             "py_law_paper": law(paper, "paper", Twisting),
             "cpp_law_mujoco": law(mujoco, "mujoco", lambda s: None),
             "py_law_mujoco": law(mujoco, "mujoco", Twisting),
             "cpp_zero_paper": law(paper, "paper", lambda s: skidpad._skidpad._ZeroController()),
             "py_zero_paper": law(paper, "paper", lambda s: Zero()),
             "cpp_zero_mujoco": law(mujoco, "mujoco", lambda s: skidpad._skidpad._ZeroController()),
             "py_zero_mujoco": law(mujoco, "mujoco", lambda s: Zero())}
    for f in cases.values():  # warm: caches, the model file, gnuplot
        f()
    order = [name for name in cases for _ in range(a.repetitions)]
    random.Random(1).shuffle(order)
    times = {name: [] for name in cases}
    for name in order:
        start = time.perf_counter()
        cases[name]()
        times[name].append(time.perf_counter() - start)
    med = {name: statistics.median(t) for name, t in times.items()}
    for name in cases:
        print(f"{name:16s} median {med[name] * 1e3:9.2f} ms   "
              f"(min {min(times[name]) * 1e3:.2f}, max {max(times[name]) * 1e3:.2f}, "
              f"n = {len(times[name])})")
    print(f"python / cli                   = {med['python'] / med['cli']:.3f}  (goal <= 1.05)")
    print(f"python_mem / cli               = {med['python_mem'] / med['cli']:.3f}")
    for plant in ("paper", "mujoco"):
        extra = med[f"py_law_{plant}"] - med[f"cpp_law_{plant}"]
        call = med[f"py_zero_{plant}"] - med[f"cpp_zero_{plant}"]
        print(f"Python controller, {plant:6s} plant: +{extra / steps[plant] * 1e6:.2f} us a step "
              f"over the C++ law ({steps[plant]} steps; "
              f"{med[f'py_law_{plant}'] / med[f'cpp_law_{plant}']:.2f}x the run), of which the "
              f"call into Python +{call / steps[plant] * 1e6:.2f} us")


if __name__ == "__main__":
    main()
