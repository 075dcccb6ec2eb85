"""A 3211 multistep on each control in turn, at hover: the initial responses have the
physically right signs (about.html and the input descriptions):

  +delta_lon  disc back, nose up:            q_dot > 0 at once, then q > 0, theta > 0
  +delta_lat  disc right, roll right:        p_dot > 0 at once, then p > 0, phi > 0
  +delta_col  more thrust, climb:            thrust up, az = w_dot < 0, w < 0, z_E falls
  +delta_ped  yaw right:                     r_dot > 0 at once, then r > 0, psi > 0
  +delta_thr  more engine power:             Omega rises; engine torque reaction yaws left
                                             first (r_dot < 0, r < 0)

3211: +A for 3T, -A for 2T, +A for T, -A for T, T = 0.5 s, starting 1 s after the
initial trim. Co-Simulation at 50 Hz; the truth (noise-free) outputs are checked in the
first pulse, (t0, t0 + 3T].

Margins. The signs are required on every sample of the stated window, and each response
must also reach a magnitude that cannot be numerical noise: the trim-hold noise floor is
below 1e-10 (test_trim_hold), and the minimum magnitudes below are ~1/5 to 1/10 of the
values measured on the packaged FMU (quoted next to each), so a model with the right
sign but e.g. half the control power still passes while a dead or reversed channel fails.
"""

import numpy as np
import pytest

from heli_inputs import Multistep3211, input_table

T_UNIT = 0.5
T_START = 1.0
STOP = 5.0
DT = 0.02

# (channel, amplitude, checks); a check is
# (output, sign, window end after t0 [s] or None for the whole first pulse, min |peak| in window)
CASES = {
    "lon": (
        "delta_lon", 0.01,
        [
            # first sample: q_dot = +0.037 rad/s2 (servo lag: it grows to 2.7 within 0.2 s)
            ("truth.q_dot", +1, DT, 0.005),
            ("truth.q", +1, None, 0.05),       # measured peak 0.49 rad/s
            ("truth.theta", +1, None, 0.02),   # measured 0.49 rad at the end of the pulse
            ("truth.a1", +1, 0.2, 0.002),      # disc tilts back, measured 0.0125 rad
        ],
    ),
    "lat": (
        "delta_lat", 0.01,
        [
            ("truth.p_dot", +1, DT, 0.01),     # measured +0.069 rad/s2 at the first sample
            ("truth.p", +1, None, 0.05),       # measured peak 0.52 rad/s
            ("truth.phi", +1, None, 0.05),     # phi - trim.phi, measured 0.5 rad at the end
            ("truth.b1", +1, 0.2, 0.002),      # disc tilts right, measured 0.0097 rad
        ],
    ),
    "col": (
        "delta_col", 0.02,
        [
            ("thrust", +1, None, 1.0),         # measured +21 N peak (trim 81.9 N)
            ("truth.az", -1, None, 0.3),       # measured -2.5 m/s2 peak
            ("truth.w", -1, None, 0.2),        # measured -1.9 m/s at the end of the pulse
            ("z_E", -1, None, 0.2),            # altitude rises, measured 1.7 m
        ],
    ),
    "ped": (
        "delta_ped", 0.05,
        [
            ("truth.r_dot", +1, DT, 0.1),      # measured +0.83 rad/s2 at the first sample
            ("truth.r", +1, None, 0.1),        # measured 0.67 rad/s
            ("truth.psi", +1, None, 0.1),      # measured 0.9 rad at the end of the pulse
        ],
    ),
    "thr": (
        "delta_thr", 0.05,
        [
            ("engine.power", +1, None, 10.0),  # measured +97 W at once (0.05 x 2000 W)
            ("Omega", +1, None, 0.2),          # measured +1.5 rad/s peak
            # torque reaction: r_dot < 0 for the first 0.1 s (measured -1.9 rad/s2 at the
            # first sample, sign change at ~0.15 s when the tail rotor, now faster, and the
            # heading-lock gyro take over); r < 0 for the first 0.3 s (measured -0.14 rad/s)
            ("truth.r_dot", -1, 0.08, 0.3),
            ("truth.r", -1, 0.3, 0.02),
        ],
    ),
}


@pytest.fixture(scope="module")
def responses(simulate, model_description):
    runs = {}
    for key, (channel, amplitude, checks) in CASES.items():
        maneuver = Multistep3211(channel, amplitude, T_UNIT, T_START)
        outputs = sorted({name for name, *_ in checks} | {"servo.lon", "servo.lat", "servo.col", "servo.tail", "throttle"})
        runs[key] = simulate(
            stop_time=STOP,
            output_interval=DT,
            input=input_table(model_description, [maneuver], STOP),
            output=outputs,
        )
    return runs


@pytest.mark.parametrize("key", list(CASES))
def test_quiet_until_the_multistep_starts(responses, key):
    r = responses[key]
    before = r["time"] <= T_START + 1e-9
    for name in r.dtype.names[1:]:
        x = r[name][before]
        assert np.max(np.abs(x - x[0])) < 1e-9, f"{key}: {name} moved before the input"


@pytest.mark.parametrize(
    "key,check",
    [(key, check) for key, (_, _, checks) in CASES.items() for check in checks],
    ids=lambda v: v if isinstance(v, str) else v[0],
)
def test_first_pulse_sign(responses, key, check):
    name, sign, window, minimum = check
    r = responses[key]
    t = r["time"]
    end = T_START + (3 * T_UNIT if window is None else window)
    in_window = (t > T_START + 1e-9) & (t <= end + 1e-9)
    assert in_window.sum() >= 1
    delta = r[name][in_window] - r[name][0]  # perturbation from trim
    wrong = delta * sign <= 0
    assert not wrong.any(), (
        f"{key}: {name} has the wrong sign at t = {t[in_window][wrong][:5]} "
        f"(expected {'+' if sign > 0 else '-'}; values {delta[wrong][:5]})"
    )
    peak = np.max(np.abs(delta))
    assert peak > minimum, f"{key}: {name} responds only {peak:.3g} (< {minimum})"


@pytest.mark.parametrize("key", list(CASES))
def test_input_shape_reaches_the_actuator(responses, key):
    """The 3211 is applied as designed: the servo (or throttle) follows its pulses."""
    channel, amplitude, _ = CASES[key]
    r = responses[key]
    actuator = {"delta_lon": "servo.lon", "delta_lat": "servo.lat", "delta_col": "servo.col",
                "delta_ped": "servo.tail", "delta_thr": "throttle"}[channel]
    x = r[actuator] - r[actuator][0]
    t = r["time"]
    # sign of the actuator deflection late in each pulse (after the servo has settled)
    for t_check, sign in ((T_START + 2.9 * T_UNIT, +1), (T_START + 4.9 * T_UNIT, -1)):
        i = int(np.argmin(np.abs(t - t_check)))
        assert np.sign(x[i]) == sign, f"{key}: {actuator} = {x[i]:.3g} at t = {t[i]:.2f}"
