"""The reductions of ``reduce`` see the real particles, and only them, on every backend."""
import numpy as np
import pytest
from pysph.base.utils import get_particle_array

from mpsph.equations.reduction import real_count, real_max, real_sum
from tests.conftest import opencl_available, OPENCL_MISSING

N_REAL, N_GHOST = 1000, 37


def array_with_ghosts(rng):
    """Real particles first, then ghosts (tag 2, a mirror ghost's) holding large stale
    values that a sum over every particle would count."""
    n = N_REAL + N_GHOST
    pa = get_particle_array(name='fluid', x=np.zeros(n))
    pa.add_property('rz')
    pa.add_property('nnz', type='int')
    pa.rz[:] = rng.standard_normal(n)
    pa.rz[N_REAL:] = 1e6
    pa.nnz[:] = rng.integers(0, 40, n)
    pa.nnz[N_REAL:] = 999
    pa.tag[N_REAL:] = 2
    return pa


def expected(pa):
    real = pa.tag == 0
    return pa.rz[real].sum(), pa.nnz[real].max(), int(real.sum())


def test_host_reductions_count_the_real_particles_only(rng):
    pa = array_with_ghosts(rng)
    s, m, n = expected(pa)
    assert real_sum(pa, 'rz') == pytest.approx(s, rel=1e-15, abs=1e-12)
    assert real_max(pa, 'nnz') == m
    assert real_count(pa) == n == N_REAL


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
def test_device_reductions_match_the_host(rng):
    """On OpenCL (PoCL, double) the same particle set: the ghosts' 1e6 and 999 would
    show at once in a sum or maximum over the whole device array."""
    from compyle.config import get_config
    from pysph.base.device_helper import DeviceHelper

    cfg = get_config()
    old = cfg.use_double
    cfg.use_double = True
    try:
        pa = array_with_ghosts(rng)
        s, m, n = expected(pa)
        pa.set_device_helper(DeviceHelper(pa, backend='opencl'))
        assert pa.gpu is not None
        assert real_sum(pa, 'rz') == pytest.approx(s, rel=1e-12, abs=1e-10)
        assert real_max(pa, 'nnz') == m
        assert real_count(pa) == n
    finally:
        cfg.use_double = old
