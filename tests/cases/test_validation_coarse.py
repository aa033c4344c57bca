"""Short coarse validation runs with stated tolerances; full runs: `mpsph validate`."""
import pytest

from tests.helpers import run_cli

pytestmark = pytest.mark.coarse


def test_static_drop_laplace_jump_within_1_percent_at_R_over_dx_10(tmp_path):
    """Measured: the Laplace jump 0.30 % off at t = 0.5, Ca = 6.5e-3."""
    res, _ = run_cli('static_drop', ['--nx', '10', '--t-end', '0.5'], tmp_path)
    assert res['errors']['laplace_dp'] < 0.009, res['errors']


def test_layered_poiseuille_within_3_percent_at_20_across(tmp_path):
    """Measured: L∞ 1.5 % of the peak velocity (L2 0.95 %), to the start-up decayed to 1e-3."""
    res, _ = run_cli('layered_poiseuille', ['--nx', '20'], tmp_path)
    assert res['errors']['linf'] < 0.03, res['errors']


def test_squircle_radius_within_2_5_percent(tmp_path):
    """Measured at nx 16: radius 0.89 %, contour length 0.90 % off the circle's."""
    res, _ = run_cli('squircle', ['--nx', '16'], tmp_path)
    assert res['errors']['radius'] < 0.025, res['errors']
    assert res['errors']['S_contour'] < 0.025, res['errors']


def test_hydrostatic_tank_at_rest_and_where_the_theta_pressure_form_fails(tmp_path):
    """Measured (nx = 10, t = 2): ratio 1 stays at rest (max|u| 4.9e-4 sqrt(gH), pressure
    noise 0.61 %); at ratio 10 the density-weighted pressure with background pressure
    10 ρ1gH stays at rest (2.4e-3, noise 0.65 %) while the lecture's Θ form leaves it
    (0.017 sqrt(gH) at t = 0.5, 2.0 at t = 2): the failure this test pins down. (At
    nx = 20 both forms reach ~0.19 sqrt(gH) by t = 2: docs/validation.)"""
    wcsph = ['--nx', '10', '--scheme', 'wcsph']
    rest, _ = run_cli('hydrostatic_tank', wcsph + ['--density-ratio', '1'], tmp_path / 'r1')
    assert rest['errors']['velocity'] < 1.5e-3 and rest['errors']['pressure_noise'] < 0.015
    # above 1:1 the WCSPH layers are outside the case's measured range (refused without)
    wcsph.append('--outside-measured-range')
    dw, _ = run_cli('hydrostatic_tank', wcsph + ['--pressure-form', 'density_weighted',
                                                 '--background-pressure', '10'], tmp_path / 'dw')
    assert dw['errors']['velocity'] < 6e-3 and dw['errors']['pressure_noise'] < 0.015
    assert dw['errors']['mixing'] == 0.0
    theta, _ = run_cli('hydrostatic_tank', wcsph + ['--background-pressure', '10'],
                       tmp_path / 'th')
    assert theta['parameters']['pressure'] == 'theta'
    assert theta['errors']['velocity'] > 0.5, theta['errors']


def test_cavity_re100_within_2_percent_and_where_the_lecture_scheme_falls_short(tmp_path):
    """Re 100, 20 × 20, ISPH, double density correction, t = 10. Measured: with the
    case's Fickian shifting (A = 2) the centreline RMS error against Ghia et al. is
    1.27 % of U and the density r.m.s. stays below 1.3 %; without it (the lecture's
    scheme) 4.1 %. With the divergence-free projection alone the density drifts (r.m.s.
    4 % at t = 0.6, 16 % at 1.2, 20 % at 1.9) and the run blows up at t = 2.6: the
    lecture's reason for the second correction (shifting does not replace it: the
    single correction with shifting blows up at t = 1.9)."""
    import json
    import subprocess
    import sys
    res, hist = run_cli('cavity', ['--nx', '20'], tmp_path / 'double')
    assert res['parameters']['shift'] == 2.0
    assert res['errors']['rms'] < 0.02, res['errors']
    assert max(h['rho_rms'] for h in hist['history']) < 0.02
    lecture, _ = run_cli('cavity', ['--nx', '20', '--shift', '0'], tmp_path / 'lecture')
    assert lecture['errors']['rms'] > 2 * res['errors']['rms'], lecture['errors']
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'cavity', '--nx', '20', '--correction',
           'single', '--shift', '0', '--t-end', '10', '-d', str(tmp_path / 'single'), '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 3 and 'blew up' in proc.stderr, proc.stderr[-1500:]
    with open(tmp_path / 'single' / 'history.json') as f:
        single = json.load(f)['history']
    assert single[-1]['rho_rms'] > 0.15, single[-1]


