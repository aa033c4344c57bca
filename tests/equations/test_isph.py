"""The ISPH pressure Poisson solver (PCG) and the density correction alone."""
import numpy as np
import pytest
from pysph.base.nnps import DomainManager
from pysph.sph.equation import Equation, Group
from pysph.tools.sph_evaluator import SPHEvaluator

from mpsph.domain import NoSlipMirrorDomainManager
from mpsph.equations.isph import DensityCorrectionDisplacement, DensityDeficitRHS
from mpsph.schemes.groups import name_groups
from mpsph.schemes.isph import ISPHProjectionScheme
from tests.helpers import evaluate, lattice


class SetPoissonTestRHS(Equation):
    """b = the analytic right-hand side, ρ^p = ρ, zero initial guess."""

    def initialize(self, d_idx, d_rhs, d_rhop, d_rho, d_ps, d_bex):
        d_rhs[d_idx] = d_bex[d_idx]
        d_rhop[d_idx] = d_rho[d_idx]
        d_ps[d_idx] = 0.0


def mirror_box():
    dm = DomainManager(xmin=0, xmax=1, ymin=0, ymax=1, mirror_in_x=True, mirror_in_y=True)
    dm.manager = NoSlipMirrorDomainManager(xmin=0, xmax=1, ymin=0, ymax=1,
                                           backend='cython')
    return dm


def real_values(pa, name):
    return pa.get_carray(name).get_npy_array()[pa.get_carray('tag').get_npy_array() == 0]


def cosine_problem(n, wall_model, jitter=0.0, tolerance=1e-10, seed=1):
    """K p = b for p = cos πx cos πy in the unit box (∂p/∂n = 0 on every wall):
    b = −∇²p/ρ = 2π² p (ρ = 1). Returns the scheme, the array and p."""
    dx = 1.0 / n
    s = ISPHProjectionScheme(dx=dx, wall_model=wall_model, tolerance=tolerance,
                             max_iterations=5000)
    x, y = lattice(n, dx, jitter, np.random.default_rng(seed))
    pa = s.make_fluid_array(x=x, y=y)
    p = np.cos(np.pi * x) * np.cos(np.pi * y)
    pa.add_property('bex')
    pa.bex[:] = 2 * np.pi ** 2 * p
    groups = s._density_groups() + s._ppe_groups(
        [SetPoissonTestRHS(dest='fluid', sources=None)])
    evaluate([pa], groups, s.get_kernel(),
             domain=mirror_box() if wall_model == 'ghost' else None)
    return s, pa, p


def lattice_eigenvalue(n):
    """The discrete K's eigenvalue for cos πx cos πy on the infinite lattice (quintic
    spline, h = Δx, ρ = 1): Σ_b c_ab (1 − cos(πX_b) cos(πY_b))."""
    from pysph.base.kernels import QuinticSpline
    k, dx = QuinticSpline(dim=2), 1.0 / n
    ax = np.arange(-4, 5) * dx
    X, Y = [a.ravel() for a in np.meshgrid(ax, ax)]
    theta = sum(k.kernel([0.0, 0.0, 0.0], float(r), dx) for r in np.hypot(X, Y))
    rho, lam = dx * dx * theta, 0.0
    for xb, yb in zip(X, Y):
        r = np.hypot(xb, yb)
        if r == 0:
            continue
        g = [0.0, 0.0, 0.0]
        k.gradient([xb, yb, 0.0], float(r), dx, g)
        c = -8 * dx * dx * (xb * g[0] + yb * g[1]) / ((2 * rho) ** 2 * (r * r + 0.01 * dx * dx))
        lam += c * (1 - np.cos(np.pi * xb) * np.cos(np.pi * yb))
    return lam


