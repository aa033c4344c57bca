import os

import numpy as np
import pytest

from mpsph.cli import examples_package

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ``import mpsph.examples.X`` in any test, in any order (each pytest-xdist worker is a
# fresh interpreter): from the checkout, mpsph/ has no examples subpackage until
# mpsph.cli registers the top-level examples/ under that name
examples_package()


def opencl_available():
    try:
        import pyopencl as cl
        return len(cl.get_platforms()) > 0
    except Exception:
        return False


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
