"""NetCDF files of cfebi's datasets. NetCDF has no complex type: each complex variable is stored
as a real one with an extra last dimension `complex` of coordinates "re", "im" (the layout
Capytaine's separate_complex_values writes), and merged back when read."""

import numpy as np


def separate_complex_values(ds):
    """A copy of ds in which each complex variable has a last dimension complex = [re, im]."""
    import xarray as xr

    ds = ds.copy()
    for name in list(ds.data_vars):
        v = ds[name]
        if np.iscomplexobj(v.values):
            parts = xr.concat([v.real, v.imag], dim="complex")
            parts = parts.transpose(*v.dims, "complex")
            parts.attrs = dict(v.attrs)
            ds[name] = parts
    if "complex" in ds.dims:
        ds = ds.assign_coords(complex=["re", "im"])
    return ds


def merge_complex_values(ds):
    """The inverse of separate_complex_values."""
    if "complex" not in ds.dims:
        return ds
    ds = ds.copy()
    for name in list(ds.data_vars):
        v = ds[name]
        if "complex" in v.dims:
            merged = v.sel(complex="re") + 1j * v.sel(complex="im")
            merged.attrs = dict(v.attrs)
            ds[name] = merged.drop_vars("complex", errors="ignore")
    return ds.drop_vars("complex", errors="ignore")


def to_netcdf(ds, path, **kwargs):
    """Writes ds (complex values split into re, im; string coordinates as strings)."""
    out = separate_complex_values(ds)
    for name in ("radiating_dof", "influenced_dof"):
        if name in out.coords:
            out = out.assign_coords({name: out[name].values.astype(str)})
    out.to_netcdf(path, **kwargs)


def read_netcdf(path):
    """Reads a file of to_netcdf back into a dataset with complex values."""
    import xarray as xr

    with xr.open_dataset(path) as f:
        ds = f.load()
    return merge_complex_values(ds)
