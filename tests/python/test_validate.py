"""The packaged FMU passes FMPy's static validation (modelDescription.xml and archive layout)."""

from fmpy.validation import validate_fmu


def test_validate_fmu_reports_no_problems(fmu_path):
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "validate_fmu found problems:\n" + "\n".join(map(str, problems))


def test_fmu_offers_both_interfaces(model_description):
    assert model_description.fmiVersion == "2.0"
    assert model_description.coSimulation.modelIdentifier == "heli"
    assert model_description.modelExchange.modelIdentifier == "heli"