@pytest.mark.parametrize('n', [20, 40])
def test_mirror_neumann_poisson_solution_is_the_discrete_one(n):
    """On the lattice the cosine is an eigenvector of K with mirror walls: the solution
    is p·2π²/λ to the solver tolerance, and λ is 2π² to 1.2 % (n = 20) and 0.77 % (40),
    the operator's η²/kernel-moment floor (as for the heat equation)."""
    s, pa, p = cosine_problem(n, 'ghost')
    assert pa.cg[4] < 1e-10                        # relative residual reached
    lam = lattice_eigenvalue(n)
    ps = real_values(pa, 'ps')
    want = p * 2 * np.pi ** 2 / lam
    assert np.abs((ps - ps.mean()) - (want - want.mean())).max() < 1e-8
    err = np.abs((ps - ps.mean()) - p).max()
    assert err < {20: 0.013, 40: 0.008}[n], err


def test_poisson_on_a_jittered_lattice_converges():
    """Particles jittered by ±0.1Δx: PCG reaches 1e-10 in 140 iterations (measured) and
    the solution is within 2.1 % of the continuum one."""
    s, pa, p = cosine_problem(40, 'ghost', jitter=0.1)
    assert pa.cg[4] < 1e-10 and pa.cg[5] < 300, (pa.cg[4], pa.cg[5])
    ps = real_values(pa, 'ps')
    err = np.abs((ps - ps.mean()) - (p - p.mean())).max()
    assert err < 0.03, err


def test_zero_flux_walls_without_ghosts():
    """No mirror ghosts (the dummy-wall PPE: wall particles are not in K): the kernel is
    truncated at the walls, which is still a zero-flux (Neumann) condition for the
    SPH flux sum; first order near the walls: 5.8 % (n = 20) and 2.9 % (40), measured."""
    errs = {}
    for n in (20, 40):
        s, pa, p = cosine_problem(n, 'dummy')
        assert pa.cg[4] < 1e-10
        ps = real_values(pa, 'ps')
        errs[n] = np.abs((ps - ps.mean()) - (p - p.mean())).max()
    assert errs[20] < 0.07 and errs[40] < 0.035 and errs[40] < 0.6 * errs[20], errs


def test_density_correction_removes_a_smooth_density_error():
    """Lattice jittered by ±0.05Δx and squeezed towards x = 1/2 by 5 %: one density
    correction (second PPE + displacement) takes the density r.m.s. from 4.3 % to 1.2 %
    (measured); what remains is the particle-scale Θ noise of the jitter, which the
    kernel-smoothed correction removes only slowly (0.92 %, 0.78 % after two more)."""
    n, dx = 40, 1.0 / 40
    s = ISPHProjectionScheme(dx=dx, wall_model='ghost', tolerance=1e-8, max_iterations=3000)
    x, y = lattice(n, dx, 0.05, np.random.default_rng(3))
    x = 0.5 + (x - 0.5) * (1 - 0.05 * np.cos(np.pi * (x - 0.5)))
    pa = s.make_fluid_array(x=x, y=y)

    def density_rms():
        evaluate([pa], s._density_groups(), s.get_kernel(), domain=mirror_box())
        return np.sqrt(np.mean((real_values(pa, 'rho') - 1.0) ** 2))

    before = density_rms()
    groups = s._density_groups() + s._ppe_groups(
        [DensityDeficitRHS(dest='fluid', sources=None)])
    groups.append(Group(equations=[DensityCorrectionDisplacement(dest='fluid',
                                                                 sources=['fluid'])]))
    evaluate([pa], groups, s.get_kernel(), domain=mirror_box())
    real = pa.get_carray('tag').get_npy_array() == 0
    for c, d in (('x', 'ax'), ('y', 'ay')):
        pa.get_carray(c).get_npy_array()[real] += pa.get_carray(d).get_npy_array()[real]
    after = density_rms()
    assert before > 0.04 and after < 0.3 * before, (before, after)


# -- Fickian particle shifting and its Taylor correction ----------------------

def periodic_box(L):
    return DomainManager(xmin=0, xmax=L, ymin=0, ymax=L, periodic_in_x=True,
                         periodic_in_y=True)


def shift_scheme(dx, thermal=False):
    from mpsph.schemes import ThermalModel
    th = ThermalModel(k=1.0) if thermal else None
    return ISPHProjectionScheme(dx=dx, correction='single', shift=2.0, thermal=th)


