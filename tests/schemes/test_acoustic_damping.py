"""A standing sound wave in a periodic box: the bulk-viscous pressure damps
it at the linear acoustic rate ν_b k²/2; without it the inviscid wave keeps its
amplitude."""
import numpy as np
import pytest
from pysph.base.nnps import DomainManager
from pysph.solver.application import Application

from mpsph.schemes.wcsph import Phase, ThetaWCSPHScheme

pytestmark = pytest.mark.coarse

L, NX, NY, C0, U0 = 1.0, 40, 8, 10.0, 1e-3
K = 2 * np.pi / L


class StandingWave(Application):
    def initialize(self):
        self.nu_b = 0.0
        self.amplitude = []

    def create_domain(self):
        dx = L / NX
        return DomainManager(xmin=0, xmax=L, ymin=0, ymax=NY * dx, periodic_in_x=True,
                             periodic_in_y=True)

    def create_scheme(self):
        return ThetaWCSPHScheme([Phase('fluid', 1.0, 0.0, C0)], dim=2, dx=L / NX,
                                free_surface=False, bulk_viscosity=self.nu_b, tf=0.3)

    def create_particles(self):
        dx = L / NX
        x, y = np.mgrid[0:NX, 0:NY] * dx + dx / 2
        x, y = x.ravel().astype(float), y.ravel().astype(float)
        pa = self.scheme.make_phase_array('fluid', x=x, y=y)
        pa.u[:] = U0 * np.sin(K * x)
        return [pa]

    def configure_scheme(self):
        self.scheme.configure(bulk_viscosity=self.nu_b)
        self.scheme.configure_solver()

    def post_step(self, solver):
        pa = self.particles[0]
        real = pa.tag == 0
        self.amplitude.append((solver.t, 2 * np.mean(pa.u[real] * np.sin(K * pa.x[real]))))


def decay_rate(nu_b, tmp_path):
    app = StandingWave()
    app.nu_b = nu_b
    app.run(['-d', str(tmp_path / f'nub{nu_b}'), '--disable-output', '-q'])
    t, a = np.array(app.amplitude).T
    # the envelope: |a| at its crests (a = U e^{-γt} cos ωt)
    crest = [i for i in range(1, len(a) - 1) if abs(a[i]) >= abs(a[i - 1])
             and abs(a[i]) >= abs(a[i + 1]) and abs(a[i]) > 1e-2 * U0]
    slope = np.polyfit(t[crest], np.log(np.abs(a[crest])), 1)[0]
    return -slope


@pytest.mark.parametrize('nu_b', [0.0, 0.1])
def test_standing_wave_decays_at_the_acoustic_rate(nu_b, tmp_path):
    """Measured (nx 40, c0 = 10, kL = 2π): γ = 0.0014 without the term; 1.916 against
    1.974 at ν_b = 0.1 and 5.74 against 5.92 at 0.3 (−3 %: the SPH gradient of the
    SPH divergence sees a slightly smaller k² than the continuum at 40 particles
    per wavelength)."""
    gamma = decay_rate(nu_b, tmp_path)
    expected = nu_b * K * K / 2
    if nu_b == 0:
        assert abs(gamma) < 0.02, gamma
    else:
        assert abs(gamma - expected) < 0.05 * expected, (gamma, expected)
