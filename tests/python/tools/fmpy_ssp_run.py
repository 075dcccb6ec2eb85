"""Runs an SSP in FMPy's SSP master (fmpy.ssp.simulate_ssp) and writes every connector.

The Rust cross-checks of cosim's FMPy-compatible mode call this with the same system and the
same test signals as a cosim scenario.

usage: fmpy_ssp_run.py SSP SPEC_JSON OUTPUT_CSV

SPEC_JSON:
  {"start": 0.0, "stop": 10.0, "step": 0.02,
   "parameters": {"heli.trim_speed": 0.0},            # FMPy's parameter_set (names with the
                                                      # component prefix); the SSD's own
                                                      # ParameterBindings are NOT applied by FMPy
   "inputs": [{"connector": "delta_lon", "kind": "3211", "mode": "set",
               "start": 0.5, "amplitude": 0.01, "unit_time": 0.3},
              {"connector": "phi_ref", "kind": "doublet", "start": 1.0,
               "amplitude": 0.05, "duration": 1.0}]}

Each input is a function of time handed to simulate_ssp's `input`. The shapes are those of
cosim's scenario signals (master/src/scenario/signal.rs), evaluated the same way: a window
[a, b) contains t when t >= a - 1e-9 and t < b - 1e-9 (cosim's EDGE_TOLERANCE), with the
edges computed as start + k * unit_time in double precision. The tolerance matters: FMPy's
time is a running sum t += h, which lands slightly off the edges (210 additions of 0.02 give
4.199999999999998, not 4.2); without it that switch would move by a whole step. Where no
signal of a connector is active the connector is 0 (the value simulate_ssp starts every
connector at); signals on one connector combine in order ("set" replaces, "add" adds).

The output CSV has 'time,<connector paths in simulate_ssp's order>' and values printed with
repr() (the shortest form that reads back to the same double).
"""
import csv
import json
import sys

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet

EDGE_TOLERANCE = 1e-9


def within(t, a, b):
    return t >= a - EDGE_TOLERANCE and t < b - EDGE_TOLERANCE


def shape_value(s, t):
    """The value of one signal at t, or None where it is inactive (as cosim's Shape::value)."""
    kind = s["kind"]
    if kind == "constant":
        return s["value"]
    if kind == "step":
        if t >= s["start"] - EDGE_TOLERANCE:
            return s["value"]
        return s.get("initial")
    if kind == "doublet":
        a, d, amp = s["start"], s["duration"], s["amplitude"]
        if within(t, a, a + d):
            return amp
        if within(t, a + d, a + 2.0 * d):
            return -amp
        return None
    if kind == "3211":
        a, u, amp = s["start"], s["unit_time"], s["amplitude"]
        edges = [0.0, 3.0, 5.0, 6.0, 7.0]
        signs = [1.0, -1.0, 1.0, -1.0]
        for k in range(4):
            if within(t, a + edges[k] * u, a + edges[k + 1] * u):
                return signs[k] * amp
        return None
    raise ValueError("unsupported signal kind %r" % kind)


def input_function(signals):
    def f(t):
        v = 0.0
        for s in signals:
            x = shape_value(s, t)
            if x is None:
                continue
            v = x if s.get("mode", "set") == "set" else v + x
        return v

    return f


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    ssp, spec_path, out_path = sys.argv[1:]
    with open(spec_path) as f:
        spec = json.load(f)

    by_connector = {}
    for s in spec.get("inputs", []):
        by_connector.setdefault(s["connector"], []).append(s)
    inputs = {name: input_function(sigs) for name, sigs in by_connector.items()}

    parameter_set = None
    if spec.get("parameters"):
        parameters = []
        for name, value in spec["parameters"].items():
            ptype = "Integer" if isinstance(value, int) and not isinstance(value, bool) else "Real"
            parameters.append(Parameter(name=name, type=ptype, value=value))
        parameter_set = ParameterSet(name="crosscheck", parameters=parameters)

    result = simulate_ssp(
        ssp,
        start_time=float(spec.get("start", 0.0)),
        stop_time=float(spec["stop"]),
        step_size=float(spec["step"]),
        parameter_set=parameter_set,
        input=inputs,
    )

    names = list(result.dtype.names)
    with open(out_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(names)
        for row in result:
            w.writerow([repr(float(row[n])) for n in names])


if __name__ == "__main__":
    main()
