"""cfebi from Python: the coupled finite-element / boundary-integral method for water-wave loads.

    import cfebi
    ds = cfebi.solve("examples/cases/hemisphere.json")     # or the case as a dict
    ds.added_mass.sel(omega=ds.omega[0], radiating_dof="body0:heave", influenced_dof="body0:heave")
    cfebi.to_netcdf(ds, "hemisphere.nc")                    # complex values split into re, im

`solve` takes the case of cfebi-run (docs/case-file.md) and returns an xarray Dataset with the
names and dimensions of Capytaine's (docs/python.md has the table). The lower-level parts:
`cfebi.green` (the wave Green's functions over NumPy arrays), `cfebi.case_mesh` and
`cfebi.shape_mesh` (meshes as NumPy arrays).
"""

import json
import os
import warnings

import numpy as np

from . import _cfebi
from . import green
from .netcdf import merge_complex_values, read_netcdf, separate_complex_values, to_netcdf

__all__ = ["solve", "results", "case_mesh", "shape_mesh", "green", "to_netcdf", "read_netcdf",
           "separate_complex_values", "merge_complex_values"]


def _case_text(case):
    """The case as JSON text and the folder relative mesh paths start at."""
    if isinstance(case, dict):
        return json.dumps(case), os.getcwd()
    path = os.fspath(case)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    # the folder as cfebi-run makes it (std::filesystem::absolute, not normalised), so that
    # messages naming a mesh path are the same text
    return text, os.path.dirname(os.path.join(os.getcwd(), path))


def _warn(lines):
    for line in lines:
        warnings.warn(line.strip(), RuntimeWarning, stacklevel=3)


def _progress_callback(progress):
    """A callable progress(done, total, omega, seconds), a tqdm-style bar (update(n), total), or
    True for a tqdm bar when tqdm is installed (a line per frequency on stderr otherwise)."""
    if progress is None or progress is False:
        return None
    if progress is True:
        try:
            from tqdm import tqdm
            progress = tqdm(unit="frequency")
        except ImportError:
            import sys

            def line(done, total, omega, seconds):
                print(f"cfebi: [{done}/{total}] omega = {omega:.6g} rad/s: {seconds:.1f} s", file=sys.stderr)
            return line
    if hasattr(progress, "update"):
        bar = progress

        def update(done, total, omega, seconds):
            if getattr(bar, "total", None) != total:
                bar.total = total
            bar.update(1)
        return update
    return progress


def results(case, progress=None):
    """The arrays of one solve (a dict; cfebi's own names and index order, as results.json)."""
    text, case_dir = _case_text(case)
    r = _cfebi.solve(text, case_dir, _progress_callback(progress))
    _warn(r["warnings"])
    return r


