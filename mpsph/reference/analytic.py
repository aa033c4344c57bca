"""Exact formulas used as references (see ``shared/reference/README.md``, marks [D])."""
import math

import numpy as np


def laplace_pressure_jump(sigma, radius, dim=2):
    r"""Laplace law: :math:`\Delta p = \sigma/R` in 2D, :math:`2\sigma/R` in 3D."""
    return (dim - 1) * sigma / radius


def squircle_equilibrium(side):
    r"""Square drop of side L relaxed to a circle of equal area (2D).

    Returns ``(R_eq, S_eq)`` with :math:`R_{eq} = L/\sqrt{\pi}` and
    :math:`S_{eq} = 2\pi R_{eq}`.
    """
    r = side / math.sqrt(math.pi)
    return r, 2 * math.pi * r


def layered_poiseuille_velocity(y, a, H, mu1, mu2, f1, f2=None):
    r"""Steady two-layer channel flow driven by body forces per volume.

    Fluid 1 (:math:`\mu_1`, force :math:`f_1`) in :math:`0<y<a`, fluid 2 in
    :math:`a<y<H`, :math:`b = H - a`, walls at rest. Interface velocity

    .. math:: u_i = \frac{(f_1 a + f_2 b)/2}{\mu_1/a + \mu_2/b},

    :math:`u_1 = \frac{f_1}{2\mu_1} y (a - y) + u_i y/a`,
    :math:`u_2 = \frac{f_2}{2\mu_2}(y-a)(H-y) + u_i (H - y)/b`.

    Derivation: each layer satisfies :math:`\mu_k u'' = -f_k`; no slip at
    both walls, continuity of u and of the shear stress :math:`\mu u'` at
    :math:`y = a` give the two constants. Check values (a = 0.5, H = 1,
    μ1 = 1, μ2 = 0.1, f = 1): u(0.25) = 0.144886, u(0.5) = 0.227273,
    u(0.75) = 0.426136.
    """
    f2 = f1 if f2 is None else f2
    y = np.asarray(y, dtype=float)
    b = H - a
    ui = 0.5 * (f1 * a + f2 * b) / (mu1 / a + mu2 / b)
    u1 = f1 / (2 * mu1) * y * (a - y) + ui * y / a
    u2 = f2 / (2 * mu2) * (y - a) * (H - y) + ui * (H - y) / b
    return np.where(y <= a, u1, u2)
