"""Reference formulas and data against independent checks."""
import math

import numpy as np
import pytest

from mpsph.reference import (HYSING_CASE1, HYSING_CASE1_POINTS, bubble_numbers, from_eo_mo,
                             hysing_case1_series, rayleigh_taylor_growth_rate, sessile_cap,
                             sessile_drop_profile)

K = 2 * math.pi


def test_rt_growth_rate_inviscid_limit():
    atwood = 0.8 / 2.8
    for nu in (1e-10, 1e-12):
        n = rayleigh_taylor_growth_rate(K, 1.0, 1.8, 1.0, 1.8 * nu, nu)
        # the viscous correction vanishes like sqrt(nu)
        assert n == pytest.approx(math.sqrt(atwood * K), rel=40 * math.sqrt(nu))


def test_rt_growth_rate_over_vacuum_is_lambs_free_surface_relation():
    """Heavy fluid over (almost) nothing: (n + 2νk²)² − gk = 4ν²k³q, q² = k² + n/ν
    (Lamb's viscous free-surface relation with g → −g), independent of the 4 × 4 form."""
    for nu in (0.01, 0.05, 0.2):
        n = rayleigh_taylor_growth_rate(K, 1.0, 1.0, 1e-9, nu, 1e-11)
        q = math.sqrt(K * K + n / nu)
        assert (n + 2 * nu * K * K) ** 2 - K == pytest.approx(4 * nu * nu * K ** 3 * q, rel=1e-6)


def test_rt_growth_rate_of_the_default_case_and_its_monotony():
    nu = 1 / 420
    n = rayleigh_taylor_growth_rate(K, 1.0, 1.8, 1.0, 1.8 * nu, nu)
    assert n == pytest.approx(1.14463, rel=1e-5)
    # more viscosity grows slower; the often-quoted sqrt(Agk + ν²k⁴) − νk² is 9 % off
    assert rayleigh_taylor_growth_rate(K, 1.0, 1.8, 1.0, 3.6 * nu, 2 * nu) < n
    approx = math.sqrt(0.8 / 2.8 * K + nu ** 2 * K ** 4) - nu * K ** 2
    assert approx / n - 1 > 0.08
    with pytest.raises(ValueError):
        rayleigh_taylor_growth_rate(K, 1.0, 1.0, 1.8, nu, nu)     # light above: stable


def test_hysing_series_matches_its_point_values():
    t, c, yc, vc = hysing_case1_series()
    pts = HYSING_CASE1_POINTS
    assert c.min() == pytest.approx(pts['c_min'], abs=1e-4)
    assert t[np.argmin(c)] == pytest.approx(pts['t_c_min'], abs=0.02)
    assert vc.max() == pytest.approx(pts['V_c_max'], abs=1e-4)
    assert yc[-1] == pytest.approx(pts['y_c_end'], abs=1e-3)


def test_bubble_numbers_round_trip_and_hysing_values():
    h = HYSING_CASE1
    nums = bubble_numbers(h['rho1'], h['mu1'], h['sigma'], h['g'], 2 * h['radius'])
    assert nums['Eo'] == pytest.approx(10.0) and nums['Ar'] == pytest.approx(35.0)
    sigma, mu = from_eo_mo(nums['Eo'], nums['Mo'], h['rho1'], h['g'], 2 * h['radius'])
    assert (sigma, mu) == pytest.approx((h['sigma'], h['mu1']))
    assert from_eo_mo(nums['Eo'], None, h['rho1'], h['g'], 2 * h['radius']) == (
        pytest.approx(h['sigma']), None)


@pytest.mark.parametrize('theta_deg', [20, 50, 90, 150])
def test_sessile_cap_geometry(theta_deg):
    th = math.radians(theta_deg)
    cap = sessile_cap(1.3, th)
    R = cap['R']
    # area of the circular segment below the chord, above the wall
    assert R * R * (th - math.sin(th) * math.cos(th)) == pytest.approx(1.3, rel=1e-12)
    # the chord and height of a circle whose centre is at yc
    assert cap['w'] == pytest.approx(2 * math.sqrt(R * R - cap['yc'] ** 2), rel=1e-12)
    assert cap['h'] == pytest.approx(R + cap['yc'], rel=1e-12)