def solve(case, progress=None):
    """Solves a case of cfebi-run and returns a Capytaine-style xarray.Dataset.

    case: a dict with the JSON schema of docs/case-file.md, or the path of a case file.
    progress: None; a callable progress(done, total, omega, seconds) called on the calling
        thread after each solved frequency; an object with update(n) (a tqdm bar); or True.

    The GIL is released during the solve; Ctrl-C (KeyboardInterrupt) stops the sweep after
    the frequencies being solved. A bad case raises ValueError with cfebi-run's message.
    """
    import xarray as xr

    r = results(case, progress)
    modes = np.array(r["modes"], dtype=object)
    coords = {
        "omega": ("omega", r["omega"], {"units": "rad/s", "long_name": "angular frequency"}),
        "period": ("omega", r["period"], {"units": "s", "long_name": "wave period 2π/ω"}),
        "wavenumber": ("omega", r["wavenumber"], {"units": "1/m", "long_name": "wavenumber k"}),
        "wave_direction": ("wave_direction", r["wave_direction"],
                           {"units": "rad", "long_name": "direction of propagation, from +x toward +y"}),
        "radiating_dof": ("radiating_dof", modes),
        "influenced_dof": ("influenced_dof", modes),
    }
    # cfebi's A[i, j] is the force in mode i per unit acceleration of mode j: Capytaine's
    # added_mass[radiating_dof=j, influenced_dof=i]
    rad = ("omega", "radiating_dof", "influenced_dof")
    exc = ("omega", "wave_direction", "influenced_dof")
    data = {
        "added_mass": (rad, r["added_mass"].transpose(0, 2, 1), {"units": "kg (kg m, kg m² for rotations)"}),
        "radiation_damping": (rad, r["damping"].transpose(0, 2, 1), {"units": "kg/s (kg m/s, kg m²/s)"}),
        "excitation_force": (exc, r["excitation"],
                             {"units": "N/m (N m/m)", "long_name": "exciting force by pressure integration"}),
        "excitation_force_haskind": (exc, r["excitation_haskind"],
                                     {"units": "N/m (N m/m)", "long_name": "exciting force by the Haskind relation"}),
        "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), r["restoring"], {"units": "N/m (N, N m)"}),
        "inertia_matrix": (("influenced_dof", "radiating_dof"), r["inertia"], {"units": "kg (kg m, kg m²)"}),
        "RAO": (("omega", "wave_direction", "radiating_dof"), r["motions"],
                {"units": "m/m (rad/m)", "long_name": "motion per unit wave amplitude"}),
    }
    if "drift_near_field" in r:
        # the mean drift forces ("output": {"drift": true}), per unit wave amplitude squared, on
        # each body in global axes: drift_dof is each body's surge ... yaw (the first 6 n_bodies
        # mode labels); the far field (momentum flux through the body's box) has surge, sway and
        # yaw only, NaN for heave, roll and pitch, so that near - far lines up
        n_bodies = r["drift_near_field"].shape[2] // 6
        far = np.full(r["drift_near_field"].shape, np.nan)
        for j, k in ((0, 0), (1, 1), (5, 2)):
            far[:, :, j::6] = r["drift_far_field"][:, :, k::3]
        coords["drift_dof"] = ("drift_dof", modes[:6 * n_bodies])
        drift = ("omega", "wave_direction", "drift_dof")
        data["drift_force_near_field"] = (drift, r["drift_near_field"], {
            "units": "N/m² (N m/m²)",
            "long_name": "mean drift force by pressure integration, moments about the reference point"})
        data["drift_force_far_field"] = (drift, far, {
            "units": "N/m² (N m/m²)",
            "long_name": "mean drift force by the momentum flux through the body's box (surge, sway, yaw)"})
    attrs = {
        "rho": r["rho"],
        "g": r["g"],
        "water_depth": r["water_depth"],
        "time_convention": "exp(-i omega t): a complex amplitude X means Re(X exp(-i omega t)), "
                           "as Capytaine; the incident wave elevation is Re(exp(i(k x cos b + k y sin b - omega t)))",
        "symmetry": r["symmetry"],
        "code": "cfebi",
    }
    return xr.Dataset(data_vars=data, coords=coords, attrs=attrs)


def _mesh_arrays(m):
    _warn(m.pop("warnings"))
    m["face_kind"] = np.array(m["face_kind"])
    return m


def case_mesh(case):
    """The mesh of a case (all bodies in their boxes, Hex20 in gmsh order) as NumPy arrays:
    nodes (n, 3), elements (n_elements, 20), faces (n_faces, 8: the nodes of each boundary
    face), face_kind (body, free_surface, box_face, seabed, ...), face_body (body or box id)."""
    text, case_dir = _case_text(case)
    return _mesh_arrays(_cfebi.case_mesh(text, case_dir))


def shape_mesh(shape, mesh_level=1, depth="infinite", wavenumber=1.0, **parameters):
    """The mesh of one canonical shape (docs/case-file.md "bodies": hemisphere, vertical_cylinder,
    bottom_cylinder, barge, horizontal_cylinder, semisubmersible_hull) in its automatic box, as
    case_mesh: e.g. shape_mesh("hemisphere", radius=1.0). The mesh level's element size is set by
    the shortest wavelength 2π/wavenumber."""
    case = {"depth": depth, "mesh_level": mesh_level, "frequencies": {"wavenumber": [wavenumber]},
            "bodies": [dict(shape=shape, **parameters)]}
    return case_mesh(case)
