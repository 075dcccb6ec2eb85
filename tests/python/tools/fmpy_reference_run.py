"""Runs an FMU in FMPy's Co-Simulation master on an input table and writes the outputs.

The Rust cross-check tests call this to compare other importers (rust-fmi, later cosim)
with FMPy on identical work.

usage: fmpy_reference_run.py FMU INPUT_CSV OUTPUT_CSV --outputs a,b,c [--step H] [--set name=value ...]
The input CSV has a header 'time,<input names>' and one row per communication point.
The output CSV has 'time,<outputs>', values printed with repr() (shortest exact form).
"""
import argparse
import csv

import numpy as np
import fmpy


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fmu")
    ap.add_argument("input_csv")
    ap.add_argument("output_csv")
    ap.add_argument("--outputs", required=True)
    ap.add_argument("--step", type=float, default=0.02)
    ap.add_argument("--set", action="append", default=[])
    args = ap.parse_args()

    with open(args.input_csv) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    table = np.zeros(len(data), dtype=[(n, np.float64) for n in names])
    for i, n in enumerate(names):
        table[n] = data[:, i]
    start = {}
    for s in args.set:
        k, v = s.split("=", 1)
        start[k] = int(v) if k == "seed" else float(v)
    outputs = args.outputs.split(",")
    result = fmpy.simulate_fmu(
        args.fmu,
        fmi_type="CoSimulation",
        start_values=start,
        input=table,
        output=outputs,
        step_size=args.step,
        output_interval=args.step,
        stop_time=float(data[-1, 0]),
    )
    with open(args.output_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time"] + outputs)
        for r in result:
            w.writerow([repr(float(r["time"]))] + [repr(float(r[o])) for o in outputs])


if __name__ == "__main__":
    main()
