"""The exact (kinetic-energy orthogonal) projection and the balanced CSF force of
two-phase ISPH, at fixed positions on jittered particle sets."""
import numpy as np
import pytest
from pysph.base.nnps import DomainManager
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator

from mpsph.equations.isph import (PhaseInterfaceDistance, PhaseInterfaceNormal,
                                  ProjectionPressureAcceleration)
from mpsph.equations.surface_tension import SurfaceForceProjectionForm
from mpsph.schemes.groups import name_groups
from mpsph.schemes.isph import ISPHProjectionScheme
from mpsph.schemes.phase import Phase
from tests.conftest import ROOT, opencl_available, OPENCL_MISSING
from tests.helpers import add_used_props

N, RATIO = 20, 1000.0


def drop_set(exact, periodic=True, jitter=0.1, seed=1, ratio=RATIO):
    """A drop of radius 1/4 (ρ 1) in a unit box of ρ 1/ratio, R/Δx = 5, the particles
    jittered by ±jitter·Δx, inviscid: the scheme, the array and the groups of the
    predictor and of the projection."""
    dx = 1.0 / N
    s = ISPHProjectionScheme(fluid='fluid', dim=2)
    s.configure(dx=dx, periodic=periodic, exact_projection=exact, tolerance=1e-10,
                phases=[Phase('drop', 1.0, 0.0, 1.0), Phase('matrix', 1.0 / ratio, 0.0, 1.0)])
    x, y = (c.ravel() for c in np.mgrid[dx / 2:1:dx, dx / 2:1:dx])
    drop = (x - 0.5) ** 2 + (y - 0.5) ** 2 < 0.25 ** 2
    rng = np.random.default_rng(seed)
    x = x + jitter * dx * rng.uniform(-1, 1, x.size)
    y = y + jitter * dx * rng.uniform(-1, 1, y.size)
    pa = s.make_fluid_array(x=x, y=y, phase=np.where(drop, 0, 1))
    groups = [name_groups(list(g), f'exact{int(exact)}{int(periodic)}')
              for g in s.get_equations().groups[:2]]
    add_used_props([pa], groups[0] + groups[1])
    return s, pa, groups


def periodic_drop(exact, **kw):
    """:func:`drop_set` (``kw``) in a periodic box: the scheme, the array, the real
    count and a function that runs one step (predictor and projection, positions
    fixed)."""
    s, pa, groups = drop_set(exact, **kw)
    n = pa.get_number_of_particles()
    domain = DomainManager(xmin=0, xmax=1, ymin=0, ymax=1, periodic_in_x=True,
                           periodic_in_y=True)
    evs = [SPHEvaluator([pa], g, dim=2, kernel=s.get_kernel(), domain_manager=domain)
           for g in groups]
    dt = 0.01

    def step():
        for ev in evs:
            ev.update()
            ev.evaluate(t=0.0, dt=dt)
            pa.u[:n] += dt * pa.au[:n]
            pa.v[:n] += dt * pa.av[:n]
    return s, pa, n, step


def kinetic_energy(pa, n):
    return 0.5 * float(np.sum(pa.m[:n] * (pa.u[:n] ** 2 + pa.v[:n] ** 2)))


def test_the_exact_projection_is_an_orthogonal_projection_at_1000_to_1():
    """A random velocity on the jittered 1000:1 drop, repeated steps at fixed positions
    (inviscid, no force: each step is one projection). Exact: the first projection
    takes the divergent part out (kinetic energy 0.182 → 0.0765, measured), every later
    one leaves the field as it is (to 3e-16 measured; a projection is idempotent), so
    the energy never grows. The approximate projection (Cummins–Rudman Laplacian) is
    not a projection there: measured, 0.182 → 0.167 in the first step, down to 0.142,
    then up again by 7 % to 0.152 at step 40."""
    rng = np.random.default_rng(0)
    energies = {}
    for exact in (True, False):
        s, pa, n, step = periodic_drop(exact)
        pa.u[:] = rng.normal(size=pa.u.size) if exact else u0
        pa.v[:] = rng.normal(size=pa.v.size) if exact else v0
        if exact:
            u0, v0 = pa.u.copy(), pa.v.copy()
        e = [kinetic_energy(pa, n)]
        for _ in range(40):
            step()
            e.append(kinetic_energy(pa, n))
        energies[exact] = np.array(e)
    e = energies[True]
    assert e[1] < 0.7 * e[0], e[:3]
    assert np.abs(e[2:] / e[1] - 1.0).max() < 1e-9, e[1:6]
    a = energies[False]
    assert a[-1] > 1.05 * a[1:].min(), a[::10]


