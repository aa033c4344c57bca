"""The plan of ``mpsph validate``: each case's variants, resolutions and tabulated keys.

``PLAN`` is what ``mpsph validate`` runs (``mpsph/validation.py``), what the regression
record replays a few steps of (``tests/regression``), and where ``mpsph run --list``
finds the measured run time of each case's defaults (``runtimes``).
"""


def bhaga(eo, mo):
    """Options of a Bhaga & Weber (1981) bubble at the lecture's ratios, d = 0.5 in a
    4d × 8d box (gas sound speed 10 × the liquid's), with the harmonic-mean viscous
    term alone: the (∇u)ᵀ·∇μ term's explicit limit would take a 3 × (C) to 28 × (A)
    smaller step at 1000:1 with μ 100:1; without the bulk viscosity and at c0 = 10 √(gH)
    (as measured)."""
    return ['--eo', f'{eo:g}', '--mo', f'{mo:g}', '--density-ratio', '1000',
            '--viscosity-ratio', '100', '--width', '2', '--height', '4', '--centre-y', '0.75',
            '--c-ratio', '10', '--no-viscous-transpose', '--bulk-viscosity', '0',
            '--mach-factor', '10']


# Hysing's variants measured before the bulk viscosity and c0 = 20 √(gH) became the
# case's defaults
UNDAMPED_C10 = ['--mach-factor', '10', '--bulk-viscosity', '0']

# the lecture's ISPH (no particle shifting), measured before shifting became the
# cavities' default
NO_SHIFT = ['--shift', '0']

# the static drop at the lecture's 1000:1 (μ 100:1), gas sound speed √1000 × the liquid's:
# outside the range where its Laplace jump is within 2 % (docs/benchmarks/ratio_sweep.md)
RATIO_1000 = ['--t-end', '0.2', '--density-ratio', '1000', '--viscosity-ratio', '100',
              '--c-ratio', '31.6228', '--outside-measured-range']

# the tank's WCSPH layers above 1:1, outside the range where they stay at rest (the
# case's measured limit): the rows that show where the Θ and ρ-weighted forms fail
WCSPH_TANK = ['--scheme', 'wcsph', '--outside-measured-range']

