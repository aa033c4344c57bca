"""Density, EOS, momentum and wall equations alone against analytic fields."""
import numpy as np
import pytest
from pysph.base.kernels import QuinticSpline, WendlandQuintic
from pysph.sph.equation import Group

from mpsph.equations.density import (ContinuityNumberDensity, DensityDiffusionMolteni,
                                     NumberDensitySummation)
from mpsph.equations.eos import TaitEOSPhase
from mpsph.equations.momentum import (PressureForceNumberDensity,
                                      ViscousForceHarmonicMean)
from mpsph.equations.walls import WallExtrapolationAdami
from tests.helpers import evaluate, fluid_array, lattice, periodic

WQ = WendlandQuintic(dim=2)


def inner(pa, lo=0.25, hi=0.75):
    return (pa.x > lo) & (pa.x < hi) & (pa.y > lo) & (pa.y < hi)


def test_number_density_on_a_lattice_and_eos():
    n, dx = 32, 1.0 / 32
    x, y = lattice(n, dx)
    pa = fluid_array('f', x, y, dx, rho=1000.0)
    evaluate([pa], [Group(equations=[
        NumberDensitySummation(dest='f', sources=['f']),
        TaitEOSPhase(dest='f', sources=None, rho0=1000.0, c0=10.0, gamma=7.0, p_b=5.0)],
        real=False)], WQ, domain=periodic(1.0))
    theta = pa.theta * dx * dx
    assert np.allclose(theta, theta[0], rtol=1e-12)        # uniform lattice
    assert abs(theta[0] - 1.0051) < 2e-4                   # the kernel's lattice sum
    ratio = pa.rho / 1000.0
    expect = 10.0 ** 2 * 1000.0 / 7.0 * (ratio ** 7 - 1.0) + 5.0
    assert np.allclose(pa.p, expect, rtol=1e-12)


@pytest.mark.parametrize('jitter', [0.0, 0.05])
def test_continuity_is_zero_order_consistent_and_gives_the_divergence(jitter, rng):
    n, dx = 40, 1.0 / 40
    x, y = lattice(n, dx, jitter, rng)
    pa = fluid_array('f', x, y, dx)
    pa.u[:] = 3.0 + 0.2 * pa.x                              # uniform stream + linear part
    pa.v[:] = -1.0 + 0.5 * pa.y
    evaluate([pa], [Group(equations=[NumberDensitySummation(dest='f', sources=['f'])],
                          real=False),
                    Group(equations=[ContinuityNumberDensity(dest='f', sources=['f'])])], WQ)
    m = inner(pa)
    exact = -pa.rho[m] * 0.7
    assert np.max(np.abs(pa.arho[m] - exact)) / 0.7 < (0.01 if jitter == 0 else 0.05)


def test_delta_sph_diffusion_is_the_laplacian_of_density():
    n, dx = 40, 1.0 / 40
    x, y = lattice(n, dx)
    pa = fluid_array('f', x, y, dx, hdx=1.0)
    pa.rho[:] = 1.0 + 0.001 * (pa.x ** 2 + pa.y ** 2)       # ∇²ρ = 0.004
    evaluate([pa], [Group(equations=[DensityDiffusionMolteni(dest='f', sources=['f'],
                                                             delta=0.1, c0=10.0)])],
             QuinticSpline(dim=2))
    m = inner(pa)
    exact = 0.1 * pa.h[m] * 10.0 * 0.004
    # the Brookshaw Laplacian's lattice error: 2.5-3.7 % for Wendland C2 at h = 1.5 dx
    assert np.max(np.abs(pa.arho[m] / exact - 1.0)) < 0.02


def periodic_fluid(n=32, kernel_hdx=1.5, rho=1.0):
    dx = 1.0 / n
    x, y = lattice(n, dx)
    return fluid_array('f', x, y, dx, hdx=kernel_hdx, rho=rho), dx


def density_group():
    return Group(equations=[NumberDensitySummation(dest='f', sources=['f'])], real=False)


def test_pressure_term_against_a_sine_pressure():
    pa, dx = periodic_fluid(rho=2.0)
    k = 2 * np.pi
    evaluate([pa], [density_group()], WQ, domain=periodic(1.0))
    pa.p[:] = 10.0 + np.sin(k * pa.x)
    evaluate([pa], [Group(equations=[PressureForceNumberDensity(dest='f', sources=['f'])])],
             WQ, domain=periodic(1.0))
    exact = -k * np.cos(k * pa.x) / pa.rho
    assert np.max(np.abs(pa.au - exact)) / k < 0.02
    assert np.max(np.abs(pa.av)) < 1e-10


