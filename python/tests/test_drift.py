"""The mean drift forces in the dataset ("output": {"drift": true}): names, dimensions, against
cfebi-run's results.json and the MacCamy-Fuchs closed form (tests/data/maccamy_fuchs_drift.csv)."""

import copy
import csv
import json
import subprocess

import numpy as np
import pytest

import cfebi
from conftest import SOURCE, cfebi_run

CYLINDER = SOURCE / "examples" / "cases" / "drift_cylinder.json"


def cylinder_case():
    """examples/cases/drift_cylinder.json at two of its ka (the fixed bottom-mounted cylinder,
    a = 1, d = 5, mesh level 1)."""
    with open(CYLINDER, encoding="utf-8") as f:
        case = json.load(f)
    case["frequencies"] = {"wavenumber": [0.6, 1.4]}
    return case


@pytest.fixture(scope="module")
def cylinder():
    return cfebi.solve(cylinder_case())


def test_drift_variables_have_omega_wave_direction_and_drift_dof(cylinder):
    ds = cylinder
    for name in ("drift_force_near_field", "drift_force_far_field"):
        assert ds[name].dims == ("omega", "wave_direction", "drift_dof")
        assert not np.iscomplexobj(ds[name].values)
    assert list(ds.drift_dof.values) == [f"body0:{m}" for m in ("surge", "sway", "heave", "roll", "pitch", "yaw")]
    far = ds.drift_force_far_field.isel(omega=0, wave_direction=0)
    # the far field has surge, sway, yaw only
    assert np.isnan(far.sel(drift_dof=["body0:heave", "body0:roll", "body0:pitch"]).values).all()
    assert np.isfinite(far.sel(drift_dof=["body0:surge", "body0:sway", "body0:yaw"]).values).all()


def test_surge_drift_matches_the_closed_form_and_near_matches_far(cylinder):
    ds = cylinder
    with open(SOURCE / "tests" / "data" / "maccamy_fuchs_drift.csv", encoding="utf-8") as f:
        table = {float(r["ka"]): float(r["drift_x"]) for r in csv.DictReader(f) if float(r["d_over_a"]) == 5}
    scale = ds.attrs["rho"] * ds.attrs["g"] * 1.0  # F / (ρ g a A²), a = 1
    for k, omega in zip(ds.wavenumber.values, ds.omega.values):
        near = float(ds.drift_force_near_field.sel(omega=omega, drift_dof="body0:surge").isel(wave_direction=0))
        far = float(ds.drift_force_far_field.sel(omega=omega, drift_dof="body0:surge").isel(wave_direction=0))
        reference = table[round(float(k), 6)]
        # cfebi-run.drift measures ≤ 5.4e-4 at mesh level 1; 1 % as the task's tolerance
        assert abs(near / scale - reference) <= 0.01 * reference
        assert abs(near - far) <= 0.01 * abs(far)


def test_drift_equals_results_json_of_cfebi_run(cylinder, tmp_path):
    case = cylinder_case()
    path = tmp_path / "drift_cylinder.json"
    path.write_text(json.dumps(case), encoding="utf-8")
    subprocess.run([cfebi_run(), str(path), "-o", str(tmp_path / "out")], check=True, capture_output=True)
    with open(tmp_path / "out" / "results.json", encoding="utf-8") as f:
        r = json.load(f)
    near = np.array(r["drift_near_field"])
    far = np.array(r["drift_far_field"])
    ds = cylinder
    # round-off between two translation units (as test_solve's comparison: FMA contraction)
    tol = 1e-12
    scale = np.max(np.abs(near))
    assert np.max(np.abs(ds.drift_force_near_field.values - near)) <= tol * scale
    got_far = ds.drift_force_far_field.sel(drift_dof=["body0:surge", "body0:sway", "body0:yaw"]).values
    assert np.max(np.abs(got_far - far)) <= tol * scale


def test_no_drift_variables_unless_asked(hemisphere):
    assert "drift_force_near_field" not in hemisphere and "drift_force_far_field" not in hemisphere
    assert "drift_dof" not in hemisphere.coords


def test_a_drift_key_that_is_not_a_boolean_is_a_value_error_naming_it():
    case = copy.deepcopy(cylinder_case())
    case["output"]["drift"] = "yes"
    with pytest.raises(ValueError, match=r"output\.drift: expected true or false"):
        cfebi.solve(case)
