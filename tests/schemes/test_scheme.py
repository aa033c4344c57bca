"""The scheme registry and what the scheme assembles for a scene."""
import math

import pytest

from mpsph.schemes import SCHEMES, ISPHProjectionScheme, Phase, ThetaWCSPHScheme
from mpsph.checks import ParameterError
from tests.helpers import run_cli

TWO_PHASES = [Phase('a', 1.0, 0.1, 1.0), Phase('b', 0.001, 0.001, 1.0)]


def names(groups):
    return {g.name: sorted({type(e).__name__ for e in g.equations}) for g in groups}


def two(mu=0.1):
    return [Phase('a', 1.0, mu, 10.0), Phase('b', 1.0, mu, 10.0)]


def test_registry():
    assert SCHEMES == {'theta_wcsph': ThetaWCSPHScheme, 'isph': ISPHProjectionScheme}


def test_only_what_the_scene_needs(scheme_cls=ThetaWCSPHScheme):
    full = names(scheme_cls(two(), walls=['w'], dx=0.01, sigma={('a', 'b'): 1.0},
                            gravity=(0, -1, 0)).get_equations())
    assert set(full) == {'density_normal', 'walls', 'forces'}
    assert {'CurvatureRenormalized', 'SurfaceForceCSF', 'ViscousForceHarmonicMean',
            'ViscousForceWallNoSlip', 'BodyAcceleration'} <= set(full['forces'])
    bare = names(scheme_cls(two(mu=0.0), dx=0.01).get_equations())
    assert set(bare) == {'density_normal', 'forces'}           # no walls group
    assert bare['forces'] == ['PressureForceNumberDensity']     # no σ, μ, g
    assert 'ColorGradientNumberDensity' not in bare['density_normal']
    single = scheme_cls([Phase('water', 1000.0, 1e-3, 20.0)], walls=['w'], dx=0.01,
                        gravity=(0, -9.81, 0), density='continuity')
    eqs = names(single.get_equations())
    # free surface, no air: the continuity density, the walls keep their lattice Θ
    assert eqs['density_normal'] == ['TaitEOSPhase']
    assert 'ContinuityNumberDensity' in eqs['forces']
    cont = names(scheme_cls(two(), dx=0.01, density='continuity').get_equations())
    assert {'ContinuityNumberDensity', 'DensityDiffusionMolteni'} <= set(cont['forces'])
    assert 'NumberDensitySummation' not in cont['density_normal']


def test_slip_walls_exert_no_viscous_stress():
    def wall_sources(scheme):
        return sorted({s for g in scheme.get_equations() for e in g.equations
                       if type(e).__name__ == 'ViscousForceWallNoSlip' for s in e.sources})
    assert wall_sources(ThetaWCSPHScheme(two(), walls=['w', 'side'], dx=0.01)) == ['side', 'w']
    assert wall_sources(ThetaWCSPHScheme(two(), walls=['w', 'side'], slip_walls=['side'],
                                         dx=0.01)) == ['w']
    assert wall_sources(ThetaWCSPHScheme(two(), walls=['side'], slip_walls=['side'],
                                         dx=0.01)) == []
    with pytest.raises(ParameterError, match="slip wall 'x' is not one of the walls"):
        ThetaWCSPHScheme(two(), walls=['w'], slip_walls=['x'], dx=0.01)


def test_time_step_limits():
    s = ThetaWCSPHScheme([Phase('l', 1000.0, 1.0, 20.0), Phase('g', 1.0, 0.01, 600.0)],
                         dx=0.01, hdx=1.5, sigma={('l', 'g'): 0.5}, gravity=(0, -9.81, 0),
                         dt_factor=0.8)
    h = 0.015
    lim = s.dt_limits()
    assert lim['cfl'] == pytest.approx(0.25 * h / 600.0)
    assert lim['viscous'] == pytest.approx(0.125 * h * h / 0.01)   # ν of the gas
    assert lim['body_force'] == pytest.approx(0.25 * math.sqrt(h / 9.81))
    assert lim['capillary'] == pytest.approx(0.25 * math.sqrt(500.5 * h ** 3 / (2 * math.pi * 0.5)))
    assert s.get_timestep() == pytest.approx(0.8 * min(lim.values()))
    assert 'bulk_viscous' not in lim
    s.configure(bulk_viscosity=2.0)
    assert s.dt_limits()['bulk_viscous'] == pytest.approx(0.125 * h * h / 2.0)


@pytest.mark.smoke
def test_continuity_variant_runs_the_static_drop(tmp_path):
    res, _ = run_cli('static_drop', ['--nx', '6', '--max-steps', '20', '--density',
                                     'continuity'], tmp_path)
    assert res['parameters']['density'] == 'continuity' and res['steps'] == 20


def test_reconfigure_updates_derived_values():
    s = ThetaWCSPHScheme(two(), dx=0.01)
    assert s.fluids == ['a', 'b'] and not s.has_free_surface
    s.configure(phases=[Phase('water', 1000.0, 1e-3, 20.0)], walls=['tank'],
                density='continuity')
    assert s.fluids == ['water'] and s.solids == ['tank'] and s.has_free_surface
    assert s.dt_limits()['cfl'] == pytest.approx(0.25 * 0.015 / 20.0)


