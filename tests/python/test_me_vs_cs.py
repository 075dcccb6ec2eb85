"""Model Exchange (FMPy's CVode) agrees with Co-Simulation (the FMU's own RK4) for the same input.

Input. A 3211 on one control (T = 0.5 s, from t = 1 s, amplitudes as in
test_3211_signs), 10 s at 50 Hz, one case per control. The 3211 is written with
repeated time points at its switches (heli_inputs.input_table). With FMPy 0.3.32 this
gives both interfaces the very same piecewise-constant input:
  * CS (simulateCS): the input is set at the start of each communication step and held
    by the FMU over it (canInterpolateInputs=false); a repeated time point is an input
    event, and since the switches lie on the 0.02 s grid no step straddles one.
  * ME (simulateME + CVodeSolver): the RHS callback (fmpy/sundials CVodeSolver.f) does
    *not* re-apply inputs, they are set only at communication points, i.e. held over each
    output interval as in CS. A repeated time point is a time event: CVode stops there,
    the right-hand value is set in event mode and CVode is re-initialized, so the
    discontinuity is not smeared over an integrator step.
A smooth input (e.g. a sine sampled at 50 Hz) would be held the same way in both, but
its 50 Hz steps would hit CVode without re-initialization; the 3211 with events is the
cleaner and more representative choice (it is the study's identification input).

Sampling. Both record after each step; at a switch instant CS records before setting the
new input, ME after its event iteration. Only outputs with direct feedthrough from the
excited input (ModelStructure: r_dot, truth.r_dot, throttle, engine.power from
delta_thr) differ there, so those samples are masked for those outputs.

Tolerance, from error estimates made in the test itself:
  e_cs = max|CS(h=0.004) - CS(h=0.001)|: RK4's global error goes as h^4, so CS(0.001)
         is 256x more accurate and e_cs estimates the error of the default CS run (the
         test also checks the h^4 scaling: (CS4-CS1)/(CS2-CS1) = 255/15 = 17; measured
         17.0 to 17.8 on the primary responses);
  e_me = max|ME(rtol=1e-8) - ME(rtol=1e-10)|: likewise for CVode at rtol 1e-8.
  Assert max|ME(1e-8) - CS(0.004)| <= 3 (e_cs + e_me) + 1e-12 (1 + max|x|).
Measured: the ratio |ME - CS| / (e_cs + e_me) is at most 1.04 over all 35 outputs and
5 cases (typically 0.5 to 1), so the factor 3 is the margin. Since this tolerance adapts,
two guards keep it meaningful: e_cs <= 1e-4 x range(x) (measured worst 8e-6 x range) and
e_me <= 1e-3 x range(x) (measured worst 6e-5 x range, on q during the collective 3211,
where q only spans 2.4e-3 rad/s). In absolute terms the differences are ~1e-7 relative to
the signal ranges; a wrong derivative, a missed input or a state left out of the ME
state vector shows up orders of magnitude above that.
"""

import numpy as np
import pytest

from heli_inputs import Multistep3211, input_table

STOP = 10.0
DT = 0.02
AMPLITUDES = {"delta_lon": 0.01, "delta_lat": 0.01, "delta_col": 0.02, "delta_ped": 0.05, "delta_thr": 0.05}
PRIMARY = {"delta_lon": "truth.q", "delta_lat": "truth.p", "delta_col": "truth.w",
           "delta_ped": "truth.r", "delta_thr": "Omega"}
SAFETY = 3.0
GUARD_CS = 1e-4
GUARD_ME = 1e-3

COMPARED = (
    [f"truth.{n}" for n in "u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot".split()]
    + ["Omega", "x_E", "y_E", "z_E", "servo.lon", "servo.lat", "servo.col", "servo.tail",
       "thrust", "throttle", "engine.power", "inflow.lambda0", "airspeed",
       "main_rotor.torque", "tail_rotor.thrust"]
)