# case: (list of (label, extra args)), resolutions, keys to tabulate (errors, or
# metrics where a case has no reference: self-convergence across the resolutions)
PLAN = {
    'static_drop': ([('ratio 1', ['--t-end', '0.5']),
                     ('ratio 1000', RATIO_1000),
                     ('ratio 1, curvature smoothing', ['--t-end', '0.5', '--curvature-smoothing']),
                     ('ratio 1000, curvature smoothing', RATIO_1000 + ['--curvature-smoothing'])],
                    [10, 20, 40], ['laplace_dp', 'capillary_number']),
    'squircle': ([('', [])], [10, 20, 40], ['radius', 'S_contour', 'S_sph', 'circularity']),
    'layered_poiseuille': ([('', [])], [10, 20, 40], ['linf', 'l2']),
    'hydrostatic_tank': ([('ratio 1', ['--density-ratio', '1', '--scheme', 'wcsph']),
                          ('ratio 10', WCSPH_TANK),
                          ('ratio 10, theta p, p_b 10', WCSPH_TANK + ['--background-pressure',
                                                                     '10']),
                          ('ratio 10, rho-weighted p, p_b 10',
                           WCSPH_TANK + ['--pressure-form', 'density_weighted',
                                         '--background-pressure', '10']),
                          ('ratio 1000, rho-weighted p, p_b 10',
                           WCSPH_TANK + ['--density-ratio', '1000', '--pressure-form',
                                         'density_weighted', '--background-pressure', '10']),
                          ('ratio 1000, ISPH, periodic, t 20',
                           ['--density-ratio', '1000', '--scheme', 'isph', '--t-end', '20']),
                          ('ratio 100, ISPH, periodic, t 20',
                           ['--density-ratio', '100', '--scheme', 'isph', '--t-end', '20']),
                          ('ratio 10, ISPH, periodic, t 20',
                           ['--scheme', 'isph', '--t-end', '20'])],
                         [10, 20], ['velocity', 'pressure_noise', 'mixing']),
    'cavity': ([('Re 100, ISPH double', []),
                ('Re 100, ISPH double, no shifting', NO_SHIFT),
                ('Re 100, ISPH single', ['--correction', 'single']),
                ('Re 100, ISPH single, no shifting', ['--correction', 'single'] + NO_SHIFT),
                ('Re 100, WCSPH', ['--scheme', 'wcsph']),
                ('Re 100, ISPH double, ghost walls', ['--walls', 'ghost']),
                ('Re 100, ISPH double, ghost walls, no shifting', ['--walls', 'ghost'] + NO_SHIFT),
                ('Re 1000, ISPH double', ['--re', '1000', '--t-end', '30']),
                ('Re 1000, ISPH double, no shifting', ['--re', '1000', '--t-end', '30'] + NO_SHIFT),
                ('Re 100, WCSPH, bulk viscosity 0.1',
                 ['--scheme', 'wcsph', '--bulk-viscosity', '0.1']),
                ('Re 1000, WCSPH', ['--scheme', 'wcsph', '--re', '1000', '--t-end', '30']),
                ('Re 1000, WCSPH, bulk viscosity 0.1',
                 ['--scheme', 'wcsph', '--re', '1000', '--t-end', '30', '--bulk-viscosity',
                  '0.1'])],
               [25, 50, 100], ['rms', 'u_rms', 'v_rms']),
    'heated_cavity': ([('Ra 1e5, Boussinesq', []),
                       ('Ra 1e5, Boussinesq, no shifting', NO_SHIFT),
                       ('Ra 1e5, Boussinesq, WCSPH', ['--scheme', 'wcsph']),
                       ('Ra 1e5, Ga 0.2', ['--ga', '0.2']),
                       ('Ra 1e5, Ga 0.2, no shifting', ['--ga', '0.2'] + NO_SHIFT),
                       ('Ra 1e3, Boussinesq', ['--ra', '1e3']),
                       ('Ra 1e3, Boussinesq, no shifting', ['--ra', '1e3'] + NO_SHIFT),
                       ('Ra 1e6, Boussinesq', ['--ra', '1e6']),
                       ('Ra 1e6, Boussinesq, no shifting', ['--ra', '1e6'] + NO_SHIFT)],
                      [20, 40, 80], ['nu_avg', 'u_max', 'v_max', 'nu_max']),
    'rising_bubble': ([('Hysing 1', []),
                       ('Hysing 1, c0 = 10 √(gH)', ['--mach-factor', '10']),
                       ('Hysing 1, c0 = 10 √(gH), no bulk viscosity', UNDAMPED_C10),
                       ('Hysing 1, continuity, c0 = 10 √(gH), no bulk viscosity',
                        ['--density', 'continuity'] + UNDAMPED_C10),
                       ('Hysing 1, no CSF density scaling, c0 = 10 √(gH), no bulk viscosity',
                        ['--no-csf-density-scaling'] + UNDAMPED_C10),
                       ('Hysing 1, harmonic-mean viscous term only, c0 = 10 √(gH), '
                        'no bulk viscosity', ['--no-viscous-transpose'] + UNDAMPED_C10),
                       ('Hysing 1, harmonic-mean viscous term only, curvature smoothing, '
                        'c0 = 10 √(gH), no bulk viscosity',
                        ['--no-viscous-transpose', '--curvature-smoothing'] + UNDAMPED_C10),
                       ('Bhaga C 1000:1', bhaga(243, 266)),    # = Hua et al. 2008's case
                       ('Bhaga A 1000:1', bhaga(17.7, 711)),
                       ('Bhaga B 1000:1', bhaga(32.2, 8.2e-4)),
                       ('Bhaga D 1000:1', bhaga(115, 4.63e-3))],
                      [20, 40, 80], ['V_c_max', 'V_c_max_filtered', 'c_min', 'y_c_end',
                                     'V_c_rms', 'Re_rise']),
    'rayleigh_taylor': ([('Grenier, Re 420 (width)', []),
                         ('linear, a = 0.005 W', ['--linear'])],
                        [32, 64, 128], ['growth_rate', 'spike_tip_t1', 'spike_tip_t3',
                                        'spike_tip_t5', 'bubble_tip_t5', 'S_t5']),
    'coalescing_bubbles': ([('Eo 16, Mo 2e-4, 1000:1', [])], [20, 40, 60],
                           ['t_merge', 'area_change']),
    # 30° and 150° from the half-disc to t = 40: the last degrees are slow (Cox–Voinov)
    'sessile_drop': ([('theta 30', ['--theta', '30', '--t-end', '40'])] +
                     [(f'theta {t}', ['--theta', str(t)]) for t in (50, 90)] +
                     [('theta 150', ['--theta', '150', '--t-end', '40'])] +
                     # the other way to equilibrium: a cap below θ_D recedes, above spreads
                     [('theta 30, from 20°', ['--theta', '30', '--initial-angle', '20']),
                      ('theta 50, from 30°', ['--theta', '50', '--initial-angle', '30']),
                      ('theta 150, from 170°', ['--theta', '150', '--initial-angle', '170',
                                                '--t-end', '40'])] +
                     # the lecture's Θ pressure form: the gap between the phases
                     [('theta 150, Θ pressure', ['--theta', '150', '--t-end', '40',
                                                 '--pressure-form', 'theta'])] +
                     [(f'theta 50, Eo {eo}', ['--eo', str(eo)]) for eo in (1, 10, 50)] +
                     # the raw curvature instead of the smoothed one
                     [('theta 50, raw curvature', ['--theta', '50',
                                                   '--no-curvature-smoothing'])] +
                     # the liquid alone: the free surface's CSF
                     [(f'theta {t}, no gas', ['--theta', str(t), '--no-gas'] +
                       (['--t-end', '40'] if t in (30, 150) else []))
                      for t in (30, 50, 90, 150)],
                     [10, 20, 40], ['theta_fit_error_deg', 'theta_local_error_deg', 'height',
                                    'base', 'profile']),
    'droplet_in_airflow': ([(f'theta {t}, Ca 1, 1000:1', ['--theta', str(t)])
                            for t in (30, 150)], [8, 12, 16],
                           ['x_c_travel', 'u_c_end', 'theta_advancing_end',
                            'theta_receding_end', 'area_change']),
}
QUICK_NX = {'static_drop': [10, 20], 'squircle': [10, 20], 'layered_poiseuille': [10, 20],
            'hydrostatic_tank': [10, 20], 'cavity': [25, 50], 'heated_cavity': [20, 40],
            'rising_bubble': [20, 40], 'rayleigh_taylor': [32, 64],
            'coalescing_bubbles': [20, 40], 'sessile_drop': [10, 20],
            'droplet_in_airflow': [8, 12]}
