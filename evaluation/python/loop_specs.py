"""The attitude-control specifications of thesis 5.3 checked through the FMUs' FMI interfaces
only: heli.fmu linearized through Model Exchange (central differences of fmi2GetDerivatives
and of its outputs at the trim state), nnrfc.fmu through fmi2GetDirectionalDerivative at
the trim inputs, the loop built and analysed with python-control.

For each flight condition and each derivative source (a priori; estimated), it reports the
closed-loop eigenvalues and, at the roll (delta_lat) and pitch (delta_lon) loop breaks,
one loop broken at a time with the other closed, the gain margin, phase margin and
gain-crossover frequency; both for the continuous loop and with the sampled-data delay of
the 50 Hz co-simulation (one communication step through the Jacobi exchange plus half a
step of zero-order hold, 30 ms, as a 5th-order Pade approximant).

Usage: python loop_specs.py HELI_FMU NNRFC_FMU [--speeds 0 10 20] [--json OUT]
"""

import argparse
import ctypes
import json
import shutil
import sys

import control as ct
import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave

MEASURED = ["phi", "theta", "p", "q", "a1", "b1", "p_dot", "q_dot"]
CYCLIC = ["delta_lon", "delta_lat"]
DERIVATIVES = ["L_b1", "M_a1", "A_a1", "B_b1", "A_lon", "B_lat"]
DELAY = 0.03


class Fmu:
    """An extracted FMU and its variables by name."""

    def __init__(self, path):
        self.md = read_model_description(path)
        self.dir = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.identifier = (self.md.modelExchange or self.md.coSimulation).modelIdentifier

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def set(self, instance, values):
        """Sets name -> value on `instance`, each by its declared type (Boolean from 0/1)."""
        types = {v.name: v.type for v in self.md.modelVariables}
        for name, value in values.items():
            if types[name] == "Boolean":
                instance.setBoolean([self.vr[name]], [bool(value)])
            elif types[name] in ("Integer", "Enumeration"):
                instance.setInteger([self.vr[name]], [int(value)])
            else:
                instance.setReal([self.vr[name]], [float(value)])


def plant_linearization(heli, speed, plant=None):
    """A, B (cyclic inputs), C (MEASURED outputs), D, and the trim outputs, from Model
    Exchange at the trim of `speed` (m/s); `plant` (name -> value: physical parameters,
    fault inputs) set before initialization, so the plant trims as it is."""
    m = FMU2Model(guid=heli.md.guid, unzipDirectory=heli.dir,
                  modelIdentifier=heli.md.modelExchange.modelIdentifier, instanceName="lin")
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    heli.set(m, {"trim_speed": float(speed), **(plant or {})})
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    n = heli.md.numberOfContinuousStates
    P = ctypes.POINTER(ctypes.c_double)
    x0 = np.zeros(n)
    m.getContinuousStates(x0.ctypes.data_as(P), n)
    nominal = np.zeros(n)
    m.getNominalsOfContinuousStates(nominal.ctypes.data_as(P), n)
    out_vr = [heli.vr[k] for k in MEASURED]
    in_vr = [heli.vr[k] for k in CYCLIC]

    def evaluate(x, u):
        m.setContinuousStates(x.ctypes.data_as(P), n)
        m.setReal(in_vr, list(u))
        dx = np.zeros(n)
        m.getDerivatives(dx.ctypes.data_as(P), n)
        y = np.array(m.getReal(out_vr))
        return dx, y

    u0 = np.zeros(2)
    _, y0 = evaluate(x0, u0)
    A = np.zeros((n, n)); C = np.zeros((len(MEASURED), n))
    for j in range(n):
        h = 1e-6 * max(abs(nominal[j]), abs(x0[j]), 1e-3)
        xp = x0.copy(); xp[j] += h
        xm = x0.copy(); xm[j] -= h
        (fp, yp), (fm, ym) = evaluate(xp, u0), evaluate(xm, u0)
        A[:, j] = (fp - fm) / (2 * h)
        C[:, j] = (yp - ym) / (2 * h)
    B = np.zeros((n, 2)); D = np.zeros((len(MEASURED), 2))
    for j in range(2):
        h = 1e-6
        up = u0.copy(); up[j] += h
        um = u0.copy(); um[j] -= h
        (fp, yp), (fm, ym) = evaluate(x0, up), evaluate(x0, um)
        B[:, j] = (fp - fm) / (2 * h)
        D[:, j] = (yp - ym) / (2 * h)
    evaluate(x0, u0)
    m.terminate()
    m.freeInstance()
    return A, B, C, D, y0


