"""Bad input fails before code generation with the parameter's name and range."""
import pytest

from mpsph.cases import load_case
from mpsph.schemes import Phase, ThetaWCSPHScheme
from mpsph.checks import ParameterError


@pytest.mark.parametrize('kw, name', [
    (dict(rho0=-1, mu=1, c0=1), 'w.rho0'),
    (dict(rho0=1, mu=-0.1, c0=1), 'w.mu'),
    (dict(rho0=1, mu=1, c0=0), 'w.c0'),
    (dict(rho0=1, mu=1, c0=1, gamma=0.5), 'w.gamma'),
    (dict(rho0=float('nan'), mu=1, c0=1), 'w.rho0'),
])
def test_phase_parameters(kw, name):
    with pytest.raises(ParameterError, match=name.replace('.', r'\.')):
        Phase('w', **kw)


def two_phases():
    return [Phase('a', 1, 0.1, 10), Phase('b', 1, 0.1, 10)]


@pytest.mark.parametrize('kw, pattern', [
    (dict(sigma={('a', 'x'): 1.0}), "unknown phase 'x'"),
    (dict(sigma={('a', 'b'): -1.0}), 'sigma'),
    (dict(sigma={('a', 'a'): 1.0}), 'pairs of two different phases'),
    (dict(hdx=5.0), "'hdx' must satisfy 1.0 <= hdx <= 3.0"),
    (dict(hdx=0.5), "'hdx'"),
    (dict(density='foo'), "'density' must be one of"),
    (dict(kernel='Nope'), "'kernel'"),
    (dict(dt_factor=0.0), "'dt_factor'"),
    (dict(dt_factor=3.0), "'dt_factor'"),
    (dict(delta=2.0), "'delta'"),
    (dict(dim=4), "'dim'"),
    (dict(dx=-0.1), "'dx'"),
    (dict(gravity=(0, float('inf'), 0)), r"gravity\[1\]"),
    (dict(normal_epsilon=0.0), "'normal_epsilon'"),
    (dict(p_b=-1.0), "'p_b'"),
    (dict(bulk_viscosity=-0.1), "'bulk_viscosity'"),
    (dict(free_surface=True), 'single phase'),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'w': 180.0}),
     r"'contact_angle\['w'\]' must satisfy 0.0 < "),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'w': 0.0}), 'contact_angle'),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'x': 30.0}),
     "wall 'x' is not one of the walls"),
    (dict(walls=['w'], contact_angle={'w': 30.0}), 'contact_angle needs surface tension'),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'w': 30.0},
          wetting_width=0.0), "'wetting_width'"),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'w': 30.0},
          wetting_width=0.03), r"'wetting_width' must satisfy 0.0 < wetting_width <= 0.02"),
    (dict(sigma={('a', 'b'): 1.0}, walls=['w'], contact_angle={'w': 30.0},
          wall_color_model='mirror'), "'wall_color_model' must be one of"),
    (dict(pressure_gradient=(0, 1)), 'pressure_gradient'),
])
def test_scheme_parameters(kw, pattern):
    kw = {'dx': 0.01, **kw}
    with pytest.raises(ParameterError, match=pattern):
        ThetaWCSPHScheme(two_phases(), **kw)


def one_phase():
    return [Phase('a', 1, 0.1, 10)]


@pytest.mark.parametrize('kw, pattern', [
    # a free surface's density: a summed Θ is cut at it (and Shepard's stays put)
    (dict(), "free surface .* needs density='continuity'"),
    (dict(density='mass'), "needs density='continuity'"),
    (dict(density='continuity', free_surface=False, sigma={('a', None): 1.0}),
     r"sigma \(phase, None\), needs free_surface=True"),
    (dict(density='continuity', sigma={(None, 'a'): 1.0}), r"\(phase, None\) for a free"),
    (dict(density='continuity', sigma={('a', None): 1.0}, walls=['w'],
          contact_angle={'w': 30.0}, wall_color_model='extension'),
     "a free surface's wall colour is the 'distance' model"),
])
def test_free_surface_parameters(kw, pattern):
    with pytest.raises(ParameterError, match=pattern):
        ThetaWCSPHScheme(one_phase(), **{'dx': 0.01, **kw})