@pytest.mark.parametrize('theta_deg', [30, 50, 150])
def test_young_laplace_without_gravity_is_the_cap(theta_deg):
    th = math.radians(theta_deg)
    prof = sessile_drop_profile(math.pi / 2, th)
    cap = sessile_cap(math.pi / 2, th)
    assert prof['h'] == pytest.approx(cap['h'], rel=1e-9)
    assert prof['w'] == pytest.approx(cap['w'], rel=1e-9)
    assert prof['apex_curvature'] == pytest.approx(1 / cap['R'], rel=1e-9)
    # every profile point on the circle
    r = np.hypot(prof['x'], prof['y'] - cap['yc'])
    assert np.max(np.abs(r - cap['R'])) < 1e-9


def test_young_laplace_with_gravity_keeps_the_area_and_flattens_to_the_puddle():
    th = math.radians(50)
    area = math.pi / 2
    heights = []
    for eo in (1.0, 10.0, 100.0):
        lc = 2.0 / math.sqrt(eo)
        prof = sessile_drop_profile(area, th, lc)
        # the profile's own area (trapezoids over the right half, doubled)
        x, y = prof['x'], prof['y']
        a = -2 * np.trapezoid(x, y)
        assert a == pytest.approx(area, rel=1e-5)
        # the wall angle: the last segment's slope (a secant over the last RK4 step,
        # 3θ/n wide in φ: off by about half of it, 0.075°)
        slope = math.atan2(y[-2] - y[-1], x[-1] - x[-2])
        assert math.degrees(slope) == pytest.approx(50.0, abs=0.1)
        heights.append(prof['h'])
    assert heights[0] > heights[1] > heights[2]
    # a large puddle: h → 2 l_c sin(θ/2)
    lc = 0.1
    assert sessile_drop_profile(20.0, th, lc)['h'] == pytest.approx(
        2 * lc * math.sin(th / 2), rel=1e-6)


def test_sessile_references_reject_bad_angles():
    for bad in (0.0, math.pi, -0.1):
        with pytest.raises(ValueError, match='contact angle'):
            sessile_cap(1.0, bad)
        with pytest.raises(ValueError, match='contact angle'):
            sessile_drop_profile(1.0, bad)


def test_layered_channel_decay_rate_is_the_one_fluid_rate_and_solves_the_matching():
    """One fluid (any interface height): λ1 = νπ²/H². Two layers: the root of
    μ1k1 cot(k1a) + μ2k2 cot(k2b), between the limits of the layers alone."""
    from mpsph.reference import layered_poiseuille_decay_rate
    for a in (0.3, 0.5, 0.8):
        assert layered_poiseuille_decay_rate(a, 1.0, 2.0, 0.5, 2.0, 0.5) == pytest.approx(
            0.25 * math.pi ** 2, rel=1e-12)
    a, b, rho1, mu1, rho2, mu2 = 0.5, 0.5, 1.0, 1.0, 1e-2, 0.1
    lam = layered_poiseuille_decay_rate(a, a + b, rho1, mu1, rho2, mu2)
    k1, k2 = math.sqrt(lam * rho1 / mu1), math.sqrt(lam * rho2 / mu2)
    assert abs(mu1 * k1 / math.tan(k1 * a) + mu2 * k2 / math.tan(k2 * b)) < 1e-8 * mu1 / a
    # against a finite-difference eigenvalue of ρλu = −(μu')' (μ at the half nodes, the
    # interface on one), independent of the matching condition: second order in Δ
    n = 1201
    dy = (a + b) / n
    y = dy * np.arange(1, n)
    mid = dy * (np.arange(n) + 0.5)
    mu = np.where(mid < a, mu1, mu2)
    rho = np.where(y < a, rho1, rho2)
    k = (np.diag(mu[:-1] + mu[1:]) - np.diag(mu[1:-1], 1) - np.diag(mu[1:-1], -1)) / dy ** 2
    s = 1 / np.sqrt(rho)
    lam_fd = np.linalg.eigvalsh(s[:, None] * k * s[None, :])[0]
    assert lam == pytest.approx(lam_fd, rel=1e-4)
