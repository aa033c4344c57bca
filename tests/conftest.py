import os

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def opencl_available():
    try:
        import pyopencl as cl
        return len(cl.get_platforms()) > 0
    except Exception:
        return False


@pytest.fixture
def rng():
    return np.random.default_rng(12345)
