"""Particle → grid fields (PySPH's Interpolator) and the c = 0.5 interface contour.

The contour comes from contourpy, the marching-squares library behind
matplotlib's ``contour``; nothing here re-implements contouring.
"""
import numpy as np


_SAMPLERS = {}


def grid_field(arrays, prop, xlim, ylim, n, periodic=False, method='shepard'):
    """Interpolate ``prop`` of the particle ``arrays`` on a cell-centred grid of
    ``n`` × ``n`` cells (or ``n = (nx, ny)``).

    Only real particles (``tag == 0``) are used; with ``periodic`` the box
    ``xlim × ylim`` is periodic in both directions (or ``periodic = (in_x, in_y)``).
    Returns ``(X, Y, F)``.

    The PySPH Interpolator of a grid is kept and given the new arrays on later
    calls (``update_particle_arrays``): a new one would compile its code again if its
    groups got new names (:func:`mpsph.schemes.groups.groups_numbered_afresh`), ~20 s
    per output file of a time series.
    """
    from compyle.config import get_config
    cfg = get_config()
    saved = cfg.use_opencl, cfg.use_cuda
    # post-processing runs on the CPU whatever backend the run used
    cfg.use_opencl = cfg.use_cuda = False
    try:
        arrays = [real_particles(pa, ('x', 'y', 'z', 'h', 'm', 'rho', prop))
                  for pa in arrays]
        nx, ny = (n, n) if np.ndim(n) == 0 else n
        periodic = (periodic, periodic) if np.ndim(periodic) == 0 else tuple(periodic)
        key = (tuple(xlim), tuple(ylim), int(nx), int(ny), periodic, method, prop,
               tuple(pa.name for pa in arrays))
        if key not in _SAMPLERS:
            if len(_SAMPLERS) >= 8:
                _SAMPLERS.pop(next(iter(_SAMPLERS)))
            _SAMPLERS[key] = _make_sampler(arrays, xlim, ylim, nx, ny, periodic, method)
        else:
            _SAMPLERS[key][2].update_particle_arrays(arrays)
        X, Y, interp = _SAMPLERS[key]
        return X, Y, interp.interpolate(prop)
    finally:
        cfg.use_opencl, cfg.use_cuda = saved


def _make_sampler(arrays, xlim, ylim, nx, ny, periodic, method):
    from pysph.base.nnps import DomainManager
    from pysph.tools.interpolator import Interpolator
    from mpsph.schemes.groups import groups_numbered_afresh
    dx = (xlim[1] - xlim[0]) / nx
    dy = (ylim[1] - ylim[0]) / ny
    X, Y = np.meshgrid(np.linspace(xlim[0] + dx / 2, xlim[1] - dx / 2, nx),
                       np.linspace(ylim[0] + dy / 2, ylim[1] - dy / 2, ny))
    dm = None
    if any(periodic):
        dm = DomainManager(xmin=xlim[0], xmax=xlim[1], ymin=ylim[0], ymax=ylim[1],
                           periodic_in_x=bool(periodic[0]), periodic_in_y=bool(periodic[1]))
    with groups_numbered_afresh():
        return X, Y, Interpolator(arrays, x=X, y=Y, domain_manager=dm, method=method)


def real_particles(pa, props):
    """A host copy of ``props`` of array ``pa`` without ghosts (``tag != 0``).

    Output of a GPU run includes the periodic ghosts; this drops them.
    """
    from pysph.base.utils import get_particle_array
    real = pa.tag == 0
    return get_particle_array(name=pa.name, **{p: np.array(getattr(pa, p)[real])
                                                for p in props})


def nearest_distances(arrays):
    """Distance of every real particle of ``arrays`` to its nearest neighbour among
    them (brute force in chunks of 512: fine to ~10⁵ particles)."""
    pts = np.concatenate([np.c_[r.x, r.y] for r in
                          (real_particles(pa, ('x', 'y')) for pa in arrays)])
    out = np.empty(len(pts))
    for i in range(0, len(pts), 512):
        d2 = ((pts[i:i + 512, None, :] - pts[None, :, :]) ** 2).sum(-1)
        d2[np.arange(d2.shape[0]), np.arange(i, i + d2.shape[0])] = np.inf
        out[i:i + 512] = np.sqrt(d2.min(axis=1))
    return out


def pairing_metrics(arrays, dx):
    """Particle pairing of a final state: the smallest nearest-neighbour distance and the
    fraction of particles with a neighbour closer than Δx/2 (both in units of Δx)."""
    d = nearest_distances(arrays) / dx
    return {'nearest_min': float(d.min()), 'paired_fraction': float(np.mean(d < 0.5))}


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