# ~1 h or more on one core each (the sessile drop's gravity sweep: ~15 min at nx 20, its
# trend in Eo is measured at nx 10); not in the default plan (run one alone:
# `mpsph validate --cases CASE --variants LABEL --nx NX`)
SKIP = {('static_drop', 'ratio 1000', 40),
        ('static_drop', 'ratio 1000, curvature smoothing', 40),
        ('rising_bubble', 'Hysing 1, harmonic-mean viscous term only, curvature smoothing, '
         'c0 = 10 √(gH), no bulk viscosity', 80),
        ('cavity', 'Re 100, ISPH single', 100), ('cavity', 'Re 100, WCSPH', 100),
        ('cavity', 'Re 100, ISPH single, no shifting', 100),
        ('cavity', 'Re 100, ISPH double, ghost walls', 100),
        ('cavity', 'Re 100, ISPH double, ghost walls, no shifting', 100),
        ('cavity', 'Re 1000, ISPH double', 100),
        ('cavity', 'Re 1000, ISPH double, no shifting', 100),
        ('cavity', 'Re 100, WCSPH, bulk viscosity 0.1', 100), ('cavity', 'Re 1000, WCSPH', 100),
        ('cavity', 'Re 1000, WCSPH, bulk viscosity 0.1', 100),
        ('heated_cavity', 'Ra 1e5, Ga 0.2', 80), ('heated_cavity', 'Ra 1e3, Boussinesq', 80),
        ('heated_cavity', 'Ra 1e5, Ga 0.2, no shifting', 80),
        ('heated_cavity', 'Ra 1e3, Boussinesq, no shifting', 80),
        ('heated_cavity', 'Ra 1e6, Boussinesq, no shifting', 80),
        ('rising_bubble', 'Hysing 1, c0 = 10 √(gH)', 80),
        ('rising_bubble', 'Hysing 1, c0 = 10 √(gH), no bulk viscosity', 80),
        ('rising_bubble', 'Hysing 1, continuity, c0 = 10 √(gH), no bulk viscosity', 80),
        ('rising_bubble', 'Hysing 1, no CSF density scaling, c0 = 10 √(gH), no bulk viscosity',
         80),
        ('rising_bubble',
         'Hysing 1, harmonic-mean viscous term only, c0 = 10 √(gH), no bulk viscosity', 80),
        ('rising_bubble', 'Bhaga C 1000:1', 80), ('rising_bubble', 'Bhaga A 1000:1', 80),
        ('rising_bubble', 'Bhaga B 1000:1', 80), ('rising_bubble', 'Bhaga D 1000:1', 80)} | {
        ('sessile_drop', v, 40) for v in ('theta 30', 'theta 90', 'theta 150',
                                          'theta 30, from 20°', 'theta 50, from 30°',
                                          'theta 150, from 170°', 'theta 150, Θ pressure',
                                          'theta 50, Eo 1', 'theta 50, Eo 10',
                                          'theta 50, Eo 50', 'theta 50, raw curvature',
                                          'theta 30, no gas',
                                          'theta 50, no gas', 'theta 90, no gas',
                                          'theta 150, no gas')} | {
        ('sessile_drop', v, 20) for v in ('theta 50, Eo 1', 'theta 50, Eo 10',
                                          'theta 50, Eo 50')} | {
        ('droplet_in_airflow', f'theta {t}, Ca 1, 1000:1', 16) for t in (30, 150)}