@pytest.fixture(scope="module", params=list(AMPLITUDES), ids=lambda c: c.split("_")[1])
def runs(request, simulate, model_description):
    channel = request.param
    maneuver = Multistep3211(channel, AMPLITUDES[channel], 0.5, 1.0)
    table = input_table(model_description, [maneuver], STOP)
    common = dict(stop_time=STOP, output_interval=DT, input=table, output=COMPARED)
    result = {
        f"cs{h}": simulate(**common, start_values={"integration_step": h})
        for h in (0.004, 0.002, 0.001)
    }
    for rtol in (1e-8, 1e-10):
        result[f"me{rtol}"] = simulate(
            **common, fmi_type="ModelExchange", solver="CVode",
            relative_tolerance=rtol, record_events=False,
        )
    feedthrough = {
        u.variable.name
        for u in model_description.outputs
        if u.dependencies is not None and any(d.name == channel for d in u.dependencies)
    }
    return channel, maneuver, result, feedthrough


def test_same_time_grid(runs):
    _, _, r, _ = runs
    t = r["cs0.004"]["time"]
    assert len(t) == int(round(STOP / DT)) + 1
    for key, res in r.items():
        assert np.allclose(res["time"], t, rtol=0, atol=1e-9), key


def test_cs_error_scales_as_h4(runs):
    channel, _, r, _ = runs
    name = PRIMARY[channel]
    e4 = np.max(np.abs(r["cs0.004"][name] - r["cs0.001"][name]))
    e2 = np.max(np.abs(r["cs0.002"][name] - r["cs0.001"][name]))
    ratio = e4 / e2
    assert 12.0 < ratio < 24.0, f"{name}: (CS4-CS1)/(CS2-CS1) = {ratio:.2f}, RK4 gives 17"


@pytest.mark.parametrize("name", COMPARED)
def test_me_matches_cs(runs, name):
    channel, maneuver, r, feedthrough = runs
    t = r["cs0.004"]["time"]
    keep = np.ones(t.shape, dtype=bool)
    if name in feedthrough:
        switches = np.array([ts for ts, _ in maneuver.breakpoints()])
        keep = ~np.any(np.isclose(t[:, None], switches[None, :], rtol=0, atol=1e-9), axis=1)

    cs4, cs1 = r["cs0.004"][name][keep], r["cs0.001"][name][keep]
    me8, me10 = r["me1e-08"][name][keep], r["me1e-10"][name][keep]
    span = np.ptp(r["cs0.004"][name])
    e_cs = np.max(np.abs(cs4 - cs1))
    e_me = np.max(np.abs(me8 - me10))
    assert e_cs <= GUARD_CS * span + 1e-12, f"{channel}/{name}: CS error estimate {e_cs:.3g} vs range {span:.3g}"
    assert e_me <= GUARD_ME * span + 1e-12, f"{channel}/{name}: ME error estimate {e_me:.3g} vs range {span:.3g}"

    difference = np.max(np.abs(me8 - cs4))
    tolerance = SAFETY * (e_cs + e_me) + 1e-12 * (1.0 + np.max(np.abs(cs4)))
    assert difference <= tolerance, (
        f"{channel}/{name}: |ME - CS| = {difference:.3g} > {tolerance:.3g} "
        f"(e_cs {e_cs:.3g}, e_me {e_me:.3g}, range {span:.3g})"
    )


def test_me_has_no_turbulence_or_noise(simulate):
    """about.html: in Model Exchange turbulence and sensor noise are off even if requested."""
    sensed = "u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot".split()
    r = simulate(
        stop_time=5.0, fmi_type="ModelExchange", record_events=False, relative_tolerance=1e-8,
        start_values={"turbulence_W20": 7.6, "sensor_noise": 0.05, "seed": 3},
        output=sensed + [f"truth.{n}" for n in sensed] + ["gust.u", "gust.v", "gust.w", "truth.u", "trim.u"],
    )
    for n in sensed:
        assert np.array_equal(r[n], r[f"truth.{n}"]), n
    for n in ("gust.u", "gust.v", "gust.w"):
        assert np.all(r[n] == 0.0), n
    # still at trim, up to CVode's error at rtol 1e-8 (measured 4e-10 m/s; in CS it is 1e-14)
    assert np.max(np.abs(r["truth.u"] - r["trim.u"][0])) < 1e-7
