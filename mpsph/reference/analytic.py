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


def layered_poiseuille_decay_rate(a, H, rho1, mu1, rho2, mu2):
    r"""Slowest decay rate λ1 of the two-layer channel's start-up, u − u_steady ∝ e^{−λ1 t}.

    Each layer's mode solves ρ_k λ u = −μ_k u'' with no slip at its wall:
    :math:`u_1 = A \sin(k_1 y)`, :math:`u_2 = B \sin(k_2 (H - y))`,
    :math:`k_j = \sqrt{λ ρ_j/μ_j}`; continuity of u and of μu' at y = a gives

    .. math:: \mu_1 k_1 \cot(k_1 a) + \mu_2 k_2 \cot(k_2 b) = 0,

    whose left side falls from μ1/a + μ2/b > 0 at λ → 0 to −∞ at the first pole of
    either cotangent: its first root is λ1 (one fluid: λ1 = νπ²/H²). The start-up
    from rest decays by e^{−λ1 t} once the faster modes are gone, which sets how long a
    run must be to compare with the steady profile.
    """
    b = H - a

    def f(lam):
        k1, k2 = math.sqrt(lam * rho1 / mu1), math.sqrt(lam * rho2 / mu2)
        return mu1 * k1 / math.tan(k1 * a) + mu2 * k2 / math.tan(k2 * b)

    pole = min(math.pi ** 2 * mu1 / (rho1 * a * a), math.pi ** 2 * mu2 / (rho2 * b * b))
    lo, hi = 0.0, pole          # f(lo) > 0 > f(hi): bisection to round-off
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def _rt_matrix(n, k, g, rho_h, rho_l, mu_h, mu_l):
    """The interface conditions of one normal mode (see rayleigh_taylor_growth_rate)."""
    q_l = math.sqrt(k * k + n * rho_l / mu_l)
    q_h = math.sqrt(k * k + n * rho_h / mu_h)
    buoy = g * (rho_h - rho_l) / n
    return np.array([
        [1.0, 1.0, -1.0, -1.0],
        [k, q_l, k, q_h],
        [2 * k * k * mu_l, mu_l * (q_l ** 2 + k * k), -2 * k * k * mu_h,
         -mu_h * (q_h ** 2 + k * k)],
        [buoy - rho_l * n / k - 2 * mu_l * k, buoy - 2 * mu_l * q_l,
         -rho_h * n / k - 2 * mu_h * k, -2 * mu_h * q_h]])


def rayleigh_taylor_growth_rate(k, g, rho_heavy, rho_light, mu_heavy, mu_light):
    r"""Linear growth rate n of a Rayleigh–Taylor mode :math:`e^{ikx + nt}` between two
    semi-infinite viscous fluids, heavy above light, no surface tension.

    Derived as in Chandrasekhar (1961), *Hydrodynamic and Hydromagnetic Stability*,
    §92–94: in each fluid the vertical velocity solves
    :math:`(D^2 - k^2)(D^2 - q^2) w = 0`, :math:`q^2 = k^2 + n\rho/\mu`; with the light
    fluid below (y < 0) :math:`w_l = A_l e^{ky} + B_l e^{q_l y}`, above
    :math:`w_h = A_h e^{-ky} + B_h e^{-q_h y}`. At y = 0: continuity of w, of Dw
    (tangential velocity), of the shear stress :math:`\mu (D^2 + k^2) w`, and the normal
    stress balance :math:`[-\delta p + 2\mu Dw]^h_l = -g(\rho_h - \rho_l) w/n` with
    :math:`\delta p = -k^{-2}(\rho n - \mu(D^2 - k^2)) Dw`. n is the positive root of
    the 4 × 4 determinant, found by bisection on :math:`(0, \sqrt{A g k}]`
    (viscosity only slows the inviscid growth :math:`\sqrt{A g k}`, A the Atwood
    number). Checks (tests): the inviscid limit, and a vacuum below the heavy fluid,
    where the determinant reduces to Lamb's free-surface relation with g → −g,
    :math:`(n + 2\nu k^2)^2 - g k = 4\nu^2 k^3 q`.
    """
    if not (k > 0 and g > 0 and rho_heavy > rho_light > 0 and mu_heavy > 0 and mu_light > 0):
        raise ValueError('mpsph: rayleigh_taylor_growth_rate needs k, g, μ > 0 and '
                         'ρ_heavy > ρ_light > 0')
    atwood = (rho_heavy - rho_light) / (rho_heavy + rho_light)
    hi = math.sqrt(atwood * g * k)

    def det(n):
        return np.linalg.det(_rt_matrix(n, k, g, rho_heavy, rho_light, mu_heavy, mu_light))

    lo = hi * 1e-9
    f_lo, f_hi = det(lo), det(hi)
    if f_lo * f_hi > 0:
        raise ValueError('mpsph: no growing Rayleigh–Taylor mode found (stable?)')
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        f_mid = det(mid)
        if f_mid * f_lo > 0:
            lo, f_lo = mid, f_mid
        else:
            hi = mid
        if hi - lo < 1e-13 * hi:
            break
    return 0.5 * (lo + hi)


