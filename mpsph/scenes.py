"""Scene families shared by the cases: a drop in a periodic box, a periodic channel."""
import math

import numpy as np

from mpsph.case import MpsphCase
from mpsph.checks import check_choice, check_positive, check_range
from mpsph.measured import MEASURED_HELP as MEASURED


class PeriodicDropCase(MpsphCase):
    """A drop of one fluid in another, in a periodic square box, with surface tension.

    Shared by the drop cases: the physical options below, the two phases
    ('drop', 'matrix'), the periodic domain and the lattice. A subclass sets
    ``self.L`` (box side), ``self.dx`` and ``self.R_ref`` (the length in the
    capillary velocity sqrt(σ/(ρ R_ref)) that sets c0) in ``consume_geometry``
    and says which lattice points are in the drop with ``inside(x, y, z)``.
    ``dims`` lists the dimensions its post-processing supports (``--dim``).
    """

    t_end_default = 0.5
    mu_default = 0.05
    dims = (2,)

    def add_case_options(self, group):
        if len(self.dims) > 1:
            group.add_argument('--dim', type=int, default=2,
                               help=f'Dimension, one of {self.dims} (3D: a periodic cube).')
        self.add_geometry_options(group)
        group.add_argument('--sigma', type=float, default=1.0, help='Surface tension σ.')
        group.add_argument('--rho', type=float, default=1.0, help='Drop density.')
        group.add_argument('--mu', type=float, default=self.mu_default, help='Drop viscosity.')
        measured = MEASURED if self.swept else '.'
        group.add_argument('--density-ratio', type=float, default=1.0,
                           dest='density_ratio', help='ρ_drop/ρ_matrix, 1..1e4' + measured)
        group.add_argument('--viscosity-ratio', type=float, default=1.0,
                           dest='viscosity_ratio', help='μ_drop/μ_matrix, 1e-3..1e4' + measured)
        group.add_argument('--mach-factor', type=float, default=10.0, dest='mach_factor',
                           help='c0 / sqrt(σ/(ρ R)), the inverse capillary Mach number.')
        group.add_argument('--c-ratio', type=float, default=1.0, dest='c_ratio',
                           help='c0_matrix / c0_drop, 0.1..100; sqrt(density ratio) '
                                'gives both phases the same stiffness ρ0c²/γ '
                                '(Colagrossi & Landrini 2003) at a smaller time step.')
        group.add_argument('--t-end', type=float, default=self.t_end_default, dest='t_end',
                           help='End time.')
        group.add_argument('--walls', action='store_true', default=False,
                           help='A closed box of dummy walls instead of the periodic box '
                                '(MPI runs need it: PySPH\'s parallel manager makes no '
                                'periodic ghosts).')

    def add_geometry_options(self, group):
        pass

    def consume_case_options(self):
        o = self.options
        self.sigma = check_positive('sigma', o.sigma)
        self.rho = check_positive('rho', o.rho)
        self.mu = check_positive('mu', o.mu)
        self.ratio = check_range('density_ratio', o.density_ratio, lo=1.0, hi=1e4)
        self.mu_ratio = check_range('viscosity_ratio', o.viscosity_ratio, lo=1e-3, hi=1e4)
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        self.c_ratio = check_range('c_ratio', o.c_ratio, lo=0.1, hi=100.0)
        self.t_end = check_positive('t_end', o.t_end)
        self.dim = check_choice('dim', getattr(o, 'dim', 2), self.dims)
        self.walls = bool(o.walls)
        self.consume_geometry()
        self.c0 = self.mach_factor * math.sqrt(self.sigma / (self.rho * self.R_ref))

    def consume_geometry(self):
        raise NotImplementedError

    def inside(self, x, y, z):
        raise NotImplementedError

    def geometry_parameters(self):
        return {}

    def case_parameters(self):
        return dict(nx=self.nx, dim=self.dim, walls=self.walls, sigma=self.sigma, rho=self.rho, mu=self.mu,
                    density_ratio=self.ratio, viscosity_ratio=self.mu_ratio,
                    c0=self.c0, c_ratio=self.c_ratio, t_end=self.t_end,
                    density=getattr(self.scheme, 'density', None), kernel=self.scheme.kernel,
                    hdx=self.scheme.hdx, **self.geometry_parameters())

    def create_scheme(self):
        # the phases depend on the options: given in configure_scheme
        from mpsph.schemes import ThetaWCSPHScheme
        return ThetaWCSPHScheme(dim=2)

    def configure_scheme(self):
        from mpsph.schemes import Phase
        phases = [Phase('drop', self.rho, self.mu, self.c0),
                  Phase('matrix', self.rho / self.ratio, self.mu / self.mu_ratio,
                        self.c0 * self.c_ratio)]
        self.scheme.configure(phases=phases, dx=self.dx, dim=self.dim,
                              walls=['wall'] if self.walls else [],
                              sigma={('drop', 'matrix'): self.sigma},
                              tf=self.t_end)

    mpi_hint = 'run it with --walls on several ranks, or serially or on a GPU'

    def periodic_box(self):
        if self.walls:
            return None
        three = self.dim == 3
        return dict(xmin=0, xmax=self.L, ymin=0, ymax=self.L, zmin=0,
                    zmax=self.L if three else 0, periodic_in_x=True, periodic_in_y=True,
                    periodic_in_z=three)

    def drop_lattice(self):
        """The lattice ``{'x': .., 'y': .., 'z': ..}``, which of its points are in the
        drop and which in the box (the rest are walls)."""
        dx = self.dx
        # with walls: the lattice continues outside [0, L]^d for the kernel support
        layers = int(math.ceil(3 * self.scheme.hdx)) + 1 if self.walls else 0
        ax = np.arange(dx / 2 - layers * dx, self.L + layers * dx, dx)
        coords = [c.ravel() for c in np.meshgrid(*([ax] * self.dim), indexing='ij')]
        box = np.all([(c > 0) & (c < self.L) for c in coords], axis=0)
        if self.dim == 2:
            coords.append(np.zeros_like(coords[0]))
        mask = self.inside(*coords) & box
        return dict(zip('xyz', coords)), mask, box

    def create_particles(self):
        xyz, mask, box = self.drop_lattice()
        arrays = [self.scheme.make_phase_array('drop', rho=self.drop_density(),
                                               **{k: v[mask] for k, v in xyz.items()}),
                  self.scheme.make_phase_array('matrix',
                                               **{k: v[box & ~mask] for k, v in xyz.items()})]
        if self.walls:
            arrays.append(self.scheme.make_wall_array(
                'wall', **{k: v[~box] for k, v in xyz.items()}))
        return arrays

    def drop_density(self):
        """Initial drop density (None: the phase's ρ0)."""
        return None


