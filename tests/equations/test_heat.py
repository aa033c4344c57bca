"""Heat conduction alone against analytic fields."""
import numpy as np
import pytest
from pysph.base.kernels import WendlandQuintic
from pysph.base.nnps import DomainManager
from pysph.base.utils import get_particle_array
from pysph.sph.equation import Group

from mpsph.equations.heat import HeatConductionHarmonicMean
from tests.conftest import ROOT, opencl_available, OPENCL_MISSING
from tests.helpers import evaluate, lattice, periodic

KERNEL = WendlandQuintic(dim=2)


def slab(n, k, T, rho=2.0, cp=3.0, L=1.0):
    dx = L / n
    x, y = lattice(n, dx)
    # every property given at creation (the GPU copies are made from these)
    pa = get_particle_array(name='fluid', x=x, y=y, m=rho * dx * dx, h=1.5 * dx, rho=rho,
                            T=T(x), aT=0 * x, kth=k(x), cp=cp + 0 * x)
    return pa, dx


def rate(pa, domain):
    evaluate([pa], [Group(equations=[HeatConductionHarmonicMean(dest='fluid',
                                                                 sources=['fluid'])],
                          real=False)], KERNEL, domain=domain)
    return pa.aT.copy()


def lattice_symbol(kw, dx, h):
    """(1/k)·ρc_p·rate/sin for T = sin(kw x) on a square lattice: the discrete operator's
    exact eigenvalue, 4 · ½ Σ_b (1 − cos kw X_b) r·∇W/(r² + η²) Δx² (the odd part cancels)."""
    r = int(np.ceil(2 * h / dx)) + 1
    total = 0.0
    for i in range(-r, r + 1):
        for j in range(-r, r + 1):
            X, Y = i * dx, j * dx
            rr = np.hypot(X, Y)
            if rr == 0.0 or rr >= 2 * h:
                continue
            g = [0.0, 0.0, 0.0]
            KERNEL.gradient([X, Y, 0.0], rr, h, g)
            total += (1 - np.cos(kw * X)) * (X * g[0] + Y * g[1]) / (rr * rr + 0.01 * h * h)
    return 2.0 * total * dx * dx


@pytest.mark.parametrize('n', [20, 40])
def test_sine_profile_decays_at_the_diffusive_rate(n):
    """T = sin(2πx) in a periodic box: the rate is the discrete operator's eigenvalue to
    round-off, and that is the continuum −(k/ρc_p)(2π)² to 3.1 % (n = 20) and 1.9 % (40):
    a floor set by the η² regularisation (η²/Δx² = 0.0225 at h = 1.5Δx) and the
    kernel's lattice moment, not by the resolution."""
    k, rho, cp = 0.7, 2.0, 3.0
    kw = 2 * np.pi
    pa, dx = slab(n, lambda x: k + 0 * x, lambda x: np.sin(kw * x), rho, cp)
    got = rate(pa, periodic(1.0))
    discrete = k / (rho * cp) * lattice_symbol(kw, dx, 1.5 * dx) * np.sin(kw * pa.x)
    assert np.abs(got - discrete).max() < 1e-10 * np.abs(discrete).max()
    exact = -(k / (rho * cp)) * kw ** 2 * np.sin(kw * pa.x)
    err = np.abs(got - exact).max() / np.abs(exact).max()
    assert err < {20: 0.035, 40: 0.022}[n], err


def test_harmonic_mean_keeps_the_series_profile_steady():
    """Two materials k = 1 | 10 in series, steady piecewise-linear T with the same
    flux on both sides: the rate must vanish, also at the jump of k. Measured with
    Δx = 1/40: max|rate| = 0.063 × the scale below with the harmonic mean, 1.87 × with
    the arithmetic mean (k_a + k_b)/2 in the same formula (a scratch run)."""
    n, k1, k2 = 40, 1.0, 10.0
    k = lambda x: np.where(x < 0.5, k1, k2)                    # noqa: E731
    T = lambda x: np.where(x < 0.5, x / k1, 0.5 / k1 + (x - 0.5) / k2)   # noqa: E731
    pa, dx = slab(n, k, T)
    domain = DomainManager(ymin=0, ymax=1.0, periodic_in_y=True)
    r = rate(pa, domain)
    inner = (pa.x > 4 * dx) & (pa.x < 1 - 4 * dx)              # away from the open ends
    # scale: the rate a flux mismatch of one material's flux over one Δx would give
    scale = k2 / (2.0 * 3.0) * (1.0 / k2) / dx
    assert np.abs(r[inner]).max() < 0.1 * scale, np.abs(r[inner]).max() / scale


OPENCL_SCRIPT = '''
import numpy as np, sys
from compyle.config import get_config
get_config().use_double = True
get_config().use_opencl = True
from pysph.sph.equation import Group
from pysph.tools.sph_evaluator import SPHEvaluator
from pysph.base.gpu_nnps import ZOrderGPUNNPS
from mpsph.equations.heat import HeatConductionHarmonicMean
from tests.equations.test_heat import KERNEL, slab, lattice_symbol
from tests.helpers import periodic
pa, dx = slab(20, lambda x: 0.7 + 0 * x, lambda x: np.sin(2 * np.pi * x), 2.0, 3.0)
ev = SPHEvaluator([pa], [Group(equations=[HeatConductionHarmonicMean(
    dest='fluid', sources=['fluid'])], real=False)], dim=2, kernel=KERNEL,
    domain_manager=periodic(1.0), backend='opencl',
    nnps_factory=lambda **kw: ZOrderGPUNNPS(backend='opencl', **kw))
ev.evaluate()
pa.gpu.pull('aT', 'x', 'tag')
real = pa.tag == 0
want = 0.7 / 6.0 * lattice_symbol(2 * np.pi, dx, 1.5 * dx) * np.sin(2 * np.pi * pa.x[real])
print(np.abs(pa.aT[real] - want).max() / np.abs(want).max())
'''


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(),
                    reason=OPENCL_MISSING)