def test_a_free_surface_with_its_surface_tension_builds():
    s = ThetaWCSPHScheme(one_phase(), dx=0.01, density='continuity', walls=['w'],
                         sigma={('a', None): 1.0}, contact_angle={'w': 30.0})
    eqs = {g.name: [type(e).__name__ for e in g.equations] for g in s.get_equations()}
    assert 'ColorGradientFreeSurface' in eqs['density_normal']
    assert eqs['wall_color'] == ['WallColorSignedDistance']
    assert 'FreeSurfaceDistance' in eqs['forces'] and 'InterfaceDistance' not in eqs['forces']
    assert eqs['walls'] == ['WallExtrapolationAdami', 'WallPressureFreeSurface']
    csf = [e for g in s.get_equations() for e in g.equations
           if type(e).__name__ == 'SurfaceForceCSF'][0]
    assert csf.coeff == 2.0                 # 2σ/ρ0: the particles carry half the band
    # the capillary limit with Brackbill's mean density of liquid and nothing, ρ0/2
    assert s.dt_limits()['capillary'] == pytest.approx(
        0.25 * (0.5 * 0.015 ** 3 / (2 * 3.141592653589793)) ** 0.5)


def test_duplicate_names_and_no_phases():
    with pytest.raises(ParameterError, match='unique'):
        ThetaWCSPHScheme([Phase('a', 1, 1, 1), Phase('a', 2, 1, 1)], dx=0.1)
    # a scheme may be built before its phases (a case gives them once --nx is known),
    # but nothing that needs them is made without them
    empty = ThetaWCSPHScheme([], dx=0.1)
    with pytest.raises(ParameterError, match='no phases yet, so no equations'):
        empty.get_equations()
    with pytest.raises(ParameterError, match='no phases yet, so no time step'):
        empty.get_timestep()
    with pytest.raises(ParameterError, match='phase name'):
        Phase('not a name', 1, 1, 1)


