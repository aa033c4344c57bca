"""Particle → grid fields (PySPH's Interpolator) and the c = 0.5 interface contour.

The contour comes from contourpy, the marching-squares library behind
matplotlib's ``contour``; nothing here re-implements contouring.
"""
import numpy as np


def grid_field(arrays, prop, xlim, ylim, n, periodic=False, method='shepard'):
    """Interpolate ``prop`` of the particle ``arrays`` on an n × n cell-centred grid.

    Only real particles (``tag == 0``) are used; with ``periodic`` the box
    ``xlim × ylim`` is periodic in both directions. Returns ``(X, Y, F)``.
    """
    from compyle.config import get_config
    from pysph.base.nnps import DomainManager
    from pysph.tools.interpolator import Interpolator
    cfg = get_config()
    saved = cfg.use_opencl, cfg.use_cuda
    # post-processing runs on the CPU whatever backend the run used
    cfg.use_opencl = cfg.use_cuda = False
    try:
        arrays = [real_particles(pa, ('x', 'y', 'z', 'h', 'm', 'rho', prop))
                  for pa in arrays]
        dx = (xlim[1] - xlim[0]) / n
        dy = (ylim[1] - ylim[0]) / n
        X, Y = np.meshgrid(np.linspace(xlim[0] + dx / 2, xlim[1] - dx / 2, n),
                           np.linspace(ylim[0] + dy / 2, ylim[1] - dy / 2, n))
        dm = None
        if periodic:
            dm = DomainManager(xmin=xlim[0], xmax=xlim[1], ymin=ylim[0], ymax=ylim[1],
                               periodic_in_x=True, periodic_in_y=True)
        interp = Interpolator(arrays, x=X, y=Y, domain_manager=dm, method=method)
        return X, Y, interp.interpolate(prop)
    finally:
        cfg.use_opencl, cfg.use_cuda = saved


def real_particles(pa, props):
    """A host copy of ``props`` of array ``pa`` without ghosts (``tag != 0``).

    Output of a GPU run includes the periodic ghosts; this drops them.
    """
    from pysph.base.utils import get_particle_array
    real = pa.tag == 0
    return get_particle_array(name=pa.name, **{p: np.array(getattr(pa, p)[real])
                                                for p in props})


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
