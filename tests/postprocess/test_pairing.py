"""Nearest-neighbour distances and the pairing metrics of a final state."""
import numpy as np
import pytest
from pysph.base.utils import get_particle_array

from mpsph.postprocess import nearest_distances, pairing_metrics
from tests.helpers import lattice


def test_lattice_and_one_pair():
    """A lattice: every nearest neighbour at Δx, nothing paired; one particle moved
    0.6Δx towards its neighbour pairs those two (2 of 100, at 0.4Δx); particles
    that are not real (tag != 0) are left out."""
    dx = 0.1
    x, y = lattice(10, dx)
    pa = get_particle_array(name='f', x=x, y=y)
    assert nearest_distances([pa]) == pytest.approx(np.full(100, dx))
    assert pairing_metrics([pa], dx) == {'nearest_min': pytest.approx(1.0),
                                         'paired_fraction': 0.0}
    pa.x[0] += 0.6 * dx                         # its right-hand neighbour is 0.4Δx away
    m = pairing_metrics([pa], dx)
    assert m['nearest_min'] == pytest.approx(0.4) and m['paired_fraction'] == 0.02
    ghost = get_particle_array(name='g', x=[5.0], y=[5.0])
    ghost.tag[:] = 1                            # non-real particles are left out
    assert pairing_metrics([pa, ghost], dx) == m