def test_heated_cavity_ra1e5_at_20_across(tmp_path):
    """Ra 1e5, Pr 0.71, Boussinesq, 20 × 20, t = 60, ISPH with the case's Fickian
    shifting (A = 2). Measured: Nu +2.7 %, u_max 3.6 %, v_max 11.6 %, Nu_max 2.9 %; the
    hot and cold walls' heat flows agree to 0.48 %; mean density − ρ0 = −9.9e-4.
    Coarse: the goals (1 %, 2 %) are for nx 80 (docs/validation)."""
    res, _ = run_cli('heated_cavity', ['--nx', '20'], tmp_path)
    e = res['errors']
    assert res['parameters']['shift'] == 2.0
    assert e['nu_avg'] < 0.06 and e['u_max'] < 0.08 and e['v_max'] < 0.25, e
    assert res['metrics']['nu_imbalance'] < 0.012
    assert abs(res['metrics']['density_excess']) < 0.003, res['metrics']


def test_sessile_drop_angle_at_nx_10_and_its_symmetry(tmp_path):
    """θ_D = 50°, no gravity, R0/Δx = 10, free-slip substrate, to t = 10, from the
    half-disc (90°: the drop spreads), with the case's defaults (density-weighted
    pressure, the wall colour from the distance to the interface continued at θ_D,
    smoothed curvature and normals, the particle shift, the axis between two lattice
    columns, the normal turned over δ = 1.75 Δx). Measured: 50.23° (height +0.53 %); the
    symmetry to round-off (centroid drift 1.2e-14, angle difference 7.6e-13). From a 30° cap:
    ``test_validation_slow``."""
    res, _ = run_cli('sessile_drop', ['--nx', '10', '--t-end', '10'], tmp_path)
    m = res['metrics']
    assert res['parameters']['curvature_smoothing'] and res['parameters']['normal_smoothing']
    assert res['parameters']['pressure'] == 'density_weighted'
    assert res['parameters']['shift'] == 2.0
    assert res['parameters']['wetting_width_dx'] == 1.75
    assert abs(m['theta_fit'] - 50.0) < 0.7, m['theta_fit']
    assert res['errors']['height'] < 0.015, res['errors']
    # a symmetric start stays symmetric (round-off: bounded at 10 × the measured)
    assert m['centroid_drift'] < 1e-12 and m['angle_asymmetry'] < 1e-11, m


def test_rising_bubble_first_rise_velocity_peak_within_3_percent_at_nx_20(tmp_path):
    """Hysing et al. (2009) case 1 at 5 particles per radius, to t = 1.5 (the peak is at
    t = 0.92), at c0 = 10 √(gH): at this resolution the default 20 √(gH) lets the lowest
    acoustic mode grow between t = 1 and 1.5 (V_c,max +9.0 %; the default is for nx >= 40,
    where it meets Hysing's goals). Measured (full stress, bulk viscosity 1, the case's
    defaults): V_c,max = 0.2417 (+0.02 %); averaged over the lowest acoustic period
    2H/c0, against the reference averaged alike, −2.2 %; full run to t = 3: y_c(3) −0.92 %. Without the
    bulk viscosity the raw peak is a crest of the acoustic ringing (+1.5 %, averaged
    −2.1 %); with the harmonic-mean term alone +4.2 % (averaged +0.8 %). The averaged
    peak is bounded at 3 %: at this resolution it is 2.1–2.2 % low with every bulk
    viscosity tried (0 to 3), so it is the flow, not the ringing."""
    res, _ = run_cli('rising_bubble', ['--nx', '20', '--t-end', '1.5', '--mach-factor', '10'],
                     tmp_path)
    assert res['parameters']['viscous_transpose']
    assert res['parameters']['bulk_viscosity'] == 1.0
    # the raw peak is measured 0.016 % off, by chance near zero: bounded at the ringing's
    # ±1 % of V_c instead of 3 × that
    assert res['errors']['V_c_max'] < 0.01, res['errors']
    assert res['errors']['V_c_max_filtered'] < 0.03, res['errors']
    assert 0.75 < res['metrics']['t_V_c_max_filtered'] < 1.15
    assert abs(res['metrics']['area_change']) < 0.03