def apply_shift(s, pa, dm, dt):
    """One shift of the scheme's evaluation 2 (density, δr, Taylor correction), then the move."""
    from pysph.sph.equation import Group as G
    groups = name_groups(s._density_groups() + [G(equations=s.shift_equations())], 'shift')
    ev = SPHEvaluator([pa], groups, dim=2, kernel=s.get_kernel(), domain_manager=dm)
    ev.evaluate(dt=dt)
    pa.x[:] += pa.ax
    pa.y[:] += pa.ay


def test_shift_leaves_a_lattice_alone():
    """On a periodic lattice ∇C = 0 by symmetry: no displacement (measured 1.6e-5 Δx,
    in the two columns at each periodic edge, where the evaluator's periodic copies
    end; elsewhere 1e-15 Δx). The paired lattice below moves 0.05Δx per shift."""
    n, dx = 20, 1.0 / 20
    s = shift_scheme(dx)
    x, y = lattice(n, dx)
    pa = s.make_fluid_array(x=x, y=y, u=np.ones_like(x))
    apply_shift(s, pa, periodic_box(1.0), dt=0.25 * dx)
    assert np.abs(np.r_[pa.ax, pa.ay]).max() < 1e-4 * dx


def test_shift_separates_particle_pairs():
    """Columns paired (every other one moved 0.25Δx towards its neighbour): the
    summation density of the pairs is uniformly high (+2.2 %, the bias a mean-free
    density correction cannot see); ten shifts at A = 2, |u| δt = 0.25 h take the
    column-spacing error from 0.25Δx to 0.0008Δx (halved by each shift) and the
    density bias from 2.2 % to the lattice's own 6.3e-5 (measured)."""
    n, dx = 20, 1.0 / 20
    s = shift_scheme(dx)
    x, y = lattice(n, dx)
    col = np.rint(x / dx - 0.5).astype(int)
    x = x + 0.25 * dx * (col % 2 == 0)
    u = np.ones_like(x)
    pa = s.make_fluid_array(x=x, y=y, u=u)
    dm = periodic_box(1.0)

    def spacing_error():
        xs = np.sort(np.unique(np.round(pa.x[np.abs(pa.y - pa.y[0]) < 0.3 * dx], 12)))
        return np.abs(np.diff(xs) - dx).max() / dx

    evaluate([pa], s._density_groups(), s.get_kernel(), domain=dm)
    bias0 = pa.rho.mean() - 1.0
    e0 = spacing_error()
    for _ in range(10):
        pa.u[:] = 1.0
        apply_shift(s, pa, dm, dt=0.25 * dx)
    evaluate([pa], s._density_groups(), s.get_kernel(), domain=dm)
    bias = pa.rho.mean() - 1.0
    e = spacing_error()
    assert e0 == pytest.approx(0.25) and bias0 > 0.01, (e0, bias0)
    assert e < 0.005 and abs(bias) < 2e-4, (e, bias)


@pytest.mark.parametrize('jitter, bound', [(0.0, 0.01), (0.1, 0.2)])
def test_taylor_correction_carries_a_linear_field(jitter, bound):
    """u, v, T linear; each particle displaced by ±0.05Δx: the corrected values match
    the field at the new positions to ``bound`` × the change (interior, ≥ 3h from the
    edge; the difference-form gradient is exact on the lattice, measured 4e-4, and
    first-order only in the jitter, 0.064 at 0.1Δx)."""
    n, dx = 24, 1.0 / 24
    s = shift_scheme(dx, thermal=True)
    rng = np.random.default_rng(5)
    x, y = lattice(n, dx, jitter, rng)

    def field(x, y):
        return 0.3 + 2 * x - y, x + 0.5 * y, 1 - 1.5 * x + 0.7 * y

    u, v, T = field(x, y)
    pa = s.make_fluid_array(x=x, y=y, u=u, v=v)
    pa.T[:] = T
    from pysph.sph.equation import Group as G
    from mpsph.equations.shifting import ShiftTaylorCorrection
    dr = 0.05 * dx * rng.uniform(-1, 1, (2, x.size))
    pa.ax[:], pa.ay[:] = dr
    groups = s._density_groups() + [G(equations=[
        ShiftTaylorCorrection(dest='fluid', sources=['fluid'], temperature=True)])]
    evaluate([pa], groups, s.get_kernel())
    inner = (np.minimum.reduce([x, 1 - x, y, 1 - y]) > 3 * dx)
    exact = field(x + dr[0], y + dr[1])
    for got, before, want in zip((pa.u, pa.v, pa.T), (u, v, T), exact):
        err = np.abs(got - want)[inner].max()
        change = np.abs(want - before)[inner].max()
        assert err < bound * change, (err / change)


