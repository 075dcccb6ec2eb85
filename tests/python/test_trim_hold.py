"""With no input the helicopter stays at the trim the FMU computed and published (trim.*).

Co-Simulation through fmpy.simulate_fmu, 60 s at 50 Hz, calm air, no sensor noise,
at the study's three conditions: hover, 10 m/s and 20 m/s.

Tolerances (measured on the packaged FMU, RK4 step 0.004 s, worst over the three speeds):
  largest |truth.x - trim.x| over 60 s
    velocities u v w        1.3e-10 m/s   (u at 10 m/s)
    angles phi theta psi    7.8e-12 rad
    rates p q r             1.2e-12 rad/s
    flapping a1 b1          7.7e-14 rad
    Omega - 167             4.1e-12 rad/s
    level-flight track      x_E - V t: 1.2e-9 m, y_E: 1.3e-9 m, z_E - z_E(0): < 1e-12 m
The trim residual is ~1e-13 (the FMU logs it), and the drift above is that residual
integrated for 60 s. The limits below are ~1000x the measured drift, so recompiling
or reordering floating-point sums cannot trip them, yet they are far below what a
broken trim gives: a control offset of only 1e-9 rad held for one 0.02 s step already
moves u by up to 4e-8 m/s and theta by 1e-9 rad (measured), i.e. an inconsistent
trim.* publication (e.g. float32 rounding, ~1e-7 relative) or a trim solver stopped at
an acceleration residual of 1e-8 (about 6e-7 m/s after 60 s) fails these checks. If the trim solver's tolerance is loosened on
purpose, these limits must be revisited.
"""

import numpy as np
import pytest

STATES = ("u", "v", "w", "phi", "theta", "psi", "p", "q", "r", "a1", "b1")
TOL = {
    "u": 1e-7, "v": 1e-7, "w": 1e-7,           # m/s
    "phi": 1e-8, "theta": 1e-8, "psi": 1e-8,   # rad
    "p": 1e-8, "q": 1e-8, "r": 1e-8,           # rad/s
    "a1": 1e-8, "b1": 1e-8,                    # rad
}
OMEGA_NOM = 167.0
TOL_OMEGA = 1e-8  # rad/s
TOL_POSITION = 1e-6  # m, against 1.3e-9 m measured
SENSED = STATES + ("ax", "ay", "az", "p_dot", "q_dot", "r_dot", "a1_dot", "b1_dot")


@pytest.fixture(scope="module", params=[0.0, 10.0, 20.0], ids=lambda v: f"{v:g}mps")
def trim_run(request, simulate):
    speed = request.param
    outputs = (
        [f"truth.{n}" for n in SENSED]
        + list(SENSED)
        + [f"trim.{n}" for n in STATES]
        + ["trim.thrust", "thrust", "Omega", "x_E", "y_E", "z_E", "airspeed"]
    )
    result = simulate(stop_time=60.0, start_values={"trim_speed": speed}, output=outputs)
    return speed, result


def test_runs_60_s_at_50_hz(trim_run):
    _, r = trim_run
    assert len(r) == 3001
    assert r["time"][-1] == pytest.approx(60.0)
    assert np.allclose(np.diff(r["time"]), 0.02)


@pytest.mark.parametrize("name", STATES)
def test_state_stays_at_published_trim(trim_run, name):
    speed, r = trim_run
    trim = r[f"trim.{name}"]
    # a calculated parameter: fixed after initialization
    assert np.all(trim == trim[0]), f"trim.{name} changed during the run"
    deviation = np.max(np.abs(r[f"truth.{name}"] - trim[0]))
    assert deviation < TOL[name], (
        f"{speed} m/s: truth.{name} drifted {deviation:.3e} from trim.{name}={trim[0]:.6g}"
    )


def test_rotor_speed_stays_nominal(trim_run):
    speed, r = trim_run
    deviation = np.max(np.abs(r["Omega"] - OMEGA_NOM))
    assert deviation < TOL_OMEGA, f"{speed} m/s: Omega off 167 rad/s by {deviation:.3e}"


def test_trim_is_level_flight_at_requested_speed(trim_run):
    speed, r = trim_run
    u, v, w = (r[f"trim.{n}"][0] for n in "uvw")
    assert np.hypot(np.hypot(u, v), w) == pytest.approx(speed, abs=1e-9)
    assert np.max(np.abs(r["airspeed"] - speed)) < 1e-7
    # heading north (psi = 0), level: x_E = V t, y_E = 0, constant altitude
    assert r["trim.psi"][0] == 0.0
    assert np.max(np.abs(r["x_E"] - r["x_E"][0] - speed * r["time"])) < TOL_POSITION
    assert np.max(np.abs(r["y_E"] - r["y_E"][0])) < TOL_POSITION
    assert np.max(np.abs(r["z_E"] - r["z_E"][0])) < TOL_POSITION
    # the rotor carries the weight (m g = 80.4 N) plus the down-load; trim.thrust is what flies
    assert 75.0 < r["trim.thrust"][0] < 100.0
    assert np.max(np.abs(r["thrust"] - r["trim.thrust"][0])) < 1e-6  # N; measured 2e-10


def test_sensed_equals_truth_without_noise(trim_run):
    # sensor_noise = 0 and imu_suspension = false (defaults): the sensed outputs are the truth
    speed, r = trim_run
    for name in SENSED:
        assert np.array_equal(r[name], r[f"truth.{name}"]), f"{speed} m/s: {name} != truth.{name}"