def isph_names(stages):
    """Equation class names per ISPH stage (groups flattened, nested ones too)."""
    def flat(groups):
        out = set()
        for g in groups:
            for e in g.equations:
                out |= flat([e]) if hasattr(e, 'equations') else {type(e).__name__}
        return out
    return [flat(stage) for stage in stages.groups]


def test_isph_assembles_only_what_the_scene_needs():
    full = isph_names(ISPHProjectionScheme(walls=['w'], dx=0.01, mu=0.01,
                                           gravity=(0, -1, 0)).get_equations())
    assert len(full) == 3                                   # predictor, projection, density
    assert {'ViscousForceHarmonicMean', 'ViscousForceWallNoSlip', 'BodyAcceleration',
            'WallExtrapolationAdami'} <= full[0]
    assert {'VelocityDivergenceRHS', 'PPEStart', 'PPEOperatorProduct',
            'ProjectionPressureAcceleration'} <= full[1]
    assert {'DensityDeficitRHS', 'DensityCorrectionDisplacement'} <= full[2]
    assert not any('MirrorGhost' in n for stage in full for n in stage)
    bare = isph_names(ISPHProjectionScheme(dx=0.01, correction='single').get_equations())
    assert len(bare) == 2
    assert bare[0] == {'NumberDensitySummation', 'PredictorAccelerationReset'}
    ghost = isph_names(ISPHProjectionScheme(dx=0.01, wall_model='ghost').get_equations())
    assert 'MirrorGhostCopy' in ghost[1] and 'MirrorGhostDensity' in ghost[0]


@pytest.mark.parametrize('kw, name', [
    (dict(correction='triple'), 'correction'), (dict(wall_model='mirror'), 'wall_model'),
    (dict(tolerance=0.0), 'tolerance'), (dict(tolerance=0.5), 'tolerance'),
    (dict(max_iterations=0), 'max_iterations'), (dict(cfl=1.5), 'cfl'),
    (dict(u_ref=0.0), 'u_ref'), (dict(wall_model='ghost', walls=['w']), 'ghost'),
    (dict(exact_projection=True), 'exact_projection takes several phases'),
    (dict(exact_projection=True, wall_model='ghost', phases=TWO_PHASES), 'dummy walls'),
    (dict(sigma=1.0), 'surface tension'), (dict(sigma=-1.0), 'sigma'),
    (dict(phases=TWO_PHASES, sigma=1.0, csf='other'), 'csf'),
    (dict(phases=TWO_PHASES, sigma=1.0, normal_epsilon=1.0), 'normal_epsilon')])
def test_isph_rejects_bad_parameters(kw, name):
    with pytest.raises(ParameterError, match=name):
        ISPHProjectionScheme(dx=0.01, **kw)


def test_two_phase_isph_with_surface_tension_assembles_the_balanced_force():
    """The exact projection and surface tension: the colour, normals and curvature in
    the predictor with the force in the gradient's form (Brackbill's on request), the
    exact operator's halves in the projection, ghosts copying what the predictor reads."""
    s = ISPHProjectionScheme(dx=0.01, phases=TWO_PHASES, sigma=1.0, exact_projection=True,
                             periodic=True)
    names = isph_names(s.get_equations())
    assert {'ColorGradientNumberDensity', 'UnitNormalThreshold', 'CurvatureRenormalized',
            'SurfaceForceProjectionForm', 'PredictorPressureSolution',
            'MirrorGhostNormalCopy', 'MirrorGhostInterfaceDistance'} <= names[0]
    assert {'ExactProjectionVelocity', 'ExactPPEStart', 'ExactGradientProduct',
            'ExactDivergenceProduct', 'MirrorGhostVectorCopy'} <= names[1]
    assert not {'PPEStart', 'VelocityDivergenceRHS', 'SurfaceForceCSF'} & (names[0] | names[1])
    s.configure(csf='brackbill', curvature_smoothing=True)
    names = isph_names(s.get_equations())
    assert {'SurfaceForceCSF', 'CurvatureSmoothing'} <= names[0]
    assert 'capillary' in s.dt_limits()


def test_only_an_arrays_first_contact_angle_resets_its_blend():
    # walls of two angles: the fluid's second correction (a group of its own) keeps
    # the first one's α (ContactAngleNormal.first)
    s = ThetaWCSPHScheme(two(), walls=['w1', 'w2'], dx=0.01, sigma={('a', 'b'): 1.0},
                         contact_angle={'w1': 30.0, 'w2': 120.0})
    first = {}
    for g in s.get_equations():
        for e in g.equations:
            if type(e).__name__ == 'ContactAngleNormal' and e.dest in ('a', 'b'):
                first.setdefault(e.dest, []).append((g.name, e.theta, e.first))
    assert first == {p: [('density_normal', 30.0, 1.0), ('normal_angle_2', 120.0, 0.0)]
                     for p in ('a', 'b')}