class SetHydrostaticGuess(Equation):
    """b = 0, ρ^p = ρ and p = ps = the given field ``pex``."""

    def initialize(self, d_idx, d_rhs, d_rhop, d_rho, d_ps, d_pex):
        d_rhs[d_idx] = 0.0
        d_rhop[d_idx] = d_rho[d_idx]
        d_ps[d_idx] = d_pex[d_idx]


def layered(volume_form, ratio=1000.0, n=30, place_interface=True):
    """Two layers (ρ 1 below y = 1/2, 1/ratio above) on a lattice periodic in x, their
    hydrostatic pressure under g = 1 (slope ρ_k): the PPE residual b − K p with b = 0
    (−∇·(∇p/ρ), zero for the exact field) and the projection's −∇p/ρ (+1 ŷ exactly).
    Without ``place_interface`` the particles' distances to the interface are not
    computed, and every pair across the interface takes the mean of the two densities."""
    from mpsph.equations.isph import (PhaseInterfaceDistance, PhaseInterfaceNormal,
                                      ProjectionPressureAcceleration)
    from mpsph.equations.pcg import PPEMeanFreeRHS, PPEStart
    from mpsph.schemes.phase import Phase
    dx = 1.0 / n
    s = ISPHProjectionScheme(dx=dx, gravity=(0, -1, 0), phases=[
        Phase('heavy', 1.0, 0.0, 1.0), Phase('light', 1.0 / ratio, 0.0, 1.0)])
    x, y = lattice(n, dx)
    k = np.where(y < 0.5, 0, 1)
    pa = s.make_fluid_array(x=x, y=y, phase=k)
    pa.add_property('pex')
    pa.pex[:] = np.where(y < 0.5, 0.5 / ratio + (0.5 - y), (1.0 - y) / ratio)
    domain = DomainManager(xmin=0, xmax=1, periodic_in_x=True)
    groups = s._density_groups()
    if place_interface:
        groups += [Group(equations=[PhaseInterfaceNormal(dest='fluid', sources=['fluid'])]),
                   Group(equations=[PhaseInterfaceDistance(dest='fluid', sources=['fluid'],
                                                           lateral=1.5 * dx)])]
    # a fresh evaluator: the periodic ghosts copy the distances (as the domain update)
    evaluate([pa], groups, s.get_kernel(), domain=domain)
    groups = s._density_groups() + [
        Group(equations=[SetHydrostaticGuess(dest='fluid', sources=None)], real=False),
        Group(equations=[PPEMeanFreeRHS(dest='fluid', sources=None)]),
        Group(equations=[PPEStart(dest='fluid', sources=['fluid'], stride=s.stride,
                                  volume_form=volume_form)]),
        Group(equations=[ProjectionPressureAcceleration(dest='fluid', sources=['fluid'],
                                                        volume_form=volume_form)])]
    evaluate([pa], groups, s.get_kernel(),
             domain=domain)
    real = pa.tag == 0
    inner = real & (pa.y > 0.2) & (pa.y < 0.8)
    return s, pa, inner


