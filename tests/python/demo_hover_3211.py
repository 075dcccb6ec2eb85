#!/usr/bin/env python3
"""Hover 3211 identification flight of the MIT X-Cell .60 FMU (heli.fmu), through FMPy.

At hover (trim_speed 0) the FMU trims itself; the flight then applies a 3211 multistep
(+A 3T, -A 2T, +A T, -A T, unit time T = 0.5 s) on the longitudinal cyclic, lateral
cyclic, collective and pedal in turn, each in a 10 s slot (2 s quiet, 3.5 s 3211, 4.5 s
quiet): 40 s of Co-Simulation at 50 Hz. The airframe is flown open loop, as the FMU's
bare-airframe identification data would be; nothing pulls it back to hover between
channels, so each 3211 starts from wherever the previous one left it (small amplitudes
keep the excursions moderate: about 12 deg of pitch after the longitudinal 3211).

Writes, in --out DIR:
  hover_3211.csv   time, the five control inputs, every sensed and truth output and the
                   other FMU outputs; header row of FMI variable names, SI units
                   (the inputs are the values held over [t, t + 0.02 s))
  hover_3211.png   one panel per channel (input and main responses as perturbations from
                   trim) plus rotor speed
  summary.json     what ran, the trim and reference derivatives read from the FMU, peak
                   responses per channel, seed

Usage (from the repository root):
  .venv/bin/python tests/python/demo_hover_3211.py --fmu target/fmu/heli.fmu --out out/demo
  .venv/bin/python tests/python/demo_hover_3211.py --noisy     # W20 = 7.6 m/s, 5 % noise
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from heli_inputs import CONTROLS, Multistep3211, held_value, input_table  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_FMU = Path("target/fmu/heli.fmu")
DEFAULT_OUT = Path("out/demo")

DT = 0.02  # 50 Hz
SLOT = 10.0  # s per channel
LEAD = 2.0  # quiet time before each 3211
UNIT_TIME = 0.5  # s
# rad. Cyclic is a rate command on this airframe (about 34 deg/s of pitch rate per deg
# of cyclic), so 0.004 rad (0.23 deg) over the 1.5 s first pulse already pitches ~12 deg.
AMPLITUDES = {"delta_lon": 0.004, "delta_lat": 0.004, "delta_col": 0.02, "delta_ped": 0.05}
NOISY_W20 = 7.6  # m/s, light turbulence
NOISY_SENSOR = 0.05  # thesis noisy case
DEFAULT_SEED = 2011

SENSED = ("u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot").split()
# main responses per channel: (output, label, factor to plot units, plot unit)
DEG = 180.0 / np.pi
RESPONSES = {
    "delta_lon": [("q", "q", DEG, "deg/s"), ("theta", "θ − θ_trim", DEG, "deg")],
    "delta_lat": [("p", "p", DEG, "deg/s"), ("phi", "φ − φ_trim", DEG, "deg")],
    "delta_col": [("w", "w", 1.0, "m/s"), ("az", "az", 1.0, "m/s²")],
    "delta_ped": [("r", "r", DEG, "deg/s")],
}
TITLES = {"delta_lon": "longitudinal cyclic", "delta_lat": "lateral cyclic",
          "delta_col": "collective", "delta_ped": "pedal"}


def schedule() -> list[Multistep3211]:
    return [
        Multistep3211(channel, amplitude, UNIT_TIME, k * SLOT + LEAD)
        for k, (channel, amplitude) in enumerate(AMPLITUDES.items())
    ]


def resolve(path: Path | None, default: Path) -> Path:
    """User paths are relative to the working directory, defaults to the repository root."""
    return (path if path is not None else REPO_ROOT / default).resolve()


def simulate(fmu: Path, noisy: bool, seed: int):
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(fmu))
    maneuvers = schedule()
    stop = SLOT * len(maneuvers)
    start_values = {"trim_speed": 0.0}
    if noisy:
        start_values.update(turbulence_W20=NOISY_W20, sensor_noise=NOISY_SENSOR, seed=seed)
    outputs = [v.name for v in md.modelVariables if v.causality in ("output", "calculatedParameter")]
    result = simulate_fmu(
        str(fmu), model_description=md, fmi_type="CoSimulation", start_time=0.0, stop_time=stop,
        output_interval=DT, start_values=start_values,
        input=input_table(md, maneuvers, stop), output=outputs,
    )
    return md, maneuvers, start_values, result


def csv_columns(md) -> list[str]:
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    truth = [f"truth.{n}" for n in SENSED]
    rest = [n for n in outputs if n not in SENSED and n not in truth]
    return ["time", *CONTROLS, *SENSED, *truth, *rest]


def input_columns(maneuvers, time) -> dict[str, np.ndarray]:
    columns = {c: np.zeros_like(time) for c in CONTROLS}
    for m in maneuvers:
        columns[m.channel] = held_value(m, time)
    return columns


def write_csv(path: Path, md, maneuvers, result) -> list[str]:
    names = csv_columns(md)
    inputs = input_columns(maneuvers, result["time"])
    data = np.column_stack([inputs[n] if n in inputs else result[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.17g")
    return names


def peaks(maneuvers, result) -> dict:
    """Extremes of the main responses (truth and sensed) in each channel's slot.

    Perturbations from the value at the 3211 start (the airframe is not back at trim
    after the previous channel), over the 3211 start to the slot end.
    """
    t = result["time"]
    summary = {}
    for m in maneuvers:
        window = (t >= m.start - 1e-9) & (t < m.start - LEAD + SLOT - 1e-9)
        i0 = int(np.flatnonzero(window)[0])
        first = (t > m.start + 1e-9) & (t <= m.first_pulse_end + 1e-9)
        responses = {}
        for name in [n for n, *_ in RESPONSES[m.channel]] + ["Omega"]:
            columns = {"truth": f"truth.{name}", "sensed": name} if name in SENSED else {"truth": name}
            entry = {}
            for kind, column in columns.items():
                x = result[column] - result[column][i0]
                xw, tw = x[window], t[window]
                entry[kind] = {"max": float(xw.max()), "t_max_s": round(float(tw[xw.argmax()]), 6),
                               "min": float(xw.min()), "t_min_s": round(float(tw[xw.argmin()]), 6)}
            xt = result[columns["truth"]] - result[columns["truth"]][i0]
            entry["first_pulse_mean_truth"] = float(np.mean(xt[first]))
            entry["value_at_start_truth"] = float(result[columns["truth"]][i0])
            responses[name] = entry
        summary[m.channel] = {"window_s": [round(float(t[window][0]), 6), round(float(t[window][-1]), 6)],
                              "responses": responses}
    return summary


def plot(path: Path, maneuvers, result, trim: dict, noisy: bool, seed: int) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    inputs = input_columns(maneuvers, t)
    fig, axes = plt.subplots(len(maneuvers) + 1, 1, figsize=(12, 14), sharex=True, constrained_layout=True)
    condition = (f"light turbulence W20 = {NOISY_W20} m/s, {NOISY_SENSOR:.0%} sensor noise, seed {seed}"
                 if noisy else "calm air, no sensor noise")
    fig.suptitle(f"heli.fmu: hover 3211 identification flight ({condition})")
    colors = ["tab:blue", "tab:orange"]
    for ax, m in zip(axes, maneuvers):
        ax.axvspan(m.start, m.end, color="0.92", zorder=0)
        for (name, label, factor, unit), color in zip(RESPONSES[m.channel], colors):
            offset = trim.get(name, 0.0)
            if noisy:
                ax.plot(t, (result[name] - offset) * factor, color=color, lw=0.6, alpha=0.45)
            ax.plot(t, (result[f"truth.{name}"] - offset) * factor, color=color, lw=1.4,
                    label=f"{label} [{unit}]" + (" (truth; sensed faint)" if noisy else ""))
        ax.set_ylabel("response")
        ax.grid(True, alpha=0.3)
        # symmetric limits on both axes so that zero perturbation and zero input line up
        top = max(abs(y) for line in ax.get_lines() for y in line.get_ydata()) * 1.1 or 1.0
        ax.set_ylim(-top, top)
        ax.set_title(f"{TITLES[m.channel]}: {m.channel} 3211, A = {m.amplitude:g} rad, T = {m.unit_time:g} s",
                     fontsize=10, loc="left")
        twin = ax.twinx()
        twin.step(t, inputs[m.channel] * DEG, where="post", color="k", lw=1.0, label=f"{m.channel} [deg]")
        twin.set_ylabel(f"{m.channel} [deg]")
        limit = 1.2 * abs(m.amplitude) * DEG
        twin.set_ylim(-limit, limit)
        lines = ax.get_legend_handles_labels()
        tlines = twin.get_legend_handles_labels()
        ax.legend(lines[0] + tlines[0], lines[1] + tlines[1], loc="best", fontsize=8)
    ax = axes[-1]
    ax.plot(t, result["Omega"], color="tab:green", lw=1.2, label="Ω [rad/s]")
    ax.axhline(167.0, color="k", lw=0.8, ls="--", label="Ω_nom = 167 rad/s")
    ax.set_ylabel("Ω [rad/s]")
    ax.set_title("main rotor speed (governed)", fontsize=10, loc="left")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_xlabel("time [s]")
    ax.set_xlim(t[0], t[-1])
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", type=Path, default=None,
                        help=f"the FMU (default: {DEFAULT_FMU} in the repository root)")
    parser.add_argument("--out", type=Path, default=None,
                        help=f"output directory (default: {DEFAULT_OUT} in the repository root)")
    parser.add_argument("--noisy", action="store_true",
                        help=f"light turbulence (W20 = {NOISY_W20} m/s) and {NOISY_SENSOR:.0%} sensor noise")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED,
                        help=f"seed of turbulence and noise with --noisy (default: {DEFAULT_SEED})")
    args = parser.parse_args(argv)

    fmu = resolve(args.fmu, DEFAULT_FMU)
    out = resolve(args.out, DEFAULT_OUT)
    if not fmu.is_file():
        print(f"error: FMU not found at {fmu}; build it with `cd {REPO_ROOT} && cargo xtask package`",
              file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)

    md, maneuvers, start_values, result = simulate(fmu, args.noisy, args.seed)
    trim = {v.name[5:]: float(result[v.name][0]) for v in md.modelVariables if v.name.startswith("trim.")}
    ref = {v.name[4:]: float(result[v.name][0]) for v in md.modelVariables if v.name.startswith("ref.")}

    csv_path, png_path, json_path = out / "hover_3211.csv", out / "hover_3211.png", out / "summary.json"
    columns = write_csv(csv_path, md, maneuvers, result)
    plot(png_path, maneuvers, result, trim, args.noisy, args.seed)

    import fmpy

    integration_step = next(float(v.start) for v in md.modelVariables if v.name == "integration_step")
    summary = {
        "what": "hover 3211 identification flight, lon, lat, col, ped in turn, open loop",
        "fmu": {"path": str(fmu), "modelName": md.modelName, "guid": md.guid, "version": md.version,
                "fmiVersion": md.fmiVersion, "interface": "CoSimulation"},
        "tools": {"fmpy": fmpy.__version__, "numpy": np.__version__, "python": platform.python_version()},
        "simulation": {"start_time": 0.0, "stop_time": float(result["time"][-1]), "output_interval": DT,
                       "samples": int(len(result)), "integration_step": integration_step,
                       "start_values": start_values},
        "condition": {"trim_speed": 0.0, "noisy": args.noisy,
                      "turbulence_W20": NOISY_W20 if args.noisy else 0.0,
                      "sensor_noise": NOISY_SENSOR if args.noisy else 0.0,
                      "seed": args.seed if args.noisy else None},
        "seed": args.seed if args.noisy else None,
        "maneuvers": [{"channel": m.channel, "type": "3211", "amplitude_rad": m.amplitude,
                       "unit_time_s": m.unit_time, "start_s": m.start, "end_s": m.end,
                       "levels": [[t, v] for t, v in m.breakpoints()]} for m in maneuvers],
        "trim": trim,
        "reference_derivatives": ref,
        "peaks": peaks(maneuvers, result),
        "peaks_note": "max/min of the perturbation from the value at the 3211 start, over the "
                      "channel's slot (3211 start to slot end), and its mean over the first pulse; "
                      "SI units (rad, rad/s, m/s, m/s2)",
        "files": {"csv": str(csv_path), "png": str(png_path), "summary": str(json_path),
                  "csv_columns": len(columns), "csv_rows": int(len(result)),
                  "csv_note": "outputs at each time are the state reached there; the input columns "
                              "are the values held by the FMU from that time to the next row"},
    }
    json_path.write_text(json.dumps(summary, indent=2) + "\n")

    print(f"heli.fmu {md.version} ({fmu})")
    if args.noisy:
        print(f"noisy: turbulence_W20 = {NOISY_W20} m/s, sensor_noise = {NOISY_SENSOR}, seed = {args.seed}")
    else:
        print("calm air, no sensor noise")
    print(f"trim at hover: phi = {trim['phi']:.4f} rad, theta = {trim['theta']:.4f} rad, "
          f"collective = {trim['delta_col']:.4f} rad, throttle = {trim['delta_thr']:.3f}, "
          f"power = {trim['power']:.0f} W")
    print("peak responses (truth, max/min of the perturbation from the 3211 start, SI units):")
    for channel, entry in summary["peaks"].items():
        text = ", ".join(f"{n} {r['truth']['max']:+.3g}/{r['truth']['min']:+.3g}"
                         for n, r in entry["responses"].items())
        print(f"  {channel}: {text}")
    print(f"wrote {csv_path}")
    print(f"wrote {png_path}")
    print(f"wrote {json_path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
