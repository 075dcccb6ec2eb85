"""FMPy's side of the master benchmark: wall time per communication step of
fmpy.simulate_fmu on one FMU and of fmpy.ssp.simulate_ssp on a system, and for a system
the part of it spent inside the FMUs' fmi2DoStep (timed around the C call), so the
master's own cost can be compared where the FMU cost does not hide it.

usage: bench_fmpy.py --fmu FMU --inputs a,b,c --ssp SSP [--ssp ...] --steps N --repeat R
Prints one JSON object: seconds per step, medians of R repetitions.
"""
import argparse
import json
import statistics
import time

import numpy as np
import fmpy
import fmpy.fmi2
from fmpy.ssp.simulation import simulate_ssp

H = 0.02


def per_step_simulate_fmu(fmu, inputs, steps):
    t = np.arange(steps + 1) * H
    table = np.zeros(len(t), dtype=[("time", np.float64)] + [(n, np.float64) for n in inputs])
    table["time"] = t
    for k, n in enumerate(inputs):
        table[n] = 0.01 * np.sin(0.5 * t + k)
    start = time.perf_counter()
    fmpy.simulate_fmu(fmu, fmi_type="CoSimulation", input=table, step_size=H, output_interval=H,
                      stop_time=steps * H)
    return (time.perf_counter() - start) / steps


class StepTimer:
    """Wraps FMU2Slave.doStep to sum the time spent in the C call."""

    def __init__(self):
        self.total = 0.0
        self.original = fmpy.fmi2.FMU2Slave.doStep

    def __enter__(self):
        timer = self
        original = self.original

        def timed(slave, *args, **kwargs):
            t0 = time.perf_counter()
            try:
                return original(slave, *args, **kwargs)
            finally:
                timer.total += time.perf_counter() - t0

        fmpy.fmi2.FMU2Slave.doStep = timed
        return self

    def __exit__(self, *exc):
        fmpy.fmi2.FMU2Slave.doStep = self.original


def per_step_simulate_ssp(ssp, steps):
    # simulate_ssp steps while time < stop with time += h; stop slightly short of steps * h
    # so that exactly `steps` steps run whatever the rounding.
    with StepTimer() as timer:
        start = time.perf_counter()
        simulate_ssp(ssp, stop_time=(steps - 0.5) * H, step_size=H)
        wall = time.perf_counter() - start
    return wall / steps, timer.total / steps


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--fmu", required=True)
    ap.add_argument("--inputs", required=True)
    ap.add_argument("--ssp", action="append", default=[])
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    inputs = args.inputs.split(",")
    result = {
        "simulate_fmu_s_per_step": statistics.median(
            per_step_simulate_fmu(args.fmu, inputs, args.steps) for _ in range(args.repeat)
        ),
        "ssp": {},
    }
    for ssp in args.ssp:
        runs = [per_step_simulate_ssp(ssp, args.steps) for _ in range(args.repeat)]
        walls = [w for w, _ in runs]
        inside = [i for _, i in runs]
        result["ssp"][ssp] = {
            "wall_s_per_step": statistics.median(walls),
            "in_do_step_s_per_step": statistics.median(inside),
            "master_s_per_step": statistics.median(w - i for w, i in runs),
        }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
