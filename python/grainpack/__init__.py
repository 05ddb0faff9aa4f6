# SPDX-License-Identifier: BSD-3-Clause
"""libgrainpack for Python: the packing fraction g(chi, St) of settled equiaxed grains
(Olmedilla et al., Phys. Rev. E 97, 012910, 2018), shape parameters of dendritic and globular
envelopes and their inverses, Stokes numbers and settling speeds, and table reading.

    >>> import grainpack, numpy as np
    >>> t = grainpack.Table.builtin()
    >>> g = t.packing_fraction(np.linspace(0.5, 1, 6), 1e-2)
"""


class ClampedWarning(UserWarning):
    """Some input lay outside the table and was evaluated at its edge (range='clamp')."""


from ._core import (Error, Table, correlation_eq11, dendrite_shape, dendrite_theta_from_chi,  # noqa: E402
                    drag_coefficient, free_fall_velocity, globular_shape, globular_xi_from_chi,
                    settling_velocity, spheroid_shape, stokes_number, stokes_number_settling, version)

__all__ = ["ClampedWarning", "Error", "Table", "correlation_eq11", "dendrite_shape", "dendrite_theta_from_chi",
           "drag_coefficient", "free_fall_velocity", "globular_shape", "globular_xi_from_chi", "settling_velocity",
           "spheroid_shape", "stokes_number", "stokes_number_settling", "version"]
__version__ = version()