class PeriodicChannelCase(MpsphCase):
    """A channel 0 ≤ y ≤ H between dummy walls, periodic in x over ``self.width``.

    Shared by the channel cases; a subclass sets ``self.H``, ``self.dx`` and
    ``self.width`` and builds its phases from :meth:`channel_lattice`. With
    ``self.closed`` (a subclass option) side walls close the box instead of the
    periodicity: PySPH's MPI parallel manager makes no periodic ghosts.
    """
    closed = False

    def periodic_box(self):
        return None if self.closed else dict(xmin=0, xmax=self.width, periodic_in_x=True)

    def channel_lattice(self):
        """Fluid lattice (x, y) and wall lattice (xw, yw): enough wall layers for
        the kernel support below y = 0 and above y = H (and beside x = 0 and x =
        width when closed)."""
        dx = self.dx
        layers = int(math.ceil(3 * self.scheme.hdx)) + 1
        side = layers if self.closed else 0
        x, y = np.mgrid[dx / 2 - side * dx:self.width + side * dx:dx,
                        dx / 2 - layers * dx:self.H + layers * dx:dx]
        x, y = x.ravel(), y.ravel()
        fluid = (y > 0) & (y < self.H) & (x > 0) & (x < self.width)
        return x[fluid], y[fluid], x[~fluid], y[~fluid]