@pytest.mark.parametrize('kernel, hdx, tol', [(QuinticSpline(dim=2), 1.0, 0.015),
                                             (WQ, 1.5, 0.03)])
def test_viscous_term_against_a_shear_wave(kernel, hdx, tol):
    pa, dx = periodic_fluid(kernel_hdx=hdx)
    k = 2 * np.pi
    pa.mu[:] = 0.1
    pa.u[:] = np.sin(k * pa.y)
    evaluate([pa], [density_group(), Group(equations=[
        PressureForceNumberDensity(dest='f', sources=['f']),
        ViscousForceHarmonicMean(dest='f', sources=['f'])])], kernel, domain=periodic(1.0))
    exact = -0.1 * k * k * np.sin(k * pa.y) / pa.rho
    # measured: 1.1 % (quintic, h = dx), 2.6 % (Wendland C2, h = 1.5 dx; its
    # lattice sampling error, the reason layered_poiseuille uses the quintic)
    assert np.max(np.abs(pa.au - exact)) / (0.1 * k * k) < tol


def test_harmonic_mean_viscosity_keeps_stress_continuous_at_an_interface():
    """Piecewise-linear shear u(y) with μ u' = 1 on both sides of μ1/μ2 = 10: the exact
    viscous acceleration is zero everywhere; the harmonic mean reproduces it at the
    interface, the arithmetic mean would not."""
    n, dx = 40, 1.0 / 40
    x, y = lattice(n, dx)
    low = y < 0.5
    a = fluid_array('lo', x[low], y[low], dx, hdx=1.0)
    b = fluid_array('hi', x[~low], y[~low], dx, hdx=1.0)
    a.mu[:], b.mu[:] = 1.0, 0.1
    a.u[:] = a.y / 1.0
    b.u[:] = 0.5 + (b.y - 0.5) / 0.1
    names = ['lo', 'hi']
    groups = [Group(equations=[NumberDensitySummation(dest=d, sources=names) for d in names],
                    real=False),
              Group(equations=[e for d in names for e in (
                  PressureForceNumberDensity(dest=d, sources=names),
                  ViscousForceHarmonicMean(dest=d, sources=names))])]
    evaluate([a, b], groups, QuinticSpline(dim=2))
    near = [np.abs(pa.y - 0.5) < 3 * dx for pa in (a, b)]
    core = [(pa.x > 0.2) & (pa.x < 0.8) for pa in (a, b)]
    worst = max(np.max(np.abs(pa.au[m & c])) for pa, m, c in zip((a, b), near, core))
    # scale: one side's μ|u'|/(ρ h) = 1/(1·dx) = 40
    assert worst < 0.05 * 40, worst


def test_wall_pressure_extrapolation_is_exact_for_hydrostatics():
    n, dx, g, rho = 30, 1.0 / 30, -9.81, 1000.0
    x, y = lattice(n, dx)
    fl = y > 0.3
    f = fluid_array('f', x[fl], y[fl], dx, rho=rho)
    f.p[:] = rho * (-g) * (1.0 - f.y)                     # free surface at y = 1
    from pysph.base.utils import get_particle_array
    w = get_particle_array(name='w', x=x[~fl], y=y[~fl], h=1.5 * dx, m=rho * dx * dx, rho=rho)
    w.u[:] = 0.7                                           # a sliding wall
    evaluate([f, w], [Group(equations=[WallExtrapolationAdami(dest='w', sources=['f'],
                                                             gy=g)])], WQ)
    m = (w.y > 0.3 - 2.5 * dx) & (w.x > 0.25) & (w.x < 0.75)   # within the support
    exact = rho * (-g) * (1.0 - w.y[m])
    assert np.max(np.abs(w.p[m] - exact)) / np.max(exact) < 1e-10
    assert np.allclose(w.ug[m], 1.4) and np.allclose(w.vg[m], 0.0)


def test_density_weighted_pressure_equals_theta_form_at_equal_density():
    from mpsph.equations.momentum import PressureForceDensityWeighted
    out = []
    for cls in (PressureForceNumberDensity, PressureForceDensityWeighted):
        pa, dx = periodic_fluid(rho=2.0)
        evaluate([pa], [density_group()], WQ, domain=periodic(1.0))
        pa.p[:] = 10.0 + np.sin(2 * np.pi * pa.x)
        evaluate([pa], [Group(equations=[cls(dest='f', sources=['f'])])], WQ,
                 domain=periodic(1.0))
        out.append(pa.au.copy())
    assert np.allclose(out[0], out[1], rtol=1e-12, atol=1e-12)