def test_the_exact_projection_is_not_galilean_invariant_off_a_uniform_lattice():
    """A limit of the exact projection, measured: its divergence A* (the adjoint of the
    difference-form gradient in the kinetic-energy product) is a sum form, −Σ_b
    e_ab·(U_b + U_a), which a uniform velocity makes zero only where Σ_b e_ab (m_a + m_b)
    vanishes: on a uniform lattice of equal masses. One projection of u = (1, 1/2)
    keeps it there to round-off, but moves it by O(1) across the 1000:1 interface on
    the lattice (max |Δu| 1.18, measured) and on the 1:1 set jittered by ±0.1Δx (0.99):
    a translating interface or disordered flow is not carried as it is."""
    change = {}
    for ratio, jitter in ((1.0, 0.0), (RATIO, 0.0), (1.0, 0.1)):
        s, pa, n, step = periodic_drop(True, ratio=ratio, jitter=jitter)
        pa.u[:] = 1.0
        pa.v[:] = 0.5
        step()
        change[ratio, jitter] = float(np.hypot(pa.u[:n] - 1.0, pa.v[:n] - 0.5).max())
    assert change[1.0, 0.0] < 1e-9, change
    assert change[RATIO, 0.0] > 0.5 and change[1.0, 0.1] > 0.3, change


def balanced_residual(backend='cython'):
    """max |−∇p/ρ + f_CSF| / max |f_CSF| for p = σκc, a uniform κ, on the jittered
    1000:1 drop (no periodicity: the drop is far from the box's edges)."""
    dx = 1.0 / N
    x, y = (c.ravel() for c in np.mgrid[dx / 2:1:dx, dx / 2:1:dx])
    drop = (x - 0.5) ** 2 + (y - 0.5) ** 2 < 0.25 ** 2
    rng = np.random.default_rng(2)
    x = x + 0.1 * dx * rng.uniform(-1, 1, x.size)
    y = y + 0.1 * dx * rng.uniform(-1, 1, y.size)
    s = ISPHProjectionScheme(fluid='fluid', dim=2)
    s.configure(dx=dx, phases=[Phase('drop', 1.0, 0.0, 1.0),
                               Phase('matrix', 1.0 / RATIO, 0.0, 1.0)])
    pa = s.make_fluid_array(x=x, y=y, phase=np.where(drop, 0, 1))
    sigma, kappa = 0.7, 4.0
    groups = [Group(equations=[PhaseInterfaceNormal(dest='fluid', sources=['fluid'])]),
              Group(equations=[PhaseInterfaceDistance(dest='fluid', sources=['fluid'],
                                                      lateral=1.5 * dx)]),
              Group(equations=[
                  ProjectionPressureAcceleration(dest='fluid', sources=['fluid'],
                                                 volume_form=1),
                  SurfaceForceProjectionForm(dest='fluid', sources=['fluid'], sigma=sigma)])]
    add_used_props([pa], groups)
    pa.kappa[:] = kappa
    pa.nflag[:] = 1.0
    pa.ps[:] = sigma * kappa * pa.color
    name_groups(groups, 'balanced')
    kw = {}
    if backend == 'opencl':
        from pysph.base.gpu_nnps import ZOrderGPUNNPS
        kw = dict(backend='opencl',
                  nnps_factory=lambda **k: ZOrderGPUNNPS(backend='opencl', **k))
    SPHEvaluator([pa], groups, dim=2, kernel=s.get_kernel(), **kw).evaluate()
    if pa.gpu is not None:
        pa.gpu.pull('au', 'av', 'stx', 'sty')
    force = sigma * kappa * np.hypot(pa.stx, pa.sty)
    assert np.count_nonzero(force) > 40
    return float(np.hypot(pa.au, pa.av).max() / force.max())


def test_the_balanced_csf_force_is_the_gradient_of_the_laplace_pressure():
    """On the jittered 1000:1 drop with a uniform κ, the CSF force in the projection
    gradient's form and −∇p/ρ of p = σκc cancel to round-off on every particle
    (the balanced-force property)."""
    assert balanced_residual() < 1e-12