@pytest.mark.parametrize('density', ['summation', 'continuity', 'mass'])
def test_the_start_density_gives_the_asked_pressure(density):
    """The Tait EOS of the density a phase starts at, as that density form sees it (the
    lattice sum of ρ for a summation, ρ itself for the continuity density), returns the
    pressure asked for: off by the lattice sum (−0.5 ρgH at c0 = 10 √(gH)), a stratified
    start would not be at rest."""
    import numpy as np
    s = ThetaWCSPHScheme([Phase('heavy', 1000.0, 1e-3, 10.0), Phase('light', 1.0, 1e-5, 316.0)],
                         dx=0.05, gravity=(0, -1, 0), density=density, p_b=2.0)
    p = np.array([2.0, 50.0, 500.0])
    for name in ('heavy', 'light'):
        ph = s.phase(name)
        rho = s.density_for_pressure(name, p) * (1.0 if density == 'continuity'
                                                 else s.lattice_theta())
        B = ph.rho0 * ph.c0 ** 2 / ph.gamma
        assert s.p_b + B * ((rho / ph.rho0) ** ph.gamma - 1.0) == pytest.approx(p, rel=1e-12)


@pytest.mark.smoke
def test_a_continuity_tank_starts_hydrostatic(tmp_path):
    """One step of the two-layer tank with the continuity density: the heavy layer's
    pressure is hydrostatic (the start density inverts the EOS without the lattice sum)."""
    import glob
    import numpy as np
    from mpsph.cases.hydrostatic_tank import hydrostatic_pressure
    from mpsph.postprocess import load_last
    res, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--max-steps', '1', '--scheme', 'wcsph',
                                          '--outside-measured-range', '--density',
                                          'continuity'], tmp_path)
    par = res['parameters']
    heavy = load_last(glob.glob(str(tmp_path / '*.hdf5')))['arrays']['heavy']
    rho1, g, H = par['rho1'], par['g'], par['height']
    exact = par['p_b'] + hydrostatic_pressure(heavy.y, H, 0.5 * H, rho1,
                                              rho1 / par['density_ratio'], g)
    assert np.max(np.abs(heavy.p - exact)) < 0.02 * rho1 * g * H


@pytest.mark.parametrize('pressure', ['density_weighted', 'theta'])
def test_the_order_of_the_phases_does_not_change_the_physics(pressure):
    """The two-layer tank at 1000:1 (walls above the light layer and below the heavy
    one) evaluated with its phases listed either way round: the same accelerations to
    round-off. With the walls' density taken from the first phase the density-weighted
    pressure pair of the light particles under the top wall differed (the wall then
    weighs as the heavy fluid)."""
    import numpy as np
    from pysph.base.nnps import DomainManager
    from tests.helpers import evaluate
    dx, L, H = 0.1, 1.2, 1.0
    xs = (np.arange(12) + 0.5) * dx
    X, Y = np.meshgrid(xs, (np.arange(10) + 0.5) * dx, indexing='ij')
    X, Y = X.ravel(), Y.ravel()
    XW, YW = np.meshgrid(xs, np.concatenate([-(np.arange(3) + 0.5) * dx,
                                             H + (np.arange(3) + 0.5) * dx]), indexing='ij')
    heavy, light = (Phase('heavy', 1.0, 0.01, 10.0),
                    Phase('light', 1e-3, 1e-4, 10.0 * math.sqrt(1000.0)))
    acc = []
    for phases in ([heavy, light], [light, heavy]):
        s = ThetaWCSPHScheme(phases, walls=['wall'], dx=dx, gravity=(0, -1, 0),
                             pressure=pressure, p_b=10.0)
        p = 10.0 + np.where(Y >= 0.5, 1e-3 * (H - Y), 0.5e-3 + (0.5 - Y))
        arrays = []
        for name, sel in (('heavy', Y < 0.5), ('light', Y >= 0.5)):
            arrays.append(s.make_phase_array(name, x=X[sel], y=Y[sel],
                                             rho=s.density_for_pressure(name, p[sel])))
        arrays.append(s.make_wall_array('wall', x=XW.ravel(), y=YW.ravel()))
        evaluate(arrays, s.get_equations(), s.get_kernel(),
                 domain=DomainManager(xmin=0, xmax=L, periodic_in_x=True))
        acc.append({pa.name: np.concatenate([pa.au, pa.av]) for pa in arrays[:2]})
    for name in ('heavy', 'light'):
        scale = np.max(np.abs(acc[0][name])) + 1.0
        assert np.max(np.abs(acc[0][name] - acc[1][name])) < 1e-9 * scale


def test_isph_takes_the_common_kernel_options(tmp_path):
    """--hdx (defined by the WCSPH scheme where a case offers both) reaches ISPH too:
    measured, the ISPH static drop with --kernel WendlandQuintic --hdx 1.5 ran at
    h = Δx while it was ignored (a 2Δx support; the Laplace jump 93 % off)."""
    from tests.cases.test_cases_run import configured_case
    app = configured_case('static_drop', ['--scheme', 'isph', '--kernel', 'WendlandQuintic',
                                          '--hdx', '1.5', '--curvature-smoothing'], tmp_path)
    s = app.scheme.scheme
    assert s.name == 'isph' and s.hdx == 1.5 and s.curvature_smoothing