def test_heat_conduction_on_opencl_matches_the_lattice_symbol():
    import os
    import subprocess
    import sys
    proc = subprocess.run([sys.executable, '-c', OPENCL_SCRIPT], capture_output=True,
                          text=True, cwd=ROOT, env=dict(os.environ, PYTHONPATH=ROOT))
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert float(proc.stdout.strip().splitlines()[-1]) < 1e-10


def conduction_slab(n, dirichlet_mirror=True, normals=True, k=0.3):
    """Fluid 0 < x < 1 between a hot (T_w = 1, x < 0) and a cold (T_w = 0, x > 1) dummy
    wall, periodic in y, T = 1 − x: the steady conduction profile. Returns the arrays."""
    from mpsph.equations.heat import WallHeatFlux, WallTemperatureDirichlet
    from mpsph.equations.density import NumberDensitySummation
    from pysph.base.kernels import QuinticSpline
    dx = 1.0 / n
    x, y = np.mgrid[dx / 2 - 4 * dx:1 + 4 * dx:dx, dx / 2:1:dx]
    x, y = x.ravel(), y.ravel()
    props = dict(m=dx * dx, h=dx, rho=1.0, kth=k, cp=1.0, aT=0.0, qw=0.0, theta=0.0,
                 wij=0.0, uf=0.0, wny=0.0, wnz=0.0)
    inside = (x > 0) & (x < 1)
    hot, cold = x < 0, x > 1
    arrays = [get_particle_array(name='fluid', x=x[inside], y=y[inside], T=1 - x[inside],
                                 **props)]
    for name, sel, tw, nx, depth in (('hot', hot, 1.0, 1.0, -x), ('cold', cold, 0.0, -1.0,
                                                                   x - 1)):
        arrays.append(get_particle_array(name=name, x=x[sel], y=y[sel], T=tw, Tw=tw,
                                         wnx=nx if normals else 0.0, wdist=depth[sel],
                                         **props))
    walls = ['hot', 'cold']
    groups = [Group(equations=[NumberDensitySummation(dest=a, sources=['fluid'] + walls)
                               for a in ['fluid'] + walls])]
    if dirichlet_mirror:
        groups.append(Group(equations=[WallTemperatureDirichlet(dest=w, sources=['fluid'])
                                       for w in walls]))
    groups.append(Group(equations=[
        HeatConductionHarmonicMean(dest='fluid', sources=['fluid'] + walls),
        WallHeatFlux(dest='fluid', sources=walls)]))
    domain = DomainManager(ymin=0, ymax=1.0, periodic_in_y=True)
    evaluate(arrays, groups, QuinticSpline(dim=2), domain=domain)
    return arrays[0], k


@pytest.mark.parametrize('n', [20, 40])
def test_dirichlet_walls_keep_the_linear_profile_and_give_nu_1(n):
    """Steady conduction between walls at T = 1 and 0, T = 1 − x in the fluid: the
    hot wall's heat flow must be kΔT/L (Nu = 1) and the profile steady. Measured:
    linear wall extrapolation (normals and depths) Nu = 0.9825 (n = 20), 0.9882 (40);
    Adami's mirror value 2T_w − T̃ 0.9735, 0.9791; T = T_w in every wall layer 0.4969
    (the profile is then not steady either). The remaining 1.2-1.8 % is the conduction
    operator's own floor (η² = 0.01h² and the kernel's lattice moment, as in the
    sine-profile test above)."""
    nu = {}
    for mode in ('linear', 'mirror', 'flat'):
        fluid, k = conduction_slab(n, dirichlet_mirror=mode != 'flat',
                                   normals=mode == 'linear')
        real = fluid.tag == 0
        hot = real & (fluid.x < 0.5)
        nu[mode] = fluid.qw[hot].sum() / k
        assert abs(nu[mode] + fluid.qw[real & ~hot].sum() / k) < 1e-10   # symmetric
        rate = np.abs(fluid.aT[real]).max() / (k * n * n)
        if mode == 'linear':
            assert rate < 0.006, rate
    assert abs(nu['linear'] - 1) < {20: 0.02, 40: 0.013}[n], nu
    assert abs(nu['linear'] - 1) < abs(nu['mirror'] - 1) < 0.03, nu
    assert abs(nu['flat'] - 0.5) < 0.01, nu


def test_thermal_buoyancy_boussinesq_and_full():
    """a = −β(T − T0) g (Boussinesq) and −β(T − T0)/(1 − β(T − T0)) g (full)."""
    from mpsph.equations.heat import ThermalBuoyancy
    from pysph.base.kernels import QuinticSpline
    T = np.array([0.0, 0.5, 1.0])
    for bous in (True, False):
        pa = get_particle_array(name='fluid', x=np.arange(3.0), y=0 * T, h=0.1, m=1.0,
                                T=T)
        evaluate([pa], [Group(equations=[ThermalBuoyancy(
            dest='fluid', sources=None, beta=0.4, T0=0.5, gx=0.0, gy=-2.0,
            boussinesq=bous)])], QuinticSpline(dim=2))
        bt = 0.4 * (T - 0.5)
        want = -(bt if bous else bt / (1 - bt)) * -2.0
        assert np.allclose(pa.av, want, rtol=1e-13) and np.allclose(pa.au, 0.0)
