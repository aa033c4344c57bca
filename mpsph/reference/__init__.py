"""Reference solutions and data, each formula once (imported by tests and cases)."""
from .analytic import (laplace_pressure_jump, layered_poiseuille_decay_rate,  # noqa: F401
                       layered_poiseuille_velocity,
                       rayleigh_taylor_growth_rate, sessile_cap, sessile_drop_profile,
                       squircle_equilibrium)
from .heated_cavity import DE_VAHL_DAVIS  # noqa: F401
from .rising_bubble import (HYSING_CASE1, HYSING_CASE1_POINTS, bubble_numbers,  # noqa: F401
                            from_eo_mo, hysing_case1_series)
