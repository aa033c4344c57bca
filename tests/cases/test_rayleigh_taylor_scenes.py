"""The Rayleigh–Taylor scene's options set up the standard variants: the box's aspect
ratio, periodic sides and the perturbation's shape (no code generation: the particles
as the case makes them)."""
import numpy as np
import pytest

from tests.cases.test_cases_run import configured_case


def arrays(tmp_path, args, nx=32):
    app = configured_case('rayleigh_taylor', args + ['--nx', str(nx)], tmp_path)
    return app, {pa.name: pa for pa in app.create_particles()}


def test_he_chen_zhang_scene_periodic_4w_box_cosine(tmp_path):
    """Tryggvason 1988 / He, Chen & Zhang 1999: a 4W-high periodic box, the interface
    y = 2W + 0.1W cos(2πx/W), heavy above."""
    app, pa = arrays(tmp_path, ['--aspect', '4', '--sides', 'periodic', '--perturbation',
                                'cosine', '--amplitude', '0.1', '--atwood', '0.5'])
    assert app.periodic_box() == dict(xmin=0, xmax=1.0, periodic_in_x=True)
    heavy, light, wall = pa['heavy'], pa['light'], pa['wall']
    fluid_y = np.r_[heavy.y, light.y]
    assert fluid_y.min() > 0 and fluid_y.max() < 4.0 and fluid_y.max() > 3.9
    assert wall.x.min() > 0 and wall.x.max() < 1.0          # no side walls
    assert np.all(heavy.y > 2 + 0.1 * np.cos(2 * np.pi * heavy.x))
    assert np.all(light.y < 2 + 0.1 * np.cos(2 * np.pi * light.x))
    assert heavy.rho.min() == pytest.approx(3.0, rel=0.02)  # (1 + A)/(1 − A) at A = 0.5
    assert app.case_parameters()['height'] == 4.0


def test_default_scene_has_no_slip_sides_and_a_sine(tmp_path):
    app, pa = arrays(tmp_path, [])
    assert app.periodic_box() is None and app.H == 2.0
    assert pa['wall'].x.min() < 0 and pa['wall'].x.max() > 1.0
    h = pa['heavy']
    assert np.all(h.y > 1 - 0.15 * np.sin(2 * np.pi * h.x))


@pytest.mark.parametrize('shape', ['sine', 'cosine'])
def test_linear_start_is_the_mode_of_its_shape(tmp_path, shape):
    """The displaced particles make the interface y0 + a f(kx): the mode amplitude of
    the particle masses is a, and the other shape's is zero."""
    from mpsph.cases.rayleigh_taylor import mode_amplitude
    app, pa = arrays(tmp_path, ['--linear', '--perturbation', shape, '--amplitude', '0.02'],
                     nx=64)
    fl = [pa['heavy'], pa['light']]
    drho = app.rho_h - app.rho_l
    other = 'sine' if shape == 'cosine' else 'cosine'
    assert mode_amplitude(fl, app.k, app.W, drho, shape) == pytest.approx(0.02, rel=0.03)
    assert abs(mode_amplitude(fl, app.k, app.W, drho, other)) < 1e-3 * 0.02


@pytest.mark.parametrize('args, words', [
    (['--linear', '--sides', 'no_slip'], 'periodic box'),
    (['--aspect', '0.5'], "'aspect'"),
    (['--aspect', '1', '--amplitude', '0.3'], 'leaves no fluid layer'),
    (['--perturbation', 'square'], 'perturbation'),
])
def test_scene_options_out_of_range_refused(tmp_path, args, words):
    from mpsph.checks import ParameterError
    with pytest.raises(ParameterError, match=words):
        configured_case('rayleigh_taylor', args, tmp_path)
