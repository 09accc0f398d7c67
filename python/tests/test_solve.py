"""cfebi.solve against cfebi-run, the dataset's names and dimensions, netCDF, progress, Ctrl-C."""

import json
import math
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import cfebi
from conftest import HEMISPHERE, SOURCE, cfebi_run


def relative(a, b):
    """max |a − b| over max |b|."""
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def test_the_dataset_equals_results_json_of_cfebi_run(hemisphere, hemisphere_results):
    ds, r = hemisphere, hemisphere_results
    assert list(ds.radiating_dof.values) == r["modes"]
    assert list(ds.influenced_dof.values) == r["modes"]
    np.testing.assert_array_equal(ds.omega.values, r["omega"])
    np.testing.assert_array_equal(ds.wavenumber.values, r["wavenumber"])
    np.testing.assert_allclose(ds.wave_direction.values, np.radians(r["headings_deg"]), rtol=0, atol=1e-15)
    # results.json: A[f][i][j] the force i per unit acceleration of mode j (influenced, radiating)
    order = ("omega", "influenced_dof", "radiating_dof")
    # the same functions compiled in another translation unit (cfebi-run's), where FMA contraction
    # rounds differently: measured ≤ 7.7e-16 of the largest entry (B; A 1.2e-16, X 8.7e-17,
    # RAO 2.2e-16); 1e-14 is a few tens of ulps of the largest entry
    tol = 1e-14
    assert relative(ds.added_mass.transpose(*order), r["added_mass"]) <= tol
    assert relative(ds.radiation_damping.transpose(*order), r["damping"]) <= tol
    x = np.array(r["excitation_re"]) + 1j * np.array(r["excitation_im"])
    assert relative(ds.excitation_force, x) <= tol
    xh = np.array(r["excitation_haskind_re"]) + 1j * np.array(r["excitation_haskind_im"])
    assert relative(ds.excitation_force_haskind, xh) <= tol
    xi = np.array(r["motions_re"]) + 1j * np.array(r["motions_im"])
    assert relative(ds.RAO, xi) <= tol
    assert ds.attrs["rho"] == r["rho"] and ds.attrs["g"] == r["g"]
    assert math.isinf(ds.attrs["water_depth"]) and r["depth"] == "infinite"


def test_omega_is_the_index_with_period_and_wavenumber_along_it(hemisphere):
    ds = hemisphere
    assert ds.added_mass.dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds.excitation_force.dims == ("omega", "wave_direction", "influenced_dof")
    assert ds.RAO.dims == ("omega", "wave_direction", "radiating_dof")
    assert ds.period.dims == ("omega",) and ds.wavenumber.dims == ("omega",)
    np.testing.assert_allclose(ds.period.values, 2 * np.pi / ds.omega.values, rtol=1e-15)
    # deep water: ω² = g k
    np.testing.assert_allclose(ds.omega.values ** 2, ds.attrs["g"] * ds.wavenumber.values, rtol=1e-13)
    a33 = ds.added_mass.sel(omega=ds.omega.values[1], radiating_dof="body0:heave", influenced_dof="body0:heave")
    assert a33.ndim == 0 and float(a33) > 0
    assert np.iscomplexobj(ds.excitation_force.values)
    # heave restoring ρ g π a² of the unit hemisphere (the mesh's waterplane, within 0.1 %)
    c33 = float(ds.hydrostatic_stiffness.sel(influenced_dof="body0:heave", radiating_dof="body0:heave"))
    assert c33 == pytest.approx(1025 * 9.81 * np.pi, rel=1e-3)
    m11 = float(ds.inertia_matrix.sel(influenced_dof="body0:surge", radiating_dof="body0:surge"))
    assert m11 == pytest.approx(1025 * 2 / 3 * np.pi, rel=1e-3)


