"""Input signals for heli.fmu shared by the pytest suite and the demo.

FMPy takes inputs as a structured numpy array whose first field is time. A
piecewise-constant signal is written with repeated time points at each switch,
``(t_k, old), (t_k, new)``: FMPy (fmpy/simulation.py, ``Input``) treats a
repeated time point as a time event. In Co-Simulation it ends the
communication step exactly there and applies the right-hand value for the next
step; in Model Exchange it stops the integrator there, applies the new value in
event mode and restarts CVode. Between switches the linear interpolation of
two equal values is the constant itself, so both interfaces see exactly the
same held input.

Every table built here carries all Real inputs of the FMU (unused ones at
their start values), so FMPy does not print "missing input" warnings.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CONTROLS = ("delta_lon", "delta_lat", "delta_col", "delta_ped", "delta_thr")


@dataclass(frozen=True)
class Multistep3211:
    """A 3-2-1-1 multistep on one control: +A for 3T, -A for 2T, +A for T, -A for T."""

    channel: str
    amplitude: float
    unit_time: float
    start: float

    @property
    def end(self) -> float:
        return self.start + 7.0 * self.unit_time

    @property
    def first_pulse_end(self) -> float:
        return self.start + 3.0 * self.unit_time

    def breakpoints(self) -> list[tuple[float, float]]:
        """(switch time, level from then on), ending back at zero."""
        a, t, t0 = self.amplitude, self.unit_time, self.start
        return [
            (t0, +a),
            (t0 + 3 * t, -a),
            (t0 + 5 * t, +a),
            (t0 + 6 * t, -a),
            (t0 + 7 * t, 0.0),
        ]


def real_inputs(model_description) -> dict[str, float]:
    """All Real inputs of the FMU with their start values, in model order."""
    return {
        v.name: float(v.start) if v.start is not None else 0.0
        for v in model_description.modelVariables
        if v.causality == "input" and v.type == "Real"
    }


def input_table(model_description, maneuvers, stop_time: float) -> np.ndarray:
    """Structured array for ``simulate_fmu(input=...)`` holding the maneuvers.

    The controls are zero (trim) except during the maneuvers; switching times
    are repeated time points so that they are exact discontinuities.
    """
    defaults = real_inputs(model_description)
    for m in maneuvers:
        if m.channel not in defaults:
            raise ValueError(f"{m.channel} is not a Real input of the FMU")
    events = sorted(
        (t, m.channel, level) for m in maneuvers for (t, level) in m.breakpoints()
    )
    for t, _, _ in events:
        if not 0.0 < t < stop_time:
            raise ValueError(f"switch at t={t} outside (0, {stop_time})")

    current = dict(defaults)
    rows = [(0.0, dict(current))]
    for t, channel, level in events:
        rows.append((t, dict(current)))  # left-hand value at the switch
        current[channel] = level
        rows.append((t, dict(current)))  # right-hand value
    rows.append((float(stop_time), dict(current)))

    names = list(defaults)
    table = np.zeros(len(rows), dtype=[("time", np.float64)] + [(n, np.float64) for n in names])
    table["time"] = [t for t, _ in rows]
    for n in names:
        table[n] = [values[n] for _, values in rows]
    return table


def held_value(maneuver: Multistep3211, time: np.ndarray) -> np.ndarray:
    """The input the FMU sees on each communication step [t_k, t_k+1) (zero-order hold)."""
    value = np.zeros_like(np.asarray(time, dtype=float))
    for t_switch, level in maneuver.breakpoints():
        value[np.asarray(time) >= t_switch - 1e-9] = level
    return value
