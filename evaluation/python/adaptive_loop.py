"""The loop of the shipped controller with its adaptive element in it, from the FMUs' FMI
interfaces only: heli.fmu linearized through Model Exchange at the trim of each speed,
nnrfc.fmu's static law through fmi2GetDirectionalDerivative (the network's slope at its
present weights included), and the weight update linearized as a dynamic path.

The update W' = -Gamma (sigma e^T P b + kappa |e| W) drives the network's output nu_net with
d(nu_net)/dt = g . e, e = [y_r - y, y_r' - y', y_r'' - y''] per axis; g is measured on
nnrfc.fmu itself by central differences of one doStep from the analysed state (so the
e-modification's |e| term, even in e, cancels), with the weights of that state. The applied
correction is nu_net through the first-order low-pass of adaptive_bandwidth (if set) and
enters the cyclic as -nu / (spring control) (the inversion's own division). With the 30 ms
sampled-data delay of the 50 Hz co-simulation (a 5th-order Pade at the plant input), each
loop is broken at its actuator with the other closed: gain and phase margins, crossover,
disk margin (python-control), and the closed loop's eigenvalues.

The state analysed is nnrfc.fmu at trim with zero weights, or an FMU state saved by cosim's
[snapshots] during a flight (weights trained, before and after a fault); the plant is
linearized at its trim either way, as it is in that flight (faults and physical parameters
given per case).

Usage: python adaptive_loop.py HELI_FMU NNRFC_FMU [--speeds 0 10 20]
           [--snapshot SPEED=FILE ...] [--set NAME=VALUE ...] [--cases FILE] [--json OUT]

--cases FILE: a JSON list of {"label", "speed", "snapshot" (a .fmustate file, or null for
trim with zero weights), "plant" (heli.fmu name -> value), "controller" (nnrfc.fmu name ->
value, trim states only)}.
"""

import argparse
import json
import sys

import control as ct
import numpy as np

import loop_specs as ls

H = 0.02
PROBE = 1e-4
# axis: (cyclic index, MEASURED rows of [attitude, rate, acceleration], spring, control,
#        network output)
AXES = {
    "pitch": (0, [1, 3, 7], "M_a1", "A_lon", "nu_ad_network.pitch"),
    "roll": (1, [0, 2, 6], "L_b1", "B_lat", "nu_ad_network.roll"),
}


def controller_state(nnrfc, speed, y0, snapshot, settings):
    """An nnrfc.fmu slave at the state to analyse, its measurements at the trim outputs."""
    s = ls.controller_at_trim(nnrfc, speed, y0, "adaptive", settings)
    if snapshot:
        with open(snapshot, "rb") as f:
            state = s.deSerializeFMUstate(f.read())
        s.setFMUstate(state)
        s.freeFMUstate(state)
        s.setReal([nnrfc.vr[k] for k in ls.MEASURED], list(y0))
    return s


def update_gains(s, nnrfc, y0):
    """Per axis, g = d(nu_net')/de from central differences of one doStep."""
    inputs = [nnrfc.vr[k] for k in ls.MEASURED]
    t = s.getRealStatus(2)  # fmi2LastSuccessfulTime: the time of the analysed state
    start = s.getFMUstate()
    gains = {}
    for axis, (_, rows, _, _, out) in AXES.items():
        g = []
        for row in rows:
            after = []
            for sign in (1.0, -1.0):
                s.setFMUstate(start)
                y = np.array(y0, dtype=float)
                y[row] += sign * PROBE
                s.setReal(inputs, list(y))
                s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
                after.append(s.getReal([nnrfc.vr[out]])[0])
            # The measurement moved by +PROBE is an error of -PROBE.
            g.append(-(after[0] - after[1]) / (2.0 * PROBE * H))
        gains[axis] = np.array(g)
    s.setFMUstate(start)
    s.setReal(inputs, list(y0))
    s.freeFMUstate(start)
    return gains


def controller_model(s, nnrfc, y0):
    """The controller as a state-space system from MEASURED to [delta_lon, delta_lat]."""
    unknowns = [nnrfc.vr[k] for k in ls.CYCLIC]
    K = np.zeros((2, len(ls.MEASURED)))
    for j, name in enumerate(ls.MEASURED):
        K[:, j] = s.getDirectionalDerivative(unknowns, [nnrfc.vr[name]], [1.0])
    model = {k: s.getReal([nnrfc.vr["model." + k]])[0] for k in ls.DERIVATIVES}
    adaptation = s.getBoolean([nnrfc.vr["adaptation"]])[0]
    bandwidth = s.getReal([nnrfc.vr["adaptive_bandwidth"]])[0]
    gains = update_gains(s, nnrfc, y0) if adaptation else {a: np.zeros(3) for a in AXES}
    n_y = len(ls.MEASURED)
    filtered = bandwidth > 0.0
    n_x = 4 if filtered else 2  # network integrators [pitch, roll], then their filters
    A = np.zeros((n_x, n_x)); B = np.zeros((n_x, n_y)); C = np.zeros((2, n_x))
    for k, (axis, (cyclic, rows, spring, control, _)) in enumerate(AXES.items()):
        # nu_net' = g . e = -g . y(rows)
        for g, row in zip(gains[axis], rows):
            B[k, row] = -g
        applied = k
        if filtered:
            applied = 2 + k
            A[applied, applied] = -bandwidth
            A[applied, k] = bandwidth
        C[cyclic, applied] = -1.0 / (model[spring] * model[control])
    return ct.ss(A, B, C, K), K, gains, model, bandwidth