# model choices whose default changed (or which were added) after rows of the case were
# run: a row whose results lack one or hold another value than the case's current
# default was run with a previous model (marked † in the report)
MODEL_PARAMETERS = {'sessile_drop': ('wall_color_model', 'normal_smoothing', 'shift',
                                     'wetting_width_dx'),
                    'droplet_in_airflow': ('wall_color_model',)}


def case_options(case, extra):
    """The parsed options of ``case`` with ``extra`` (no particles, no code)."""
    from mpsph.cases import load_case
    app = load_case(case)()
    app.set_args(list(extra) + ['-q'])
    app._parse_command_line(force=True)
    return vars(app.options)


def runtimes(table):
    """``{case: {'nx', 'wall_time_s', 'steps', 'variant'}}``: the measured run of each
    case's defaults (the variant of the plan whose options parse to the defaults), at
    the default resolution or else the nearest measured one."""
    out = {}
    for case, (variants, _, _) in PLAN.items():
        defaults = case_options(case, [])
        labels = [label for label, extra in variants if case_options(case, extra) == defaults]
        done = [r for r in table if r['case'] == case and r['variant'] in labels
                and 'failed' not in r['result']]
        if not done:
            continue
        best = min(done, key=lambda r: (abs(r['nx'] - defaults['nx']), r['nx']))
        res = best['result']
        out[case] = {'variant': best['variant'], 'nx': best['nx'], 'default_nx': defaults['nx'],
                     'wall_time_s': round(res['wall_time_s'], 1), 'steps': res['steps']}
    return out
