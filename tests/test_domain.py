"""mpsph's periodic domain gives PySPH's ghosts, particle by particle."""
import numpy as np
import pytest
from pysph.base.nnps import DomainManager, LinkedListNNPS
from pysph.base.utils import get_particle_array

from mpsph.domain import TailGhostDomainManager, domain_manager

BOX = dict(xmin=0.0, xmax=1.0, ymin=0.0, ymax=1.0, periodic_in_x=True, periodic_in_y=True)


def arrays(n=24, seed=0):
    rng = np.random.default_rng(seed)
    dx = 1.0 / n
    x, y = np.mgrid[dx / 2:1:dx, dx / 2:1:dx]
    x, y = x.ravel(), y.ravel()
    inside = (x - 0.5) ** 2 + (y - 0.5) ** 2 < 0.1
    out = []
    for name, mask in (('a', inside), ('b', ~inside)):
        pa = get_particle_array(name=name, x=x[mask], y=y[mask], h=1.3 * dx, m=dx * dx)
        pa.add_property('q')
        pa.q[:] = rng.uniform(size=mask.sum())
        out.append(pa)
    return out


def state(pas):
    """Every particle (ghosts included) as rows sorted by position, per array."""
    rows = []
    for pa in pas:
        c = {k: pa.get_carray(k).get_npy_array() for k in ('x', 'y', 'u', 'q', 'tag', 'gid')}
        r = np.c_[c['x'], c['y'], c['u'], c['q'], c['tag'], c['gid']]
        rows.append(r[np.lexsort((r[:, 1], r[:, 0]))])
    return rows


def evolve(dm, steps=8, add_at=None, seed=1):
    """Random motion across the box edges, updating the domain every step."""
    rng = np.random.default_rng(seed)
    pas = arrays()
    nnps = LinkedListNNPS(dim=2, particles=pas, domain=dm, radius_scale=2.0)
    for k in range(steps):
        for pa in pas:
            n = pa.get_number_of_particles()
            pa.get_carray('x').get_npy_array()[:] += 0.02 * rng.standard_normal(n)
            pa.get_carray('y').get_npy_array()[:] += 0.01 + 0.02 * rng.standard_normal(n)
            pa.get_carray('u').get_npy_array()[:] = rng.uniform(size=n)
        if k == add_at:       # a user adds particles between two updates
            pas[0].add_particles(x=[0.01, 0.5], y=[0.5, 0.99], h=[0.05, 0.05], q=[3., 4.])
        nnps.update_domain()
        nnps.update()
    return state(pas)


@pytest.mark.parametrize('add_at', [None, 4])
def test_same_ghosts_as_pysph(add_at):
    ours = domain_manager(**BOX)
    assert type(ours.manager) is TailGhostDomainManager
    for a, b in zip(evolve(ours, add_at=add_at), evolve(DomainManager(**BOX), add_at=add_at)):
        assert a.shape == b.shape
        assert np.array_equal(a, b)
        assert (a[:, 4] == 2).sum() > 0          # there are ghosts to compare
