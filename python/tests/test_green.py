"""cfebi.green against the C++ Green's functions, bit for bit (tests/green_reference.cpp)."""

import os
import subprocess

import numpy as np
import pytest

import cfebi


def reference(kind_line, R, z, zeta):
    """G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ of the C++ evaluate() at each point (exact: hexadecimal floats)."""
    exe = os.environ.get("CFEBI_GREEN_REFERENCE")
    if not exe or not os.path.exists(exe):
        pytest.skip("CFEBI_GREEN_REFERENCE is not set")
    # repr() of a float reads back to the same double in C++ (shortest round-trip digits)
    text = kind_line + "\n" + "\n".join(f"{r!r} {a!r} {b!r}" for r, a, b in zip(R, z, zeta)) + "\n"
    out = subprocess.run([exe], input=text, capture_output=True, text=True, check=True).stdout
    rows = [[float.fromhex(v) for v in line.split()] for line in out.splitlines()]
    v = np.array(rows)
    return [v[:, 2 * i] + 1j * v[:, 2 * i + 1] for i in range(4)]


def points(depth, n=400, seed=5):
    """Field and source points over every form of the functions: R from 1e-3 to 4 depths (the
    tables at R ≤ d, the integral form and the series beyond), z, ζ through the water."""
    rng = np.random.default_rng(seed)
    R = np.concatenate([np.geomspace(1e-3, 4 * depth, n // 2), rng.uniform(0, 4 * depth, n // 2)])
    z = -rng.uniform(0, 0.999 * depth, n)
    zeta = -rng.uniform(0, 0.999 * depth, n)
    z[:10] = 0.0   # on the free surface
    return R, z, zeta


@pytest.mark.parametrize("nu, depth", [(0.3, 5.0), (1.0, 3.0), (2.0, 20.0)])
def test_finite_depth_equals_the_cpp_function_bit_for_bit(nu, depth):
    R, z, zeta = points(depth)
    v = cfebi.green.finite_depth(nu, depth).evaluate(R, z, zeta)
    expected = reference(f"finite {nu!r} {depth!r}", R, z, zeta)
    for got, want in zip(v, expected):
        np.testing.assert_array_equal(got, want)


@pytest.mark.parametrize("nu", [0.1, 1.0, 4.0])
def test_deep_water_equals_the_cpp_function_bit_for_bit(nu):
    R, z, zeta = points(8.0 / nu)
    v = cfebi.green.deep_water(nu).evaluate(R, z, zeta)
    expected = reference(f"deep {nu!r}", R, z, zeta)
    for got, want in zip(v, expected):
        np.testing.assert_array_equal(got, want)


def test_evaluate_broadcasts_its_arguments():
    g = cfebi.green.finite_depth(1.0, 3.0)
    R = np.linspace(0.1, 5.0, 6).reshape(2, 3)
    v = g.evaluate(R, -0.5, np.array([-1.0, -2.0, -0.3]))
    assert v.value.shape == (2, 3) and v.d_dzeta.shape == (2, 3)
    one = g.evaluate(R[1, 2], -0.5, -0.3)
    assert one.value.shape == ()
    assert one.value == v.value[1, 2]
    assert g.wavenumber * np.tanh(g.wavenumber * 3.0) == pytest.approx(1.0, rel=1e-14)


def test_bad_arguments_raise_value_error():
    with pytest.raises(ValueError, match="depth"):
        cfebi.green.finite_depth(1.0, -3.0)
    with pytest.raises(ValueError, match="nu"):
        cfebi.green.deep_water(0.0)
    # a point outside the water: the kernel's own check, raised after the GIL is taken back
    with pytest.raises(ValueError, match="R = -1"):
        cfebi.green.finite_depth(1.0, 3.0).evaluate([1.0, -1.0], -0.5, -0.5)
    with pytest.raises(ValueError, match="z = 0.5"):
        cfebi.green.finite_depth(1.0, 3.0).evaluate(1.0, 0.5, -0.5)


def test_the_mesh_of_a_canonical_shape():
    m = cfebi.shape_mesh("hemisphere", radius=1.0)
    assert m["nodes"].shape[1] == 3 and m["elements"].shape[1] == 20
    body = m["faces"][m["face_kind"] == "body"]
    assert len(body) > 0
    r = np.linalg.norm(m["nodes"][np.unique(body)], axis=1)
    np.testing.assert_allclose(r, 1.0, rtol=1e-3)   # mid-edge nodes fitted to the mean, O(h⁴) off
    assert m["elements"].max() == len(m["nodes"]) - 1
    assert set(m["face_kind"]) >= {"body", "free_surface", "box_face"}
