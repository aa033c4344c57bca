"""Longer validation runs at coarse resolution, outside CI (``pytest -m slow``); the
full resolution studies are ``mpsph validate``."""
import pytest

from tests.helpers import run_cli

pytestmark = pytest.mark.slow


def test_heated_cavity_ra1e5_at_40_across(tmp_path):
    """Ra 1e5, Pr 0.71, Boussinesq, 40 × 40, t = 60, the case's Fickian shifting (A = 2).
    Measured: mean Nu 4.480 (de Vahl Davis 4.519: −0.76 %), v_max 66.05 α/L (68.59:
    −3.7 %), u_max 36.10 (34.73: +3.9 %); the hot and cold walls' heat flows agree to
    0.22 %; mean density − ρ0 = −1.2e-4. Without shifting (the lecture's scheme, in
    docs/validation) the particles pair, the summation density sits +2.8 % above ρ0
    and Nu is −8.3 %, u_max −19 %. Coarse: the goals (1 %, 2 %) are for nx 80."""
    res, _ = run_cli('heated_cavity', ['--nx', '40'], tmp_path)
    e = res['errors']
    assert res['parameters']['shift'] == 2.0
    assert e['nu_avg'] < 0.02 and e['v_max'] < 0.06 and e['u_max'] < 0.06, e
    assert res['metrics']['nu_imbalance'] < 0.01
    assert abs(res['metrics']['density_excess']) < 0.005, res['metrics']


def test_heated_cavity_with_wcsph_at_20_across(tmp_path):
    """The same cavity with the Θ WCSPH scheme (c0 = 10 u_ref, 14 400 steps to t = 60),
    20 × 20: measured Nu +5.7 %, u_max −2.0 %, v_max −17 % (ISPH with shifting at this
    resolution: +2.7, +3.6, −12 %). Coarse bounds; the resolution study is in
    docs/validation."""
    res, _ = run_cli('heated_cavity', ['--scheme', 'wcsph', '--nx', '20'], tmp_path)
    e = res['errors']
    assert res['parameters']['scheme'] == 'wcsph' and res['steps'] == 14400
    assert e['nu_avg'] < 0.08 and e['u_max'] < 0.05 and e['v_max'] < 0.25, e
    assert res['metrics']['nu_imbalance'] < 0.01


def test_sessile_drop_angle_at_nx_10_from_a_30_degree_cap(tmp_path):
    """θ_D = 50° reached from a 30° cap of the same area (it recedes, overshoots and
    comes back), R0/Δx = 10, to t = 10. Measured: 49.0° (height +1.0 %)."""
    res, _ = run_cli('sessile_drop', ['--nx', '10', '--t-end', '10', '--initial-angle', '30'],
                     tmp_path)
    m = res['metrics']
    assert abs(m['theta_fit_t'][0] - 30.0) < 2.0, m['theta_fit_t'][0]
    assert abs(m['theta_fit'] - 50.0) < 1.5, m['theta_fit']
    assert res['errors']['height'] < 0.02, res['errors']
