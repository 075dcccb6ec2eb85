"""The loop of the shipped controller with its adaptive element in it, from the FMUs' FMI
interfaces only: heli.fmu linearized through Model Exchange at the trim of each speed,
nnrfc.fmu's static law through fmi2GetDirectionalDerivative, and the adaptive element
linearized as a dynamic path: its weight update and the trained network's slopes.

The update W' = -Gamma (sigma e^T P b + kappa |e| W) moves the network's output nu_net at
d(nu_net)/dt = g . e, e = [y_r - y, y_r' - y', y_r'' - y''] per axis. With trained weights
nu_net also moves at once with its inputs: the measured attitude, rates and flapping
(slopes S_m, read from nnrfc.fmu's nu_ad_network output at moved inputs, no step) and the
cyclic it applied over the previous step (S_u, from one doStep with the excitation input
moved, which moves nothing else the step reads). g is measured on nnrfc.fmu by central
differences of one doStep from the analysed state, less those slopes (so the
e-modification's |e| term, even in e, cancels). An earlier version counted the slopes as
update gain (a static term integrated every step) and read the trained states' margins
low by up to 11 deg against the sweep from the same flights. The applied correction is
nu_net through the first-order low-pass of adaptive_bandwidth (if set) and enters the
cyclic as -nu / (spring control) (the inversion's own division).

The loop is analysed as the 50 Hz co-simulation runs it, in discrete time: the plant held
over each step (ZOH), the controller's output applied one step after the measurements it
came from (Jacobi), and the update and the filter in the discrete form nnrfc.fmu steps them
(`controller_model`). A continuous model with a 30 ms Pade delay at the plant input puts
the update path behind the whole delay; in the FMU the update takes the present sample and
the filter the updated output, about 20 ms earlier, and that model gave the shipped roll
loop 5.7 dB where the broken-loop sweep through cosim measures 10.3 dB. Each loop is broken
at its actuator with the other closed: gain (upper and lower) and phase margins, crossover
and disk margin from the frequency response up to the Nyquist frequency (python-control),
and the closed loop's eigenvalues as rates ln|z|/H.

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


def network_outputs(s, nnrfc):
    """nu_net [pitch, roll] at the present inputs (nnrfc.fmu evaluates it without a step)."""
    return np.array(s.getReal([nnrfc.vr[AXES[a][4]] for a in AXES]))


def network_slopes(s, nnrfc, y0):
    """The trained network's slopes at the analysed state: S_m = d(nu_net)/d(MEASURED) by
    central differences of the output at the present inputs, and S_u = d(nu_net)/d(cyclic
    applied over the previous step), the network's last two inputs, by one doStep with
    each excitation input moved (it moves the applied cyclic and nothing else the step
    reads) and the output read after it. Rows [pitch, roll]; S_u columns CYCLIC order."""
    inputs = [nnrfc.vr[k] for k in ls.MEASURED]
    t = s.getRealStatus(2)
    S_m = np.zeros((2, len(ls.MEASURED)))
    for j in range(len(ls.MEASURED)):
        after = []
        for sign in (1.0, -1.0):
            y = np.array(y0, dtype=float)
            y[j] += sign * PROBE
            s.setReal(inputs, list(y))
            after.append(network_outputs(s, nnrfc))
        S_m[:, j] = (after[0] - after[1]) / (2.0 * PROBE)
    s.setReal(inputs, list(y0))
    start = s.getFMUstate()
    S_u = np.zeros((2, 2))
    excitation = [nnrfc.vr["excitation.lon"], nnrfc.vr["excitation.lat"]]
    for j in range(2):
        after = []
        for sign in (1.0, -1.0):
            s.setFMUstate(start)
            x = [0.0, 0.0]
            x[j] = sign * PROBE
            s.setReal(excitation, x)
            s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            s.setReal(excitation, [0.0, 0.0])
            after.append(network_outputs(s, nnrfc))
        S_u[:, j] = (after[0] - after[1]) / (2.0 * PROBE)
    s.setFMUstate(start)
    s.freeFMUstate(start)
    return S_m, S_u


def update_gains(s, nnrfc, y0, K, S_m, S_u):
    """Per axis, g = d(nu_net')/de, the weight update's own part: the change of nu_net over
    one doStep with one measurement moved (central differences), less what the network's
    slopes give at once (S_m for the measurement, S_u for the applied cyclic it moves by K)."""
    inputs = [nnrfc.vr[k] for k in ls.MEASURED]
    t = s.getRealStatus(2)  # fmi2LastSuccessfulTime: the time of the analysed state
    start = s.getFMUstate()
    gains = {}
    for k, (axis, (_, rows, _, _, out)) in enumerate(AXES.items()):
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
            moved = (after[0] - after[1]) / (2.0 * PROBE)
            static = S_m[k, row] + S_u[k] @ K[:, row]
            # The measurement moved by +PROBE is an error of -PROBE.
            g.append(-(moved - static) / H)
        gains[axis] = np.array(g)
    s.setFMUstate(start)
    s.setReal(inputs, list(y0))
    s.freeFMUstate(start)
    return gains


def controller_model(s, nnrfc, y0, gain_scale=None):
    """`controller_system` of what `measure_controller` measures at the state of `s`."""
    measured = measure_controller(s, nnrfc, y0)
    return (controller_system(measured, gain_scale), measured["K"], measured["gains"],
            measured["model"], measured["bandwidth"], measured["slopes"])


def controller_system(measured, gain_scale=None):
    """The controller as the co-simulation runs it: a discrete-time system at the step H from
    the MEASURED outputs y_k (read at t_k) and the cyclic u_k the plant holds over
    [t_k, t_k+1] to the controller's part c of the next cyclic (u_k+1 = c_k+1 plus what is
    injected at the break). `gain_scale` (axis -> factor) multiplies that axis's measured
    update gains, as a learning rate that many times the FMU's would.

    Per step k of nnrfc.fmu, with e = -y(rows), the update gain g, the network's slopes S_m
    (measurements) and S_u (the cyclic it applied over the previous step, p_k), the
    filter's a = 1 - exp(-w H), the filtered correction f_k at the start of the step:
      n[k+1]  = n[k] + H g.e_k                       (the weights' part, present sample)
      nu_k    = n[k+1] + S_m y_k + S_u p_k           (the network at the updated weights)
      f[k+1]  = (1-a) f[k] + a nu_k                  (exact discretization)
      c[k+1]  = K y_k + f[k+1] / (-spring control)   (the outputs read after the step)
      p_k     = u_k - (f_k - f_k-1) / (-spring control)
    p_k is what the step before output while it ran (with f_k-1): the plant's u_k less the
    filter's last increment. Without the low-pass (a = 1) the slopes act at once and are in
    K (the directional derivatives), so S_m is not counted again.
    """
    K, model, bandwidth = measured["K"], measured["model"], measured["bandwidth"]
    S_m, S_u = measured["S_m"], measured["S_u"]
    n_y = len(ls.MEASURED)
    if bandwidth <= 0.0:
        S_m = np.zeros((2, n_y))
    gains = measured["gains"]
    gains = {a: g * (gain_scale or {}).get(a, 1.0) for a, g in gains.items()}
    G = np.zeros((2, n_y))   # nu_net increments per H, rows [pitch, roll]
    Cm = np.zeros((2, 2))    # f -> cyclic [delta_lon, delta_lat]
    for k, (axis, (cyclic, rows, spring, control, _)) in enumerate(AXES.items()):
        for g, row in zip(gains[axis], rows):
            G[k, row] = -g
        Cm[cyclic, k] = -1.0 / (model[spring] * model[control])
    a = 1.0 - np.exp(-bandwidth * H) if bandwidth > 0.0 else 1.0
    I2, Z2 = np.eye(2), np.zeros((2, 2))
    # nu_k = n_k + (H G + S_m) y_k + S_u u_k - S_u Cm f_k + S_u Cm fprev_k
    Y = H * G + S_m
    SC = S_u @ Cm
    # state [n, f, fprev, c]; input [y, u]
    A = np.block([
        [I2, Z2, Z2, Z2],
        [a * I2, (1 - a) * I2 - a * SC, a * SC, Z2],
        [Z2, I2, Z2, Z2],
        [Cm @ (a * I2), Cm @ ((1 - a) * I2 - a * SC), a * Cm @ SC, Z2],
    ])
    B = np.block([
        [H * G, Z2],
        [a * Y, a * S_u],
        [np.zeros((2, n_y)), Z2],
        [K + a * Cm @ Y, a * Cm @ S_u],
    ])
    C = np.hstack([Z2, Z2, Z2, I2])
    controller = ct.ss(A, B, C, np.zeros((2, n_y + 2)), H)
    return controller


def measure_controller(s, nnrfc, y0):
    """What `controller_system` is built from, measured on nnrfc.fmu at the state of `s`: the
    static law K (directional derivatives), the model in use, the low-pass bandwidth, the
    update gains and the network's slopes S_m and S_u (zero without adaptation)."""
    unknowns = [nnrfc.vr[k] for k in ls.CYCLIC]
    K = np.zeros((2, len(ls.MEASURED)))
    for j, name in enumerate(ls.MEASURED):
        K[:, j] = s.getDirectionalDerivative(unknowns, [nnrfc.vr[name]], [1.0])
    model = {k: s.getReal([nnrfc.vr["model." + k]])[0] for k in ls.DERIVATIVES}
    adaptation = s.getBoolean([nnrfc.vr["adaptation"]])[0]
    bandwidth = s.getReal([nnrfc.vr["adaptive_bandwidth"]])[0]
    n_y = len(ls.MEASURED)
    if adaptation:
        S_m, S_u = network_slopes(s, nnrfc, y0)
        gains = update_gains(s, nnrfc, y0, K, S_m, S_u)
    else:
        S_m, S_u = np.zeros((2, n_y)), np.zeros((2, 2))
        gains = {a: np.zeros(3) for a in AXES}
    return {"K": K, "model": model, "bandwidth": bandwidth, "gains": gains, "S_m": S_m,
            "S_u": S_u, "slopes": {"measured": S_m.tolist(), "cyclic": S_u.tolist()}}


# Frequencies of the margins, up to just below the Nyquist frequency of the 50 Hz loop.
OMEGA = np.logspace(-2, np.log10(0.999 * np.pi / H), 4000)


def frequency_margins(loop):
    """Gain margins (upper, lower), phase margin and crossover from the loop's response on
    OMEGA (a discrete loop of this order is beyond python-control's polynomial margins)."""
    response = ct.frd(loop, OMEGA)
    _, pm, _, _, wgc, _ = ct.stability_margins(response)
    return ls.gain_margins(response), pm, wgc


def sampled_plant(plant):
    """The plant held over each step (ZOH) with its input passed through beside its outputs:
    outputs [MEASURED, cyclic], the inputs `controller_model` takes."""
    d = ct.c2d(plant, H, method="zoh")
    n_u = d.B.shape[1]
    return ct.ss(d.A, d.B, np.vstack([d.C, np.zeros((n_u, d.A.shape[0]))]),
                 np.vstack([d.D, np.eye(n_u)]), H)


def closed_loop_eigenvalues(plant_d, controller):
    """Eigenvalues of the sampled-data closed loop as continuous-time rates ln|z|/H + j arg z/H
    (the plant as `sampled_plant` gives it)."""
    closed = ct.feedback(plant_d, controller, sign=1)
    z = np.linalg.eigvals(closed.A)
    return np.log(np.maximum(np.abs(z), 1e-300)) / H + 1j * np.angle(z) / H


def analyse(plant, controller):
    """Eigenvalues of the sampled-data closed loop (as continuous-time rates, ln|z|/H) and
    per-axis margins at the actuator breaks: plant held over each step (ZOH), controller as
    `controller_model` gives it."""
    plant_d = sampled_plant(plant)
    eig = closed_loop_eigenvalues(plant_d, controller)
    axes = {}
    for axis, i in (("pitch", 0), ("roll", 1)):
        other = 1 - i
        keep_other = np.zeros((2, 2)); keep_other[other, other] = 1.0
        c_other = ct.series(controller, ct.ss([], [], [], keep_other, H))
        go = ct.feedback(plant_d, c_other, sign=1)
        pick = np.zeros((1, 2)); pick[0, i] = 1.0
        loop = -ct.series(ct.ss(go.A, go.B[:, [i]], go.C, go.D[:, [i]], H),
                          ct.series(controller, ct.ss([], [], [], pick, H)))
        gm, pm, wgc = frequency_margins(loop)
        disk = ct.disk_margins(loop, OMEGA)
        axes[axis] = {
            **gm,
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
            controller, K, gains, model, bandwidth, slopes = controller_model(s, nnrfc, y0)
            s.terminate(); s.freeInstance()
            eig, axes = analyse(ct.ss(A, B, C, D), controller)
            results.append({
                "speed": speed, "state": case.get("label") or snapshot or "trim, zero weights",
                "plant": case.get("plant", {}),
                "adaptive_bandwidth": bandwidth, "update_gains": {a: g.tolist() for a, g in gains.items()},
                "network_slopes": slopes,
                "model": model, "max_real_eigenvalue": float(np.max(eig.real)), **axes,
            })
    finally:
        heli.close(); nnrfc.close()
    return results


def meets(r, zero_tol=1e-6):
    ok = r["max_real_eigenvalue"] <= zero_tol
    for axis in ("roll", "pitch"):
        a = r[axis]
        ok &= ls.margins_met(a)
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
