"""PySPH's periodic/mirror domain with a cheaper ghost removal on the CPU.

PySPH's ``CPUDomainManager`` removes the previous step's periodic ghosts with
``ParticleArray.remove_tagged_particles``: a swap-with-last removal followed by
``align_particles`` over every property. With the ~40 properties of a
two-phase scheme this is ~90 % of a domain update and, called twice per
predictor–corrector step, 40–48 % of mpsph's step (profiled on the squircle,
6 400 particles, one core: 5.3 ms of a 5.9 ms update).

Between two updates nothing reorders the particles: PySPH appends the ghosts it
creates after the real ones. Removing them is then a truncation of every
property to the number of real particles, which is what
:class:`TailGhostDomainManager` does when it finds that layout; otherwise
(particles added or removed by the user in between) it calls PySPH's own
removal. Box-wrapping, ghost creation, the cell size and the GPU and parallel
paths are PySPH's, unchanged. Tested against PySPH's manager particle by
particle (``tests/test_domain.py``).
"""
import numpy as np
from pysph.base.nnps import DomainManager
from pysph.base.nnps_base import CPUDomainManager
from pysph.base.utils import ParticleTAGS

Ghost = ParticleTAGS.Ghost


class TailGhostDomainManager(CPUDomainManager):
    """``CPUDomainManager`` whose ghost removal truncates when ghosts are at the tail."""

    def _remove_ghosts(self):
        for wrapper in self.pa_wrappers:
            pa = wrapper.pa
            # the carray's own view: ``pa.tag`` can be a stale, shorter view
            tag = pa.get_carray('tag').get_npy_array()
            n_real = int(np.count_nonzero(tag == 0))
            if n_real == len(tag):
                continue
            if np.any(tag[:n_real]) or np.any(tag[n_real:] != Ghost):
                pa.remove_tagged_particles(Ghost)   # PySPH's general removal
            else:
                pa.resize(n_real)


def domain_manager(**kw):
    """A PySPH ``DomainManager(**kw)``; on the CPU with the tail-truncating removal."""
    dm = DomainManager(**kw)
    if type(dm.manager) is CPUDomainManager:
        dm.manager = TailGhostDomainManager(backend=dm.backend, **kw)
    return dm
