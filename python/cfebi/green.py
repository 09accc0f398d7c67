"""The wave Green's functions of cfebi over NumPy arrays (docs/python.md "Green's functions").

    g = cfebi.green.finite_depth(nu, depth)       # or cfebi.green.deep_water(nu)
    v = g.evaluate(R, z, zeta)                      # arrays broadcast against each other
    v.value, v.d_dR, v.d_dz, v.d_dzeta              # complex arrays of the broadcast shape

G is cfebi's: normalised so that ∇²G = −4πδ (G = 1/r + …, docs/theory.md), a function of the
horizontal distance R between field and source points, the field point's z and the source
point's ζ (z up, mean free surface z = 0). Capytaine's Green function is −G/(4π).
Each value is the C++ evaluate() of the same point, bit for bit.
"""

from collections import namedtuple

import numpy as np

from . import _cfebi

GreenValues = namedtuple("GreenValues", ["value", "d_dR", "d_dz", "d_dzeta"])


class _Green:
    def __init__(self, impl):
        self._impl = impl

    @property
    def nu(self):
        """ν = ω²/g [1/m]."""
        return self._impl.nu

    def evaluate(self, R, z, zeta):
        """G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ at (R, z, ζ), as a GreenValues of complex arrays."""
        R, z, zeta = np.broadcast_arrays(np.asarray(R, dtype=float), np.asarray(z, dtype=float),
                                         np.asarray(zeta, dtype=float))
        shape = R.shape
        out = self._impl.evaluate(np.ascontiguousarray(R).ravel(), np.ascontiguousarray(z).ravel(),
                                  np.ascontiguousarray(zeta).ravel())
        return GreenValues(*(out[i].reshape(shape) for i in range(4)))


class FiniteDepth(_Green):
    """The finite-depth wave Green's function for ν = ω²/g and water depth d."""

    def __init__(self, nu, depth):
        super().__init__(_cfebi.FiniteDepthGreen(float(nu), float(depth)))

    @property
    def depth(self):
        return self._impl.depth

    @property
    def wavenumber(self):
        """k with ν = k tanh kd."""
        return self._impl.wavenumber


class DeepWater(_Green):
    """The infinite-depth wave Green's function for ν = ω²/g."""

    def __init__(self, nu):
        super().__init__(_cfebi.InfiniteDepthGreen(float(nu)))

    @property
    def wavenumber(self):
        return self._impl.nu


def finite_depth(nu, depth):
    """The finite-depth Green's function (ν [1/m], depth [m])."""
    return FiniteDepth(nu, depth)


def deep_water(nu):
    """The infinite-depth Green's function (ν [1/m])."""
    return DeepWater(nu)


infinite_depth = deep_water