def controller_at_trim(nnrfc, speed, y0, name, parameters=None):
    """An initialized nnrfc.fmu slave trimmed at `speed` with the trim outputs `y0` as its
    measurements; `parameters` (name -> value) set before initialization."""
    s = FMU2Slave(guid=nnrfc.md.guid, unzipDirectory=nnrfc.dir,
                  modelIdentifier=nnrfc.identifier, instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    nnrfc.set(s, {"trim_speed": float(speed), **(parameters or {})})
    s.enterInitializationMode()
    s.exitInitializationMode()
    s.setReal([nnrfc.vr[k] for k in MEASURED], list(y0))
    return s


def controller_gain(nnrfc, speed, y0, estimates=None):
    """K = d(delta_lon, delta_lat)/d(MEASURED) of nnrfc.fmu at the trim outputs `y0`, from
    fmi2GetDirectionalDerivative; with `estimates` (name -> value) fed as valid estimates
    and taken (estimate_tau 0) by one step first."""
    s = controller_at_trim(nnrfc, speed, y0, "ctl", {"estimate_tau": 0.0})
    model = {k: s.getReal([nnrfc.vr["apriori." + k]])[0] for k in DERIVATIVES}
    if estimates is not None:
        s.setReal([nnrfc.vr[k] for k in DERIVATIVES], [estimates[k] for k in DERIVATIVES])
        s.setBoolean([nnrfc.vr[k + ".ok"] for k in DERIVATIVES], [True] * len(DERIVATIVES))
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
        model = {k: s.getReal([nnrfc.vr["model." + k]])[0] for k in DERIVATIVES}
    unknowns = [nnrfc.vr[k] for k in CYCLIC]
    K = np.zeros((2, len(MEASURED)))
    for j, name in enumerate(MEASURED):
        K[:, j] = s.getDirectionalDerivative(unknowns, [nnrfc.vr[name]], [1.0])
    s.terminate()
    s.freeInstance()
    return K, model


def pade_delay(n_inputs):
    num, den = ct.pade(DELAY, 5)
    d = ct.ss(ct.tf(num, den))
    return ct.append(*([d] * n_inputs)) if n_inputs > 1 else d


def gain_margins(loop):
    """Upper and lower gain margins (dB) of a loop transfer, with their phase crossovers.

    python-control's `stability_margins` returns the -180 deg crossing closest to 0 dB in
    either direction; a loop that integrates twice at low frequency crosses there with
    |L| >> 1, which bounds a gain reduction, not a gain increase. The +-6 dB requirement
    (MIL-F-9490D 3.1.3.6) asks for both: upper >= 6 dB, lower <= -6 dB. None: no crossing.
    """
    gms, _, _, wpcs, _, _ = ct.stability_margins(loop, returnall=True)
    crossings = [(g, w) for g, w in zip(np.atleast_1d(gms), np.atleast_1d(wpcs)) if np.isfinite(g) and g > 0]
    upper = [(g, w) for g, w in crossings if g >= 1]
    lower = [(g, w) for g, w in crossings if g < 1]
    up = min(upper) if upper else None
    low = max(lower) if lower else None
    return {
        "gain_margin_db": float(20 * np.log10(up[0])) if up else float("inf"),
        "phase_crossover_rad_s": float(up[1]) if up else None,
        "lower_gain_margin_db": float(20 * np.log10(low[0])) if low else None,
        "lower_phase_crossover_rad_s": float(low[1]) if low else None,
    }


def margins_met(a):
    """The loop specifications on one axis's margins: upper GM >= 6 dB, lower GM <= -6 dB,
    PM >= 45 deg, crossover <= 10 rad/s."""
    lower = a.get("lower_gain_margin_db")
    return (a["gain_margin_db"] >= 6.0 and (lower is None or lower <= -6.0)
            and a["phase_margin_deg"] >= 45.0 and a["crossover_rad_s"] <= 10.0)


def analyse(A, B, C, D, K, delay):
    """Closed-loop eigenvalues and per-axis margins (one loop broken at the actuator)."""
    plant = ct.ss(A, B, C, D)
    if delay:
        plant = ct.series(pade_delay(2), plant)
    Kss = np.asarray(K)
    # u = K y: positive feedback of the static gain.
    closed = ct.feedback(plant, Kss, sign=1)
    eig = np.linalg.eigvals(closed.A)
    axes = {}
    for axis, i in (("pitch", 0), ("roll", 1)):
        other = 1 - i
        # The other loop closed, this one broken at its actuator input.
        Ko = np.zeros_like(Kss); Ko[other] = Kss[other]
        go = ct.feedback(plant, Ko, sign=1)
        loop = ct.ss(go.A, go.B[:, [i]], -Kss[[i]] @ go.C, -Kss[[i]] @ go.D[:, [i]])
        _, pm, _, _, wgc, _ = ct.stability_margins(loop)
        axes[axis] = {
            **gain_margins(loop),
            "phase_margin_deg": float(pm),
            "crossover_rad_s": float(wgc),
        }
    return eig, axes


def check(heli_path, nnrfc_path, speeds, estimates_by_speed=None):
    heli, nnrfc = Fmu(heli_path), Fmu(nnrfc_path)
    results = []
    try:
        for speed in speeds:
            A, B, C, D, y0 = plant_linearization(heli, speed)
            sources = [("a priori", None)]
            if estimates_by_speed and speed in estimates_by_speed:
                sources.append(("estimated", estimates_by_speed[speed]))
            for label, est in sources:
                K, model = controller_gain(nnrfc, speed, y0, est)
                for delay in (False, True):
                    eig, axes = analyse(A, B, C, D, K, delay)
                    results.append({
                        "speed": speed, "derivatives": label, "delay_s": DELAY if delay else 0.0,
                        "model": model,
                        "max_real_eigenvalue": float(np.max(eig.real)),
                        "eigenvalues": [[float(e.real), float(e.imag)] for e in eig],
                        **axes,
                    })
    finally:
        heli.close(); nnrfc.close()
    return results


def meets(r, zero_tol=1e-6):
    ok = r["max_real_eigenvalue"] <= zero_tol
    for axis in ("roll", "pitch"):
        a = r[axis]
        ok &= margins_met(a)
    return bool(ok)


def table(results):
    lines = ["| speed | derivatives | delay | max Re(λ) | roll GM dB | roll PM ° | roll ωc | pitch GM dB | pitch PM ° | pitch ωc | specs |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in results:
        ro, pi = r["roll"], r["pitch"]
        lines.append(f"| {r['speed']:g} m/s | {r['derivatives']} | {r['delay_s']*1000:.0f} ms | {r['max_real_eigenvalue']:.2e} | "
                     f"{ro['gain_margin_db']:.1f} | {ro['phase_margin_deg']:.1f} | {ro['crossover_rad_s']:.2f} | "
                     f"{pi['gain_margin_db']:.1f} | {pi['phase_margin_deg']:.1f} | {pi['crossover_rad_s']:.2f} | "
                     f"{'met' if meets(r) else 'NOT met'} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("heli"); ap.add_argument("nnrfc")
    ap.add_argument("--speeds", type=float, nargs="+", default=[0.0, 10.0, 20.0])
    ap.add_argument("--estimates", help="JSON {speed: {derivative: value}} from a closed-loop run")
    ap.add_argument("--json")
    a = ap.parse_args()
    est = None
    if a.estimates:
        est = {float(k): v for k, v in json.load(open(a.estimates)).items()}
    res = check(a.heli, a.nnrfc, a.speeds, est)
    print(table(res))
    if a.json:
        json.dump(res, open(a.json, "w"), indent=1)
    return 0 if all(meets(r) for r in res) else 1


if __name__ == "__main__":
    sys.exit(main())
