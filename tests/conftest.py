import functools
import os

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# the case runs of the tests are OpenMP builds on one thread each (tests.helpers.on_openmp):
# pytest-xdist already gives every core a worker
os.environ['OMP_NUM_THREADS'] = '1'




def _compile_in_process_code_unoptimised():
    """The code PySPH generates inside the test process (an equation set on a few
    particles through ``SPHEvaluator``, a small Application) is compiled with ``-O0``
    after compyle's ``-O3``: the tests check what it computes, not how fast, and gcc
    takes a third of the time (9 s against 21 s with Cython for a typical set). The
    case runs are separate processes and keep ``-O3``. x86-64 arithmetic is IEEE at
    every level without ``-ffast-math``, so the results are the same."""
    from compyle.ext_module import ExtModule
    optimised = ExtModule._get_extra_args

    def extra_args(self):
        compile_args, link_args = optimised(self)
        return compile_args + ['-O0'], link_args
    ExtModule._get_extra_args = extra_args


_compile_in_process_code_unoptimised()

TIERS = ('smoke', 'coarse', 'slow')


def pytest_collection_modifyitems(config, items):
    """A test without a tier marker is a unit test: ``pytest -m unit``."""
    for item in items:
        if not {m.name for m in item.iter_markers()} & set(TIERS):
            item.add_marker(pytest.mark.unit)


OPENCL_MISSING = ('no OpenCL device that builds a kernel here (pocl-binary-distribution; '
                  'PoCL fails on a CPU its LLVM does not know)')


@functools.lru_cache(maxsize=None)
def opencl_available():
    """Whether an OpenCL device here builds and runs a double-precision kernel (PoCL
    lists its device on a CPU its LLVM does not know, an 'AMD EPYC' read as 'generic',
    and then fails every build: "unknown target CPU 'generic'")."""
    try:
        import pyopencl as cl
        ctx = cl.Context(cl.get_platforms()[0].get_devices())
        queue = cl.CommandQueue(ctx)
        prog = cl.Program(ctx, "__kernel void twice(__global double *a)"
                               "{ a[get_global_id(0)] *= 2.0; }").build()
        a = np.ones(4)
        buf = cl.Buffer(ctx, cl.mem_flags.READ_WRITE | cl.mem_flags.COPY_HOST_PTR, hostbuf=a)
        prog.twice(queue, a.shape, None, buf)
        cl.enqueue_copy(queue, a, buf)
        return bool(np.all(a == 2.0))
    except Exception:
        return False


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
