"""Same seed, same result, bit for bit; another seed, another result.

Co-Simulation, hover, light turbulence (W20 = 7.6 m/s) and the thesis's 5 % sensor
noise, 60 s at 50 Hz. Bit-identity is the FMU's promise (seed description), so the
comparison is np.array_equal with no tolerance.
"""

import numpy as np
import pytest

NOISY = {"turbulence_W20": 7.6, "sensor_noise": 0.05}
SENSED = "u v w phi theta psi p q r a1 b1 ax ay az p_dot q_dot r_dot a1_dot b1_dot".split()


@pytest.fixture(scope="module")
def noisy_runs(simulate, output_names):
    def run(seed):
        return simulate(stop_time=60.0, start_values=dict(NOISY, seed=seed), output=output_names)

    return {"3a": run(3), "3b": run(3), "4": run(4)}


def test_same_seed_is_bit_identical(noisy_runs, output_names):
    a, b = noisy_runs["3a"], noisy_runs["3b"]
    assert np.array_equal(a["time"], b["time"])
    differing = [n for n in output_names if not np.array_equal(a[n], b[n])]
    assert differing == [], f"seed 3 twice, outputs differ: {differing}"


def test_other_seed_differs(noisy_runs, output_names):
    a, c = noisy_runs["3a"], noisy_runs["4"]
    # the seed drives the sensor noise and the turbulence, hence the flight itself;
    # outputs it cannot reach (servo positions with no input) are not required to differ
    must_differ = SENSED + [f"truth.{n}" for n in ("u", "v", "w", "p", "q", "r")] + ["gust.u", "gust.v", "gust.w"]
    same = [n for n in must_differ if np.array_equal(a[n], c[n])]
    assert same == [], f"seed 3 and seed 4 give identical {same}"


def test_noise_and_turbulence_are_on(noisy_runs):
    r = noisy_runs["3a"]
    # sensed = truth (1 + f n1) + f scale n2, f = 0.05, velocity scale 1 m/s: measured
    # std(u - truth.u) = 0.088 m/s; the band 0.02..0.5 only rules out "off" and "wrong scale"
    noise_std = np.std(r["u"] - r["truth.u"])
    assert 0.02 < noise_std < 0.5, noise_std
    # Dryden gusts at W20 = 7.6: measured std 0.95 (u) and 0.75 (w) m/s
    for n in ("gust.u", "gust.w"):
        assert 0.2 < np.std(r[n]) < 3.0, (n, np.std(r[n]))