def analyse(plant, controller):
    """Eigenvalues of the closed loop and per-axis margins at the actuator breaks."""
    delayed = ct.series(ls.pade_delay(2), plant)
    closed = ct.feedback(delayed, controller, sign=1)
    eig = np.linalg.eigvals(closed.A)
    axes = {}
    for axis, i in (("pitch", 0), ("roll", 1)):
        other = 1 - i
        keep_other = np.zeros((2, 2)); keep_other[other, other] = 1.0
        c_other = ct.series(controller, ct.ss([], [], [], keep_other))
        go = ct.feedback(delayed, c_other, sign=1)
        pick = np.zeros((1, 2)); pick[0, i] = 1.0
        loop = -ct.series(ct.ss(go.A, go.B[:, [i]], go.C, go.D[:, [i]]),
                          ct.series(controller, ct.ss([], [], [], pick)))
        gm, pm, _, wpc, wgc, _ = ct.stability_margins(loop)
        omega = np.logspace(-2, 3, 2000)
        disk = ct.disk_margins(loop, omega)
        axes[axis] = {
            "gain_margin_db": float(20 * np.log10(gm)) if np.isfinite(gm) and gm > 0 else float("inf"),
            "phase_margin_deg": float(pm),
            "crossover_rad_s": float(wgc),
            "disk_margin": float(disk[0]),
            "disk_gain_margin_db": float(20 * np.log10(disk[1])) if np.isfinite(disk[1]) else float("inf"),
            "disk_phase_margin_deg": float(disk[2]),
        }
    return eig, axes


def run(heli_path, nnrfc_path, cases):
    """Analyses each case (a dict as --cases describes)."""
    heli, nnrfc = ls.Fmu(heli_path), ls.Fmu(nnrfc_path)
    results = []
    try:
        for case in cases:
            speed, snapshot = case["speed"], case.get("snapshot")
            A, B, C, D, y0 = ls.plant_linearization(heli, speed, case.get("plant"))
            s = controller_state(nnrfc, speed, y0, snapshot, case.get("controller", {}))
            controller, K, gains, model, bandwidth = controller_model(s, nnrfc, y0)
            s.terminate(); s.freeInstance()
            eig, axes = analyse(ct.ss(A, B, C, D), controller)
            results.append({
                "speed": speed, "state": case.get("label") or snapshot or "trim, zero weights",
                "plant": case.get("plant", {}),
                "adaptive_bandwidth": bandwidth, "update_gains": {a: g.tolist() for a, g in gains.items()},
                "model": model, "max_real_eigenvalue": float(np.max(eig.real)), **axes,
            })
    finally:
        heli.close(); nnrfc.close()
    return results


def meets(r, zero_tol=1e-6):
    ok = r["max_real_eigenvalue"] <= zero_tol
    for axis in ("roll", "pitch"):
        a = r[axis]
        ok &= a["gain_margin_db"] >= 6.0 and a["phase_margin_deg"] >= 45.0 and a["crossover_rad_s"] <= 10.0
    return bool(ok)


def table(results):
    lines = ["| speed | state | max Re(λ) | roll GM dB | roll PM ° | roll ωc | roll disk | pitch GM dB | pitch PM ° | pitch ωc | pitch disk | specs |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in results:
        ro, pi = r["roll"], r["pitch"]
        lines.append(f"| {r['speed']:g} | {r['state']} | {r['max_real_eigenvalue']:.2e} | "
                     f"{ro['gain_margin_db']:.1f} | {ro['phase_margin_deg']:.1f} | {ro['crossover_rad_s']:.2f} | {ro['disk_margin']:.2f} | "
                     f"{pi['gain_margin_db']:.1f} | {pi['phase_margin_deg']:.1f} | {pi['crossover_rad_s']:.2f} | {pi['disk_margin']:.2f} | "
                     f"{'met' if meets(r) else 'NOT met'} |")
    return "\n".join(lines)


def finite_or_null(x):
    """x with every non-finite float (an infinite gain margin) as null: strict JSON."""
    if isinstance(x, dict):
        return {k: finite_or_null(v) for k, v in x.items()}
    if isinstance(x, list):
        return [finite_or_null(v) for v in x]
    if isinstance(x, float) and not np.isfinite(x):
        return None
    return x


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("heli"); ap.add_argument("nnrfc")
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.0, 10.0, 20.0])
    ap.add_argument("--snapshot", action="append", default=[], help="SPEED=FILE")
    ap.add_argument("--set", action="append", default=[], help="NAME=VALUE (trim states only)")
    ap.add_argument("--cases", help="JSON list of cases (replaces --speeds and --snapshot)")
    ap.add_argument("--json")
    a = ap.parse_args()
    settings = {}
    for kv in a.set:
        k, v = kv.split("=", 1)
        settings[k] = float(v)
    if a.cases:
        with open(a.cases) as f:
            cases = json.load(f)
    else:
        cases = [{"speed": s, "controller": settings} for s in a.speeds]
        for kv in a.snapshot:
            sp, path = kv.split("=", 1)
            cases.append({"speed": float(sp), "snapshot": path})
    res = run(a.heli, a.nnrfc, cases)
    print(table(res))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(finite_or_null(res), f, indent=1)
    return 0 if all(meets(r) for r in res) else 1


if __name__ == "__main__":
    sys.exit(main())
