"""How far the adaptive element's learning rate is from destabilizing the closed loop, from
the FMUs' FMI interfaces only.

The weight update W' = -Gamma sigma e^T P b acts as an integrator from each axis's tracking
errors to its pseudo-control correction; its gains g = d(nu_net')/de are proportional to the
learning rate Gamma. This tool takes the sampled-data loop of adaptive_loop.py (heli.fmu
linearized through Model Exchange and held over each 20 ms step, nnrfc.fmu's static law
from its directional derivatives, the update and the low-pass in the discrete form the FMU
steps them, its output applied one step later) at trim with zero weights, multiplies one
axis's update gains by k, the other axis's left as shipped, and bisects for the smallest k
at which an eigenvalue of the closed loop leaves the unit circle. That k is the axis's
learning-rate margin; the critical eigenvalue's angle over H is the frequency the loop
would oscillate at.

Usage: python adaptive_margin.py HELI_FMU NNRFC_FMU [--speeds 0 10 20] [--json OUT]
"""

import argparse
import json

import control as ct
import numpy as np

import adaptive_loop as al
import loop_specs as ls

# A closed-loop rate (1/s) above this is unstable: the plant's neutral modes (heading,
# position) sit at zero to rounding, as in adaptive_loop.meets.
ZERO_RATE = 1e-6
# Bisection stops when the bracket on k is this narrow, relative.
RELATIVE_TOLERANCE = 1e-4
# Largest k tried: beyond it the margin is reported as at least this.
LARGEST_FACTOR = 1000.0


def critical_factor(plant_d, controller_at):
    """The smallest factor k >= 0 at which the closed loop with `controller_at(k)` is
    unstable, and the rate and frequency (rad/s) of its critical eigenvalue there; None
    if it is stable up to LARGEST_FACTOR. Raises if it is unstable at k = 0."""
    def worst(k):
        eig = al.closed_loop_eigenvalues(plant_d, controller_at(k))
        i = int(np.argmax(eig.real))
        return eig[i]

    if worst(0.0).real > ZERO_RATE:
        raise ValueError("the loop is unstable without the update")
    low, high = 0.0, 1.0
    while worst(high).real <= ZERO_RATE:
        low, high = high, 2.0 * high
        if high > LARGEST_FACTOR:
            return None
    while high - low > RELATIVE_TOLERANCE * high:
        mid = 0.5 * (low + high)
        if worst(mid).real > ZERO_RATE:
            high = mid
        else:
            low = mid
    return high, worst(high)


def margins(heli_path, nnrfc_path, speeds):
    """Per speed and axis: the learning rate, the update gains, the margin k, the critical
    learning rate k Gamma and the oscillation frequency."""
    heli, nnrfc = ls.Fmu(heli_path), ls.Fmu(nnrfc_path)
    results = []
    try:
        for speed in speeds:
            A, B, C, D, y0 = ls.plant_linearization(heli, speed)
            plant_d = al.sampled_plant(ct.ss(A, B, C, D))
            s = al.controller_state(nnrfc, speed, y0, None, {})
            learning_rate = {a: s.getReal([nnrfc.vr[a + ".learning_rate"]])[0] for a in al.AXES}
            measured = al.measure_controller(s, nnrfc, y0)
            s.terminate()
            s.freeInstance()
            for axis in al.AXES:
                def controller_at(k):
                    return al.controller_system(measured, {axis: k})

                found = critical_factor(plant_d, controller_at)
                k, eig = found if found else (float("inf"), complex(float("nan"), float("nan")))
                results.append({
                    "speed": speed, "axis": axis, "learning_rate": learning_rate[axis],
                    "update_gains": measured["gains"][axis].tolist(),
                    "learning_rate_margin": float(k),
                    "critical_learning_rate": float(k * learning_rate[axis]),
                    "oscillation_rad_s": float(abs(eig.imag)),
                })
    finally:
        heli.close(); nnrfc.close()
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("heli")
    ap.add_argument("nnrfc")
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.0, 10.0, 20.0])
    ap.add_argument("--json")
    args = ap.parse_args()
    results = margins(args.heli, args.nnrfc, args.speeds)
    print("| speed | axis | learning rate | margin | critical learning rate | oscillation rad/s |")
    print("|---|---|---|---|---|---|")
    for r in results:
        print(f"| {r['speed']:g} | {r['axis']} | {r['learning_rate']:g} | "
              f"{r['learning_rate_margin']:.2f} | {r['critical_learning_rate']:.1f} | "
              f"{r['oscillation_rad_s']:.1f} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