def sessile_cap(area, theta):
    r"""2D sessile drop without gravity: the circular cap of area A meeting the wall at
    contact angle θ (radians, through the liquid), reference [D]:

    .. math::

        R = \sqrt{\frac{A}{\theta - \sin\theta\cos\theta}}, \qquad
        w = 2R\sin\theta, \qquad h = R(1 - \cos\theta),

    with w the wetted base (the chord on the wall) and h the height. Returns
    ``{'R', 'w', 'h', 'yc'}``, yc = −R cos θ the circle centre's height above the wall.
    """
    if not 0 < theta < math.pi:
        raise ValueError(f"mpsph: contact angle must be in (0, π) (got {theta!r})")
    R = math.sqrt(area / (theta - math.sin(theta) * math.cos(theta)))
    return {'R': R, 'w': 2 * R * math.sin(theta), 'h': R * (1 - math.cos(theta)),
            'yc': -R * math.cos(theta)}


def _young_laplace_2d(b, theta, lc2, n):
    """RK4 in the tangent angle φ from the apex (φ = 0) to the wall (φ = θ): x, z (depth
    below the apex) and the area, for apex curvature b and l_c² (inf: no gravity)."""
    def rhs(phi, s):
        k = b + (s[1] / lc2 if math.isfinite(lc2) else 0.0)
        return np.array([math.cos(phi), math.sin(phi), 2 * s[0] * math.sin(phi)]) / k

    s = np.zeros(3)
    out = [s.copy()]
    # steps clustered at the apex (φ ∝ i³), where a flat puddle's z(φ) is steep
    grid = theta * (np.arange(n + 1) / n) ** 3
    for i in range(n):
        p, dphi = grid[i], grid[i + 1] - grid[i]
        k1 = rhs(p, s)
        k2 = rhs(p + dphi / 2, s + dphi / 2 * k1)
        k3 = rhs(p + dphi / 2, s + dphi / 2 * k2)
        k4 = rhs(p + dphi, s + dphi * k3)
        s = s + dphi / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out.append(s.copy())
    return np.array(out)


def sessile_drop_profile(area, theta, capillary_length=math.inf, n=1000):
    r"""2D sessile drop of area A and contact angle θ (radians) under gravity: the exact
    Young–Laplace shape, integrated (not approximated) from the apex, reference [D].

    With z the depth below the apex and φ the angle of the interface's tangent with
    the wall, the pressure balance :math:`\sigma\kappa = \sigma b + \Delta\rho g z`
    (b: apex curvature) gives, in φ as the independent variable,

    .. math::

        \frac{dx}{d\varphi} = \frac{\cos\varphi}{b + z/l_c^2}, \qquad
        \frac{dz}{d\varphi} = \frac{\sin\varphi}{b + z/l_c^2}, \qquad
        \frac{dA}{d\varphi} = 2x\frac{dz}{d\varphi}, \qquad
        l_c = \sqrt{\sigma/(\Delta\rho g)},

    from φ = 0 (apex, x = z = 0) to φ = θ (the wall, at z = h). b is found by
    bisection (in log b) so that A(θ) equals ``area``; RK4 with ``n`` steps in φ,
    clustered at the apex.
    ``capillary_length`` = inf gives the circular cap of :func:`sessile_cap`; a large
    puddle (A ≫ l_c²) tends to :math:`h_\infty = 2 l_c\sin(\theta/2)`.

    Returns ``{'x', 'y', 'h', 'w', 'apex_curvature'}``: the right half of the profile
    from the apex down to the wall (y = height above the wall), its height and the
    wetted base width 2 x(θ).
    """
    if not 0 < theta < math.pi:
        raise ValueError(f"mpsph: contact angle must be in (0, π) (got {theta!r})")
    if area <= 0 or not capillary_length > 0:
        raise ValueError("mpsph: area and capillary_length must be > 0")
    lc2 = capillary_length ** 2

    def area_of(b):
        return _young_laplace_2d(b, theta, lc2, n)[-1, 2]

    # no gravity: A(b) = A_cap/b² exactly; bracket around that and bisect in log b
    b0 = math.sqrt((theta - math.sin(theta) * math.cos(theta)) / area)
    lo, hi = math.log(b0) - 600.0, math.log(b0) + 1e-9
    if area_of(math.exp(hi)) > area:
        hi = math.log(b0) + 5.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if area_of(math.exp(mid)) > area:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-13:
            break
    b = math.exp(0.5 * (lo + hi))
    prof = _young_laplace_2d(b, theta, lc2, n)
    h = float(prof[-1, 1])
    return {'x': prof[:, 0], 'y': h - prof[:, 1], 'h': h, 'w': 2 * float(prof[-1, 0]),
            'apex_curvature': b}