def test_the_volume_form_operator_is_symmetric_for_unequal_masses():
    """K's stored coefficients c_ab = c_ba across a 1000:1 density jump (the mass form's
    are not: c_ab/c_ba = m_b/m_a there), which the conjugate gradient needs."""
    for form, symmetric in ((1, True), (0, False)):
        s, pa, _ = layered(form)
        n = int(np.sum(pa.tag == 0))           # the real particles come first
        K = {}
        for a in range(n):
            for j in range(pa.nnz[a]):
                K[a, pa.kcol[a * s.stride + j]] = pa.kcoef[a * s.stride + j]
        worst = max(abs(c - K[b, a]) / abs(c) for (a, b), c in K.items()
                    if (b, a) in K and c != 0 and b < n)
        assert (worst < 1e-12) == symmetric, (form, worst)


def test_the_volume_form_holds_a_layered_hydrostatic_field():
    """The exact hydrostatic pressure of two layers at 1000:1: the volume form's −∇p/ρ
    is g to the kernel's lattice moment (6.7e-4 g, measured) on every row, those beside
    the interface too, where the pairs across it take the density along the segment
    (3.8 % off g with the mean of the two, measured); its PPE residual there is below
    5 % of D p. The mass form drives the first light row at 269 g (measured)."""
    worst = {}
    for place in (True, False):
        s, pa, inner = layered(1, place_interface=place)
        n = int(np.sum(pa.tag == 0))
        inner = inner[:n]
        y, av, au = pa.y[:n], pa.av[:n], pa.au[:n]
        bulk = inner & (np.abs(y - 0.5) > 3 * s.h)
        assert np.abs(av[bulk] - 1.0).max() < 2e-3
        assert np.abs(au[inner]).max() < 1e-5
        worst[place] = np.abs(av[inner] - 1.0).max()
        residual = np.abs(pa.rr[:n][inner]) / np.abs(pa.diagk[:n][inner] * pa.pex[:n][inner])
        assert residual.max() < 0.05
    assert worst[True] < 1e-3 and 0.03 < worst[False] < 0.05, worst
    s, pa, inner = layered(0)
    n = int(np.sum(pa.tag == 0))
    assert np.abs(pa.av[:n][inner[:n]] - 1.0).max() > 100.0


