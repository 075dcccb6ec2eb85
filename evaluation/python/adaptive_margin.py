"""How far the adaptive element's learning rate is from destabilizing the closed loop, from
the FMUs' FMI interfaces only.

The weight update W' = -Gamma sigma r, r = e^T P b, acts as an integrator from the tracking
errors e = [y_r - y, y_r' - rate, y_r'' - acceleration] of each axis to its pseudo-control
correction nu_ad. Its gains g = d(nu_ad')/de are measured on nnrfc.fmu itself: from zero
weights, one doStep of h with one error component set (the reference model at trim, the
measured attitude, rate or acceleration moved by a small amount), nu_ad after the step over h;
the FMU state is restored between probes (g = -Gamma sigma.sigma P b). Then, with the other
terms fixed (reference at trim, network slopes zero), the loop is

    nu_ad = (1/s) g . e,   e = -[y, y', y''](s),   delta = -nu_ad / (spring control)

through the closed loop of heli.fmu (linearized through Model Exchange) and nnrfc.fmu's
static law (directional derivatives), with the 30 ms sampled-data delay (loop_specs.py).
Its gain margin is the factor by which the learning rate can grow before the loop loses
stability, at the frequency where it would oscillate.

Usage: python adaptive_margin.py HELI_FMU NNRFC_FMU [--speeds 0 10 20] [--json OUT]
"""

import argparse
import json

import control as ct
import numpy as np
import loop_specs as ls

H = 0.02
PROBE = 1e-4
AXES = {
    # axis: (cyclic index, [attitude, rate, acceleration] inputs, spring, control, nu_ad output)
    "pitch": (0, ["theta", "q", "q_dot"], "M_a1", "A_lon", "nu_ad.pitch"),
    "roll": (1, ["phi", "p", "p_dot"], "L_b1", "B_lat", "nu_ad.roll"),
}


def update_gains(nnrfc, speed, y0):
    """Per axis, g = d(nu_ad')/d(e) (rad/s^3 per s per unit error), and the model in use."""
    s = ls.controller_at_trim(nnrfc, speed, y0, "gain")
    inputs = [nnrfc.vr[k] for k in ls.MEASURED]
    model = {k: s.getReal([nnrfc.vr["model." + k]])[0] for k in ls.DERIVATIVES}
    learning_rate = {a: s.getReal([nnrfc.vr[a + ".learning_rate"]])[0] for a in ("roll", "pitch")}
    start = s.getFMUstate()
    gains = {}
    for axis, (_, names, *_rest, out) in AXES.items():
        g = []
        for name in names:
            s.setFMUstate(start)
            y = np.array(y0, dtype=float)
            y[ls.MEASURED.index(name)] += PROBE
            s.setReal(inputs, list(y))
            s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
            nu = s.getReal([nnrfc.vr[out]])[0]
            # The measurement moved by +PROBE is an error of -PROBE.
            g.append(-nu / (H * PROBE))
        gains[axis] = np.array(g)
    s.freeFMUstate(start)
    s.terminate()
    s.freeInstance()
    return gains, model, learning_rate


def margins(heli_path, nnrfc_path, speeds):
    heli, nnrfc = ls.Fmu(heli_path), ls.Fmu(nnrfc_path)
    results = []
    try:
        for speed in speeds:
            A, B, C, D, y0 = ls.plant_linearization(heli, speed)
            K, _ = ls.controller_gain(nnrfc, speed, y0)
            gains, model, learning_rate = update_gains(nnrfc, speed, y0)
            plant = ct.series(ls.pade_delay(2), ct.ss(A, B, C, D))
            closed = ct.feedback(plant, K, sign=1)
            for axis, (i, names, spring, control, _) in AXES.items():
                rows = [ls.MEASURED.index(n) for n in names]
                to_errors = ct.ss(closed.A, closed.B[:, [i]], closed.C[rows, :],
                                  closed.D[rows][:, [i]])
                # delta = -nu_ad/(S C); nu_ad = (1/s) g.e; e = -y: delta feeds back on itself
                # through g.T_y / (s S C), so the return ratio of the negative-feedback
                # convention is L = -g.T_y / (s S C).
                gain = ct.ss([], [], [], [(-gains[axis]).tolist()])
                loop = gain * to_errors * ct.tf([1.0 / (model[spring] * model[control])], [1, 0])
                gm, _, _, wpc, _, _ = ct.stability_margins(loop)
                results.append({
                    "speed": speed, "axis": axis, "learning_rate": learning_rate[axis],
                    "update_gains": gains[axis].tolist(),
                    "learning_rate_margin": float(gm),
                    "critical_learning_rate": float(gm * learning_rate[axis]),
                    "oscillation_rad_s": float(wpc),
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