OPENCL_SCRIPT = '''
import sys
import numpy as np
from compyle.config import get_config
backend = sys.argv[1]
get_config().use_double = True
get_config().use_opencl = backend == 'opencl'
from pysph.base.gpu_nnps import ZOrderGPUNNPS
from pysph.tools.sph_evaluator import SPHEvaluator
from tests.equations.test_exact_projection import drop_set, kinetic_energy
s, pa, groups = drop_set(exact=True, periodic=False)
rng = np.random.default_rng(0)
pa.u[:] = rng.normal(size=pa.u.size)
pa.v[:] = rng.normal(size=pa.v.size)
kw = dict(backend='opencl', nnps_factory=lambda **k: ZOrderGPUNNPS(backend='opencl', **k)) \\
    if backend == 'opencl' else {}
evs = [SPHEvaluator([pa], g, dim=2, kernel=s.get_kernel(), **kw) for g in groups]
n, dt = pa.get_number_of_particles(), 0.01
out = [kinetic_energy(pa, n)]
for _ in range(2):
    for ev in evs:
        if pa.gpu is not None:
            pa.gpu.push('u', 'v')
        ev.evaluate(t=0.0, dt=dt)
        if pa.gpu is not None:
            pa.gpu.pull('au', 'av')
        pa.u[:] += dt * pa.au
        pa.v[:] += dt * pa.av
    out.append(kinetic_energy(pa, n))
from tests.equations.test_exact_projection import balanced_residual
import json
with open(sys.argv[2], 'w') as fh:
    json.dump({'KE': out, 'BALANCE': balanced_residual(backend)}, fh)
'''


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(),
                    reason=OPENCL_MISSING)
def test_the_exact_projection_on_opencl_matches_openmp(tmp_path):
    """The exact operator's equations on OpenCL (double precision, the drop set without
    periodicity): the kinetic energy after one and two projections agrees with the
    serial Cython values to 1e-8 and the second projection changes nothing (1e-9); the
    balanced CSF force cancels −∇p/ρ of the Laplace pressure to round-off."""
    import json
    import os
    import subprocess
    import sys
    energies = []
    for backend in ('cython', 'opencl'):
        path = tmp_path / f'{backend}.json'
        proc = subprocess.run([sys.executable, '-c', OPENCL_SCRIPT, backend, str(path)],
                              capture_output=True, text=True, cwd=ROOT,
                              env=dict(os.environ, PYTHONPATH=ROOT))
        assert proc.returncode == 0 and path.exists(), proc.stderr[-2000:]
        out = json.loads(path.read_text())
        energies.append(np.array(out['KE']))
        assert out['BALANCE'] < 1e-12, out
    cy, cl = energies
    assert np.abs(cl / cy - 1).max() < 1e-8, (cy, cl)
    assert abs(cl[2] / cl[1] - 1) < 1e-9 and cl[1] < 0.7 * cl[0], cl


def test_the_exact_projection_with_walls_outside_its_operator():
    """Dummy walls in neither A nor A* (the tank's channel, jittered ±0.1Δx,
    inviscid): under gravity one step from rest leaves the 1:1 layers at rest to
    1e-8 g δt, wall rows included (the fluid's own L_a keeps A exact for the
    hydrostatic field; measured 4.6e-10), and the 1000:1 layers within 0.05 g δt
    (measured 0.017, on the interface rows: the pairs' interface placed from the
    jittered particles); repeated projections of a random field change nothing after
    the first (a projection, walls and all: 497.6 → 259.5, then equal to 1e-15);
    a uniform flow into the walls is stopped (its mean to 1e-13 measured)."""
    from tests.equations.test_isph import walled_channel
    dt = 0.0125
    kw = dict(exact_projection=True, tolerance=1e-10, jitter=0.1, mu=0.0, dt=dt)
    s, step = walled_channel(1000.0, **kw)
    y, vstar, (u, v) = step(lambda x, y: (0.0 * y, 0.0 * y))
    assert np.hypot(u, v).max() < 0.05 * dt, np.hypot(u, v).max() / dt
    s, step = walled_channel(1.0, **kw)
    y, vstar, (u, v) = step(lambda x, y: (0.0 * y, 0.0 * y))
    assert np.hypot(u, v).max() < 1e-8 * dt, np.hypot(u, v).max() / dt
    y, vstar, (u, v) = step(lambda x, y: (0.0 * y, 1.0 + 0.0 * y))
    assert abs(v.mean()) < 1e-8, v.mean()
    rng = np.random.default_rng(0)
    u, v = rng.normal(size=y.size), rng.normal(size=y.size)
    energy = [float(np.sum(u ** 2 + v ** 2))]
    for _ in range(4):
        y, vstar, (u, v) = step(step.on_lattice(u, v))
        energy.append(float(np.sum(u ** 2 + v ** 2)))
    assert energy[1] < 0.7 * energy[0], energy
    assert np.abs(np.array(energy[2:]) / energy[1] - 1).max() < 1e-9, energy