def walled_channel(ratio, n=20, dt=0.0125, g=1.0, mu=0.01, jitter=0.0, **kw):
    """The tank's channel: two layers (ρ 1 below y = 1/2, 1/ratio above) between dummy
    walls at y = 0 and 1, periodic in x, gravity −g ŷ, viscosities μ and μ/100, the
    fluid particles displaced by a uniform random ±jitter·Δx; ``kw`` to the scheme.
    The scheme and a function that runs the predictor's equations and the projection
    on u* = u + δt a* (the integrator's stage 0, the domain update and stage 1,
    positions fixed)."""
    from pysph.tools.sph_evaluator import SPHEvaluator
    from mpsph.schemes.phase import Phase
    from tests.helpers import add_used_props
    dx, width = 1.0 / n, 12.0 / n
    s = ISPHProjectionScheme(fluid='fluid', walls=['wall'], dim=2)
    s.configure(dx=dx, gravity=(0, -g, 0), periodic=True, phases=[
        Phase('heavy', 1.0, mu, 1.0), Phase('light', 1.0 / ratio, mu / 100, 1.0)], **kw)
    x, y = np.mgrid[dx / 2:width:dx, dx / 2 - 4 * dx:1 + 4 * dx:dx]
    x, y = x.ravel(), y.ravel()
    inside = (y > 0) & (y < 1)
    rng = np.random.default_rng(1)
    xf, yf = (c[inside] + jitter * dx * rng.uniform(-1, 1, inside.sum()) for c in (x, y))
    pa = s.make_fluid_array(x=xf, y=yf, phase=np.where(y[inside] < 0.5, 0, 1))
    wall = s.make_wall_array('wall', x=x[~inside], y=y[~inside])
    predictor, projection = [name_groups(list(g), 'walled')
                             for g in s.get_equations().groups[:2]]
    arrays = [pa, wall]
    add_used_props(arrays, predictor + projection)
    domain = DomainManager(xmin=0, xmax=width, periodic_in_x=True)
    evs = [SPHEvaluator(arrays, g, dim=2, kernel=s.get_kernel(), domain_manager=domain)
           for g in (predictor, projection)]

    def real(name):
        return pa.get_carray(name).get_npy_array()[pa.get_carray('tag').get_npy_array() == 0]

    def step(field, pressure=None):
        """One step from the velocity field(x, y) -> (u, v) and the pressure
        pressure(y) (default 0; 'keep': the last step's): y, v* and (uⁿ⁺¹, vⁿ⁺¹) of
        the real particles."""
        evs[0].update()
        xa, ya = (pa.get_carray(k).get_npy_array() for k in ('x', 'y'))
        ua, va = field(xa % width, ya)
        pa.get_carray('u').get_npy_array()[:] = ua
        pa.get_carray('v').get_npy_array()[:] = va
        if pressure != 'keep':
            pa.get_carray('p').get_npy_array()[:] = 0.0 if pressure is None else pressure(ya)
        evs[0].evaluate(t=0.0, dt=dt)
        tag = pa.get_carray('tag').get_npy_array() == 0
        ustar, vstar = real('u') + dt * real('au'), real('v') + dt * real('av')
        pa.get_carray('u').get_npy_array()[tag] = ustar
        pa.get_carray('v').get_npy_array()[tag] = vstar
        evs[1].update()                     # the ghosts take u*
        evs[1].evaluate(t=0.0, dt=dt)
        return real('y'), vstar, (real('u') + dt * real('au'), real('v') + dt * real('av'))

    def on_lattice(u, v):
        """The field of the real particles' values (u, v), as a field(x, y)."""
        ix = np.round(real('x') / dx - 0.5).astype(int)
        iy = np.round(real('y') / dx - 0.5).astype(int)
        grid = np.zeros((2, ix.max() + 1, iy.max() + 1))
        grid[:, ix, iy] = u, v

        def field(x, y):
            i = np.round(x / dx - 0.5).astype(int) % grid.shape[1]
            return grid[:, i, np.round(y / dx - 0.5).astype(int)]
        return field
    step.on_lattice = on_lattice
    return s, step


def test_the_neumann_walls_hold_the_layers_and_stop_a_flow_into_them():
    """Dummy walls in the projection as Neumann walls (the hydrostatic flux in K's own
    form and in the gradient, the slip mirror velocity in the divergence): from rest,
    one step leaves the 1000:1 layers at rest to round-off on the interface rows and
    within 7e-6 g δt elsewhere (measured: the corrected gradient and the pairs'
    interface are exact for the layered field); a uniform velocity into the walls (ratio 1, with
    g δt) is removed to 1 % beyond the first rows by one projection (measured; the
    walls' own velocity in the divergence, half the flux, left 55 %); an inviscid
    random field does not grow under repeated projections (measured: r.m.s. 1.33,
    1.10 after 100, 1.085 after 200; with a wall push ρu^n/δt in the gradient as
    well an inviscid field grew 0.3 % a step)."""
    dt = 0.0125
    s, step = walled_channel(1000.0, dt=dt)
    y, vstar, (u, v) = step(lambda x, y: (0.0 * y, 0.0 * y))
    assert np.abs(vstar + dt).max() < 1e-12            # u* = g δt
    near = np.abs(y - 0.5) < 2 * s.dx
    assert np.abs(v[~near]).max() < 3e-5 * dt, np.abs(v[~near]).max() / dt
    assert np.abs(v[near]).max() < 1e-10 * dt, np.abs(v[near]).max() / dt
    s, step = walled_channel(1.0, dt=dt, mu=0.0)
    y, vstar, (u, v) = step(lambda x, y: (0.0 * y, 1.0 + 0.0 * y))
    assert np.abs(vstar - (1.0 - dt)).max() < 1e-12
    bulk = (y > 2.5 * s.dx) & (y < 1 - 2.5 * s.dx)
    assert np.abs(v[bulk]).max() < 0.03, np.abs(v[bulk]).max()
    assert np.abs(v).max() < 0.6, np.abs(v).max()
    s, step = walled_channel(1.0, dt=dt, mu=0.0)
    rng = np.random.default_rng(0)
    n = y.size
    field = step.on_lattice(rng.normal(size=n), rng.normal(size=n))
    norms = []
    for _ in range(200):
        y, vstar, (u, v) = step(field)
        norms.append(np.sqrt(np.mean(u * u + v * v)))
        field = step.on_lattice(u, v)
    assert norms[-1] < 0.85 * norms[0] and norms[-1] <= norms[99], norms[::20]