def test_a_case_given_by_period_is_indexed_by_omega_too():
    case = json.loads(HEMISPHERE.read_text())
    case["frequencies"] = {"period": [3.0, 2.0]}
    case["headings_deg"] = [0.0]
    ds = cfebi.solve(case)
    assert ds.added_mass.dims[0] == "omega"
    np.testing.assert_allclose(ds.period.values, [3.0, 2.0], rtol=1e-14)
    np.testing.assert_allclose(ds.omega.values, 2 * np.pi / np.array([3.0, 2.0]), rtol=1e-14)
    assert ds.sel(omega=ds.omega.values[0]).added_mass.shape == (6, 6)


def test_the_dataset_reads_back_from_netcdf_unchanged(hemisphere, tmp_path):
    path = tmp_path / "hemisphere.nc"
    cfebi.to_netcdf(hemisphere, path)
    back = cfebi.read_netcdf(path)
    for name in hemisphere.data_vars:
        np.testing.assert_array_equal(back[name].values, hemisphere[name].values)
        assert back[name].dims == hemisphere[name].dims
    assert list(back.radiating_dof.values) == list(hemisphere.radiating_dof.values)
    np.testing.assert_array_equal(back.period.values, hemisphere.period.values)
    assert math.isinf(back.attrs["water_depth"])
    assert "complex" not in back.dims


def test_progress_is_reported_once_per_frequency_on_the_calling_thread():
    import threading

    calls = []
    caller = threading.get_ident()
    case = json.loads(HEMISPHERE.read_text())
    case["frequencies"] = {"wavenumber": [0.5, 1.0]}
    cfebi.solve(case, progress=lambda done, total, omega, s: calls.append((done, total, threading.get_ident())))
    assert [c[:2] for c in calls] == [(1, 2), (2, 2)]
    assert all(c[2] == caller for c in calls)


def test_an_exception_in_the_progress_callback_stops_the_solve():
    case = json.loads(HEMISPHERE.read_text())
    case["frequencies"] = {"wavenumber": [0.2, 0.4, 0.6, 0.8]}
    case["threads"] = 1

    def stop(done, total, omega, seconds):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        cfebi.solve(case, progress=stop)


def test_ctrl_c_stops_a_sweep_cleanly():
    """SIGINT while the sweep runs (GIL released): KeyboardInterrupt once the frequency being
    solved is done, not after the whole sweep; the interpreter goes on."""
    script = textwrap.dedent(f"""
        import json, os, signal, threading, time
        import cfebi
        case = json.load(open({str(HEMISPHERE)!r}))
        case["frequencies"] = {{"wavenumber": [0.1 * (i + 1) for i in range(12)]}}
        case["threads"] = 1
        done = []
        def progress(d, n, omega, s):
            done.append(d)
            if d == 1:
                threading.Timer(0.05, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        try:
            cfebi.solve(case, progress=progress)
            print("finished", len(done))
        except KeyboardInterrupt:
            print("interrupted", len(done))
        print("alive")
    """)
    env = dict(os.environ)
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, timeout=120)
    lines = out.stdout.split()
    assert lines[0] == "interrupted", out.stdout + out.stderr
    assert int(lines[1]) < 12
    assert lines[-1] == "alive"


def bad_cases():
    return sorted((SOURCE / "examples" / "cfebi-run" / "tests" / "bad").glob("*.json"))


@pytest.mark.parametrize("path", bad_cases(), ids=lambda p: p.stem)
def test_a_bad_case_raises_value_error_with_the_message_of_cfebi_run(path):
    run = subprocess.run([cfebi_run(), str(path), "--check"], capture_output=True, text=True)
    if run.returncode != 2:
        pytest.skip("cfebi-run --check accepts this case (it fails only with -o or during the solve)")
    prefix = f"cfebi-run: error: {path}: "
    line = run.stderr.strip().splitlines()[-1]
    assert line.startswith(prefix)
    with pytest.raises(ValueError) as e:
        cfebi.solve(path)
    assert str(e.value) == line[len(prefix):]
