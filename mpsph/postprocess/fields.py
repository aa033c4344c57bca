"""Particle → grid fields (PySPH's Interpolator) and the c = 0.5 interface contour.

The contour comes from contourpy, the marching-squares library behind
matplotlib's ``contour``; nothing here re-implements contouring.
"""
import numpy as np


def grid_field(arrays, prop, xlim, ylim, n, domain_manager=None, method='shepard'):
    """Interpolate ``prop`` of the particle ``arrays`` on an n × n cell-centred grid.

    Only real particles (``tag == 0``) are used; periodic images are rebuilt by
    ``domain_manager`` when given. Returns ``(X, Y, F)``.
    """
    from pysph.tools.interpolator import Interpolator
    arrays = [real_particles(pa) for pa in arrays]
    dx = (xlim[1] - xlim[0]) / n
    dy = (ylim[1] - ylim[0]) / n
    X, Y = np.meshgrid(np.linspace(xlim[0] + dx / 2, xlim[1] - dx / 2, n),
                       np.linspace(ylim[0] + dy / 2, ylim[1] - dy / 2, n))
    interp = Interpolator(arrays, x=X, y=Y, domain_manager=domain_manager,
                          method=method)
    return X, Y, interp.interpolate(prop)


def real_particles(pa):
    """A copy of particle array ``pa`` without ghost particles (``tag != 0``)."""
    out = pa.extract_particles(np.where(pa.tag == 0)[0])
    out.set_name(pa.name)
    return out


def contour_lines(X, Y, F, level=0.5):
    """Lines of the ``level`` iso-contour of the grid field F: a list of (N, 2) arrays."""
    import contourpy
    gen = contourpy.contour_generator(X, Y, F)
    return [ln for ln in gen.lines(level) if len(ln) > 1]


def contour_length(lines):
    """Total length of contour lines (closed lines are closed by contourpy)."""
    return float(sum(np.sum(np.hypot(*np.diff(ln, axis=0).T)) for ln in lines))


def polygon_area_centroid(line):
    """Signed-area-free (absolute) area and centroid of a closed contour line."""
    x, y = line[:, 0], line[:, 1]
    cross = x[:-1] * y[1:] - x[1:] * y[:-1]
    a = 0.5 * np.sum(cross)
    cx = np.sum((x[:-1] + x[1:]) * cross) / (6 * a)
    cy = np.sum((y[:-1] + y[1:]) * cross) / (6 * a)
    return abs(a), np.array([cx, cy])


def interface_length_sph(arrays):
    r"""Lecture's :math:`S \approx \sum_a |\mathbf{n}_a| m_a/\rho_a` over real particles."""
    return float(sum(np.sum((pa.nmag * pa.m / pa.rho)[pa.tag == 0]) for pa in arrays))