def test_rayleigh_taylor_linear_growth_within_20_percent_at_nx_32(tmp_path):
    """Growth rate against the exact viscous theory (n = 1.1446). Measured: −16 % at
    nx 32, −3.3 % at 64, −3.5 % at 128 (the smoothed density jump at coarse resolution)."""
    res, _ = run_cli('rayleigh_taylor', ['--linear', '--nx', '32'], tmp_path)
    assert res['errors']['growth_rate'] < 0.20, res['errors']
    assert res['metrics']['growth_rate'] < res['reference']['growth_rate']
    # the displaced-particle start is an exact sine of amplitude 0.005 W
    assert res['metrics']['amplitude'][0] == pytest.approx(0.005, rel=0.01)


def no_gas_drop(theta, out):
    res, _ = run_cli('sessile_drop', ['--nx', '10', '--theta', str(theta), '--no-gas'], out)
    p = res['parameters']
    assert not p['gas'] and p['density'] == 'continuity' and p['shift'] == 2.0
    return res


def test_sessile_drop_without_gas_holds_90_degrees_and_reports_a_split_drop(tmp_path):
    """The gas-free drop (``--no-gas``: the free surface's CSF with its surface detection,
    the continuity density, the shift off in the wetting band, the wall's pressure term
    lifting the liquid only where its colour is, no κ where the band's tangential moment
    is below 0.1), R0/Δx = 10, 90°, to t = 20. Measured: 92.0° (spread 0.8°; height
    +0.53 %, base −2.3 %) in 5 340 steps of 158 particles; the angle goal (2°) is met at
    R0/Δx = 20 (90.6°, docs/validation), at 10 it is 2.02° off. Asserted: within 2.5° and
    the height goal (2 %) at R0/Δx = 10, at rest, symmetric, and that a drop split in two
    is reported as broken up."""
    import glob
    import json
    import h5py
    import numpy as np
    from mpsph.case import ResultError
    from mpsph.cases import load_case
    out = tmp_path / 'g90'
    res = no_gas_drop(90, out)
    m = res['metrics']
    assert res['particles'] == {'liquid': 158, 'substrate': 300}
    assert abs(m['theta_fit'] - 90.0) < 2.5, m['theta_fit']
    assert res['errors']['height'] < 0.012, res['errors']
    assert m['umax_end'] < 0.05 and m['angle_asymmetry'] < 1e-3
    assert m['pieces'] == 1 and m['largest_piece_share'] == 1.0
    # a drop split in two (its right half moved 10 Δx away in the last output) is
    # reported as broken up, not measured as a cap
    last = sorted(glob.glob(str(out / '*.hdf5')))[-1]
    with h5py.File(last, 'r+') as f:
        x = f['particles/liquid/arrays/x']
        xs = x[...]
        xs[xs > np.median(xs)] += 1.0
        x[...] = xs
    with pytest.raises(ResultError,
                       match=r'broke up by t = 20: 2 pieces, the largest \d+\.\d %'):
        load_case('sessile_drop')().post_process(glob.glob(str(out / '*.info'))[0])
    with open(out / 'results.json') as f:
        assert 'broke up' in json.load(f)['metrics']['failure']


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the gas-free 50° drop stops at 52.8° (height +2.2 %): the dummy '
                          "wall's pressure beyond the contact line lifts its feet")
def test_sessile_drop_without_gas_reaches_50_degrees(tmp_path):
    """Measured at R0/Δx = 10, t = 20: 52.8° (spread 0.3°; height +2.2 %, base −3.6 %)."""
    res = no_gas_drop(50, tmp_path)
    assert abs(res['metrics']['theta_fit'] - 50.0) < 2.0, res['metrics']['theta_fit']
    assert res['errors']['height'] < 0.02, res['errors']


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the gas-free 150° drop jumps off the wall at t = 1.5: while its '
                          'contact line recedes the dummy wall pushes (2σ sin θ) and cannot '
                          'pull')
def test_sessile_drop_without_gas_holds_150_degrees(tmp_path):
    """Measured at R0/Δx = 10: the run stops with the blow-up message at t = 1.5."""
    res = no_gas_drop(150, tmp_path)
    assert abs(res['metrics']['theta_fit'] - 150.0) < 2.0, res['metrics']['theta_fit']
    assert res['errors']['height'] < 0.02, res['errors']