def test_the_incremental_step_holds_a_hydrostatic_field_off_the_lattice():
    """One fluid (the layers' viscosities μ and μ/100, equal densities) jittered by
    ±0.1Δx between the Neumann walls, at rest at the exact hydrostatic pressure: the
    incremental projection keeps it at rest to round-off at fixed positions (the
    corrected gradient with the pairs' own volumes is exact for the linear field and
    ρ^r its density); the projection that rebuilds p each step leaves rest (its
    Laplacian is not the divergence of its gradient off the lattice). Measured over
    60 steps: 2.5e-16 and 5.4e-3 √(gH)."""
    speeds = {}
    for inc in (True, False):
        s, step = walled_channel(1.0, jitter=0.1, incremental=inc)
        field, pressure = (lambda x, y: (0.0 * y, 0.0 * y)), (lambda y: 1.0 - y)
        for _ in range(60):
            y, vstar, (u, v) = step(field, pressure)
            field, pressure = step.on_lattice(u, v), 'keep'
        speeds[inc] = np.hypot(u, v).max()
    assert speeds[True] < 1e-13 and speeds[False] > 1e-4, speeds


@pytest.mark.parametrize('dim', [2, 3])
def test_the_corrected_gradient_holds_a_hydrostatic_field_off_the_lattice(dim):
    """Particles jittered by ±0.2Δx, p = ρ0 g (1 − y): with the kernel-gradient
    correction the projection's −∇p/ρ is g ρ0/ρ_a to round-off (1e-10) on every particle
    with a full kernel support, in 2D and 3D; the plain difference form is 19 % (2D)
    and 9 % (3D) off there (measured)."""
    from mpsph.equations.isph import (GradientCorrectionMatrix,
                                      ProjectionPressureAcceleration)
    n = 14 if dim == 2 else 8
    dx = 1.0 / n
    rng = np.random.default_rng(3)
    axes = [np.arange(0.5, n) * dx] * dim
    pts = [a.ravel() + 0.2 * dx * rng.uniform(-1, 1, a.size)
           for a in np.meshgrid(*axes, indexing='ij')]
    coords = dict(zip('xyz', pts))
    s = ISPHProjectionScheme(dx=dx, dim=dim, gravity=(0, -1, 0))
    worst = {}
    for corrected in (1, 0):
        pa = s.make_fluid_array(**coords)
        s._add_typed_props(pa)
        pa.add_property('pex')
        pa.pex[:] = 1.0 - pa.y
        groups = s._density_groups() + [
            Group(equations=[GradientCorrectionMatrix(dest='fluid', sources=['fluid'],
                                                      dim=dim)]),
            Group(equations=[SetHydrostaticGuess(dest='fluid', sources=None)]),
            Group(equations=[ProjectionPressureAcceleration(dest='fluid', sources=['fluid'],
                                                            corrected=corrected)])]
        evaluate([pa], groups, s.get_kernel(), dim=dim)
        inner = np.all([(c > 3 * s.h) & (c < 1 - 3 * s.h) for c in pts], axis=0)
        worst[corrected] = np.abs(pa.av * pa.rho - 1.0)[inner].max()
        assert np.abs(pa.au[inner]).max() < (1e-10 if corrected else 1.0)
    assert worst[1] < 1e-10 and worst[0] > 0.05, worst
