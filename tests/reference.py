"""Reference values from the sources, with their citation.

Seed 000: R. González, J. Homes, J. Solsona, "Estimació de l'error comès en
determinar el lloc des d'on s'ha pres una fotografia", Butlletí de la Societat
Catalana de Matemàtiques (../shared/seeds/000_f17ff3836f038c59.txt).
All printed values are rounded to the digits shown; ``digits`` gives the
rounding unit used for the comparison.
"""

import numpy as np

# ---------------------------------------------------------------- example 1, §6
EXAMPLE1_LANDMARKS = np.array([[-2691.0, -1631.0], [-1514.0, -1605.0], [-754.0, -1834.0],
                               [-2844.0, -2058.0], [-2305.0, -2431.0]])  # sign of y changed, as annex 1
EXAMPLE1_U = np.array([66.0, 216.0, 401.0, 757.0, 1044.0])
EXAMPLE1_SIGMA_U, EXAMPLE1_SIGMA_MAP = 2.0, 3.0
EXAMPLE1 = {
    "r": (1.41773, 1e-5), "s": (1.53308, 1e-5),
    "station": ((-3932.11, -1852.18), 0.01),                      # Mathematica, §6
    "var_x": (2688.792, 1e-3), "var_y": (30.287, 1e-3), "cov_xy": (-101.467, 1e-3),
    "sd_x": (51.85, 0.01), "sd_y": (5.50, 0.01),
    "angle_max_deg": (-2.18, 0.01), "var_max": (2692.659, 1e-3),
    "angle_min_deg": (87.82, 0.01), "var_min": (26.420, 1e-3),
    "trace": (2719.079, 1e-3),
    # the conics, as printed (x², y², xy, x, y, 1); the article prints −1 × ours (same conic)
    "conic_r": [46670.5, 2.41136e6, -197063, -1.44143e8, 8.36409e9, 7.3663e12],
    "conic_s": [113182, 1.98191e6, -371762, -1.58823e8, 7.13671e9, 6.75244e12],
    "true_station_visualmap": (-3889.0, 1859.0),                  # Mirador de l'Alcalde, ±3
}

# ---------------------------------------------------------------- example 2, §7
EXAMPLE2_LANDMARKS = np.array([[-2772.0, -1431.0], [-4206.0, 126.0], [-611.0, -1833.0],
                               [-2126.0, -888.0], [-4108.0, 207.0]])
EXAMPLE2_U = np.array([1658.0, 1611.0, 355.0, 251.0, 205.0])
EXAMPLE2_SIGMA_U, EXAMPLE2_SIGMA_MAP = 4.88, 3.0
EXAMPLE2 = {
    "r": (1.00277, 1e-5), "s": (1.00386, 1e-5),
    "station": ((-4463.48, 398.192), (0.01, 0.001)),
    "var_x": (186.247, 1e-3), "var_y": (115.611, 1e-3), "cov_xy": (-139.767, 1e-3),
    "sd_x": (13.65, 0.01), "sd_y": (10.75, 0.01),
    "angle_max_deg": (-37.91, 0.01), "var_max": (295.089, 1e-3),
    "angle_min_deg": (52.09, 0.01), "var_min": (6.769, 1e-3),
    "trace": (301.858, 1e-3),
    "trace_sigma_u_4": (295.472, 1e-3),                          # variant with σ_u = 4
    # printed with the article's sign; two coefficients are misprinted (see docs/validation.md)
    "conic_r": [1.47413e6, 2.16609e6, 3.71588e6, 1.12554e10, 1.44497e10, 2.13735e13],
    "conic_s": [3.18868e6, 5.03238e6, 8.40305e6, 2.501e10, 3.33782e10, 4.89507e13],
    "conic_misprints": {"conic_r": [0], "conic_s": [1]},
}
