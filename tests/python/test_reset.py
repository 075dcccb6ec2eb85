"""FMPy can reuse one instance through fmi2Reset (simulate_fmu(fmu_instance=...)).

As in FMPy's own example for efficient loops, the instance is created once with
fmpy.instantiate_fmu, and fmu_instance.reset() is called between runs (simulate_fmu
terminates but does not free a passed instance). A reset must bring back everything:
the trim, the RNG of noise and turbulence, the servo and governor states, and the
parameter start values. The comparisons are bit for bit: nothing in a reset FMU may
remember the previous run.
"""

import numpy as np
import pytest
from fmpy import instantiate_fmu

from heli_inputs import Multistep3211, input_table

NOISY = {"turbulence_W20": 7.6, "sensor_noise": 0.05, "seed": 3}


@pytest.fixture()
def instance(unzipdir, model_description):
    fmu = instantiate_fmu(unzipdir, model_description, "CoSimulation")
    yield fmu
    fmu.freeInstance()


def test_second_run_after_reset_is_identical(instance, simulate, model_description, output_names):
    table = input_table(model_description, [Multistep3211("delta_lat", 0.01, 0.5, 1.0)], 20.0)
    kwargs = dict(stop_time=20.0, start_values=NOISY, input=table, output=output_names, fmu_instance=instance)
    first = simulate(**kwargs)
    instance.reset()
    second = simulate(**kwargs)
    differing = [n for n in output_names if not np.array_equal(first[n], second[n])]
    assert differing == [], f"after fmi2Reset the rerun differs in {differing}"
    # and the reused instance matches a fresh one
    fresh = simulate(**{k: v for k, v in kwargs.items() if k != "fmu_instance"})
    differing = [n for n in output_names if not np.array_equal(first[n], fresh[n])]
    assert differing == [], f"reused instance differs from a fresh one in {differing}"


def test_reset_restores_start_values(instance, simulate, output_names):
    # run at 20 m/s with noise, reset, then run setting nothing: must be the default flight
    simulate(stop_time=5.0, start_values=dict(NOISY, trim_speed=20.0), output=output_names, fmu_instance=instance)
    instance.reset()
    reused = simulate(stop_time=5.0, output=output_names + ["trim.u"], fmu_instance=instance)
    fresh = simulate(stop_time=5.0, output=output_names + ["trim.u"])
    assert reused["trim.u"][0] == 0.0
    differing = [n for n in output_names if not np.array_equal(reused[n], fresh[n])]
    assert differing == [], f"reset kept something of the previous run: {differing}"