@pytest.mark.parametrize('case, args, pattern', [
    ('static_drop', ['--nx', '2'], "'nx' must satisfy 4"),
    ('static_drop', ['--nx', '100000'], "'nx'"),
    ('static_drop', ['--sigma', '-1'], "'sigma'"),
    ('static_drop', ['--density-ratio', '0.5'], "'density_ratio'"),
    ('static_drop', ['--hdx', '9'], "'hdx'"),
    ('squircle', ['--mu', '0'], "'mu'"),
    ('layered_poiseuille', ['--interface', '1.5'], "'interface'"),
    ('layered_poiseuille', ['--mu2', '-3'], "'mu2'"),
    ('hydrostatic_tank', ['--jitter', '0.5'], "'jitter' must satisfy 0.0 <= jitter <= 0.3"),
    ('hydrostatic_tank', ['--scheme', 'wcsph', '--projection', 'approximate'],
     '--projection approximate takes'),
    ('hydrostatic_tank', ['--scheme', 'wcsph'],
     r'hydrostatic_tank: --density-ratio 10, --viscosity-ratio 100 is outside the range '
     r'measured to meet the case.s goals: .*blew up.* at H/Δx 10 .*\(--outside-measured-range '
     r'runs it anyway\)'),
    ('static_drop', ['--density-ratio', '3'],
     r"--density-ratio 3, --viscosity-ratio 1 is outside the range measured to meet the "
     r"case's goals \(measured at --density-ratio 10, --viscosity-ratio 1\): Laplace error"),
    ('rayleigh_taylor', ['--linear', '--atwood', '0.5'],
     r'ρ_h/ρ_l \(from --atwood\) 3, --viscosity-ratio 1'),
    ('layered_poiseuille', ['--mu2', '0.01'], r'ρ1/ρ2 1, μ1/μ2 100 is outside'),
    ('static_drop', ['--scheme', 'isph', '--walls'], r'periodic box on the CPU \(got --walls\)'),
    ('static_drop', ['--scheme', 'isph', '--opencl'], 'periodic box on the CPU'),
    ('static_drop', ['--scheme', 'isph', '--translate', '1'], '--translate takes --scheme wcsph'),
    ('static_drop', ['--translate', '1', '--walls'], '--translate takes the periodic box'),
    ('static_drop', ['--translate', '-1'], "'translate'"),
    ('cavity', ['--re', '0.5'], "'re'"),
    ('cavity', ['--nx', '5'], "'nx'"),
    ('cavity', ['--ppe-tolerance', '0.5'], "'tolerance'"),
    ('cavity', ['--cfl', '2'], "'cfl'"),
    ('cavity', ['--shift', '-1'], "'shift' must satisfy 0.0 <= shift <= 10.0"),
    ('heated_cavity', ['--shift', '11'], "'shift'"),
    ('cavity', ['--walls', 'ghost', '--scheme', 'wcsph'], 'isph only'),
    ('heated_cavity', ['--ra', '1'], "'ra'"),
    ('heated_cavity', ['--ga', '0.9'], "'ga'"),
    ('heated_cavity', ['--pr', '0'], "'pr'"),
    ('heated_cavity', ['--ga', '0.1', '--correction', 'single'], 'non-Boussinesq'),
    ('heated_cavity', ['--ga', '0.1', '--scheme', 'wcsph'], 'needs --scheme isph'),
    ('rising_bubble', ['--density-ratio', '0.5'], "'density_ratio'"),
    ('rising_bubble', ['--radius', '0.6'], 'radius must be below'),
    ('rising_bubble', ['--centre-y', '1.9'], "'centre_y'"),
    ('rising_bubble', ['--mo', '1e-3'], '--mo needs --eo'),
    ('sessile_drop', ['--theta', '0'], "'theta' must satisfy 0.0 < theta < 180.0"),
    ('sessile_drop', ['--theta', '180'], "'theta'"),
    ('sessile_drop', ['--wetting-width', '0'], "'wetting_width'"),
    ('sessile_drop', ['--wetting-width', '4'], "'wetting_width' must satisfy"),
    ('sessile_drop', ['--eo', '-1'], "'eo'"),
    ('sessile_drop', ['--width', '2'], "'width'"),
    ('sessile_drop', ['--initial-angle', '180'], "'initial_angle' must satisfy"),
    ('sessile_drop', ['--initial-angle', '20', '--width', '4'], 'initial bases'),
    ('sessile_drop', ['--initial-angle', '170', '--height', '1.55'], 'initial heights'),
    ('droplet_in_airflow', ['--eo', '1'], 'no gravity'),
    ('droplet_in_airflow', ['--ca', '0'], "'ca'"),
    ('rising_bubble', ['--eo', '0'], "'eo'"),
    ('rising_bubble', ['--c-ratio', '500'], "'c_ratio'"),
    ('rayleigh_taylor', ['--atwood', '1.5'], "'atwood'"),
    ('rayleigh_taylor', ['--re', '-1'], "'re'"),
    ('rayleigh_taylor', ['--linear', '--amplitude', '0.1'], 'small amplitude'),
    ('rayleigh_taylor', ['--viscosity-ratio', '1000'], "'viscosity_ratio'"),
    ('coalescing_bubbles', ['--separation', '0.5'], "'separation'"),
    ('coalescing_bubbles', ['--separation', '8'], 'leading bubble would reach'),
])
def test_case_options_fail_before_code_generation(case, args, pattern, tmp_path, monkeypatch):
    import pysph.sph.acceleration_eval as ae

    def no_codegen(*a, **k):
        raise AssertionError('code generation reached before the parameter check')
    monkeypatch.setattr(ae.AccelerationEval, '__init__', no_codegen)
    app = load_case(case)()
    with pytest.raises(ParameterError, match=pattern):
        app.setup(args + ['-d', str(tmp_path), '-q'])


def test_history_interval_is_an_option(tmp_path):
    from tests.cases.test_cases_run import configured_case
    from mpsph.checks import ParameterError
    assert configured_case('static_drop', ['--history-every', '3'], tmp_path).history_every == 3
    assert configured_case('static_drop', [], tmp_path).history_every == 10
    with pytest.raises(ParameterError, match="'history_every'"):
        configured_case('static_drop', ['--history-every', '0'], tmp_path)
