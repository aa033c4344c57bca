"""PySPH 1.0b2's OpenCL/CUDA paths call ``int()`` on one-element arrays
(``base/device_helper.py``: ``int(num_real_particles.get())``). numpy < 2.4 warns
(DeprecationWarning), numpy >= 2.4 raises TypeError; mpsph pins numpy < 2.4."""
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import opencl_available, OPENCL_MISSING

SCRIPT = r'''
import warnings
import numpy as np
from compyle.config import get_config
get_config().use_opencl = True
from pysph.base.utils import get_particle_array
from pysph.base.device_helper import DeviceHelper
pa = get_particle_array(name='f', x=np.arange(5.0), backend='opencl')
pa.set_device_helper(DeviceHelper(pa, backend='opencl'))
with warnings.catch_warnings(record=True) as w:
    warnings.simplefilter('always')
    pa.gpu.align_particles()
hits = [x for x in w if 'ndim > 0 to a scalar' in str(x.message)]
print('NREAL', pa.gpu.num_real_particles, 'HITS', len(hits))
'''


def test_numpy_is_pinned_below_2_4():
    major, minor = (int(v) for v in np.__version__.split('.')[:2])
    assert (major, minor) < (2, 4), (
        f'numpy {np.__version__}: PySPH 1.0b2 GPU paths crash with numpy >= 2.4')


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
def test_device_helper_path_that_numpy_2_4_breaks_works_under_the_pin():
    out = subprocess.run([sys.executable, '-c', SCRIPT], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
    line = [ln for ln in out.stdout.splitlines() if ln.startswith('NREAL')][0].split()
    # the call numpy 2.4 rejects is really made (it warns here) and gives the right count
    assert int(line[1]) == 5
    assert int(line[3]) >= 1
