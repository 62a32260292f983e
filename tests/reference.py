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


def qbasic_annex2(u, landmarks, station, ef, ep, dtype=np.float64):
    """The article's QBasic error program (annex 2), transcribed line by line.

    Two misprints of the annex are corrected, as its own §5 formulas require:
    ``k`` uses ``va1*wa1`` (printed ``va1+wa1``) and the variances use ``vx1``,
    ``vx2`` (printed ``v1``, ``v2``, undefined names that QBasic would read as 0).
    ``dtype=np.float32`` imitates QBasic's default SINGLE precision.
    Returns (vxx, vyy, cvxy, z1_deg, vxe, vye).
    """
    f = dtype
    a, b, c, d, e = (f(v) for v in u)
    vf, vp = f(ef) ** 2, f(ep) ** 2
    ab, ac, ad, ae, bc, bd, be, cd, ce = b - a, c - a, d - a, e - a, c - b, d - b, e - b, d - c, e - c
    vrr = (cd / (ac * ad)) ** 2 + (cd / (bc * bd)) ** 2 + (ab / (ac * bc)) ** 2 + (ab / (ad * bd)) ** 2
    vss = (ce / (ac * ae)) ** 2 + (ce / (bc * be)) ** 2 + (ab / (ac * bc)) ** 2 + (ab / (ae * be)) ** 2
    cvrs = cd * ce / (ac ** 2 * ad * ae) + cd * ce / (bc ** 2 * bd * be) + ab ** 2 / (ac * bc) ** 2
    vrr, vss, cvrs = vrr * vf, vss * vf, cvrs * vf
    (a1, a2), (b1, b2), (c1, c2), (d1, d2), (e1, e2) = ((f(p[0]), f(p[1])) for p in landmarks)
    x1, x2 = f(station[0]), f(station[1])
    ac1, ac2, ad1, ad2, ae1, ae2 = c1 - a1, c2 - a2, d1 - a1, d2 - a2, e1 - a1, e2 - a2
    bc1, bc2, bd1, bd2, be1, be2 = c1 - b1, c2 - b2, d1 - b1, d2 - b2, e1 - b1, e2 - b2
    xa1, xa2, xb1, xb2, xc1, xc2 = a1 - x1, a2 - x2, b1 - x1, b2 - x2, c1 - x1, c2 - x2
    xd1, xd2, xe1, xe2 = d1 - x1, d2 - x2, e1 - x1, e2 - x2
    xac, xad, xae = xa1 * xc2 - xc1 * xa2, xa1 * xd2 - xd1 * xa2, xa1 * xe2 - xe1 * xa2
    xbc, xbd, xbe = xb1 * xc2 - xc1 * xb2, xb1 * xd2 - xd1 * xb2, xb1 * xe2 - xe1 * xb2
    va1, va2 = xc1 / xac - xd1 / xad, xc2 / xac - xd2 / xad
    vb1, vb2 = xd1 / xbd - xc1 / xbc, xd2 / xbd - xc2 / xbc
    vc1, vc2 = -xa1 / xac + xb1 / xbc, -xa2 / xac + xb2 / xbc
    vd1, vd2 = -xb1 / xbd + xa1 / xad, -xb2 / xbd + xa2 / xad
    vx1 = -ac1 / xac + ad1 / xad - bd1 / xbd + bc1 / xbc
    vx2 = -ac2 / xac + ad2 / xad - bd2 / xbd + bc2 / xbc
    wa1, wa2 = xc1 / xac - xe1 / xae, xc2 / xac - xe2 / xae
    wb1, wb2 = xe1 / xbe - xc1 / xbc, xe2 / xbe - xc2 / xbc
    wc1, wc2 = -xa1 / xac + xb1 / xbc, -xa2 / xac + xb2 / xbc
    we1, we2 = -xb1 / xbe + xa1 / xae, -xb2 / xbe + xa2 / xae
    wx1 = -ac1 / xac + ae1 / xae - be1 / xbe + bc1 / xbc
    wx2 = -ac2 / xac + ae2 / xae - be2 / xbe + bc2 / xbc
    h = vrr + vp * (va1 ** 2 + va2 ** 2 + vb1 ** 2 + vb2 ** 2 + vc1 ** 2 + vc2 ** 2 + vd1 ** 2 + vd2 ** 2)
    j = vss + vp * (wa1 ** 2 + wa2 ** 2 + wb1 ** 2 + wb2 ** 2 + wc1 ** 2 + wc2 ** 2 + we1 ** 2 + we2 ** 2)
    k = cvrs + vp * (va1 * wa1 + va2 * wa2 + vb1 * wb1 + vb2 * wb2 + vc1 * wc1 + vc2 * wc2)
    det = vx1 * wx2 - vx2 * wx1
    vxx = (h * wx1 ** 2 + j * vx1 ** 2 - 2 * k * vx1 * wx1) / det ** 2
    vyy = (h * wx2 ** 2 + j * vx2 ** 2 - 2 * k * vx2 * wx2) / det ** 2
    cvxy = (h * wx1 * wx2 + j * vx1 * vx2 - k * (vx1 * wx2 + vx2 * wx1)) / det ** 2
    z1 = np.arctan(2 * cvxy / (vxx - vyy)) / 2
    vxe = vxx * np.cos(z1) ** 2 + 2 * cvxy * np.cos(z1) * np.sin(z1) + vyy * np.sin(z1) ** 2
    vye = vxx * np.sin(z1) ** 2 - 2 * cvxy * np.sin(z1) * np.cos(z1) + vyy * np.cos(z1) ** 2
    return tuple(float(v) for v in (vxx, vyy, cvxy, np.degrees(z1), vxe, vye))


# ------------------------------------------------------------------------------------------------
# Seed 001: V. Casella, "Teoria degli errori della presa normale", Università di Pavia, 2013
# (CC BY-SA 3.0), ../shared/seeds/001_567c270ca91a2e6d.txt: the three tables "Precisioni teoriche".
# Columns: map scale, photo scale, flying height [m], σx, σy, σz [m] (two decimals, as printed).
STEREO_TABLES = {
    "Esempio 1": {"focal_mm": 150.0, "overlap": 0.6, "rows": [
        (1000, 5000, 750, 0.12, 0.09, 0.12), (2000, 8000, 1200, 0.19, 0.15, 0.18),
        (5000, 13000, 1950, 0.31, 0.24, 0.30), (10000, 18000, 2700, 0.42, 0.33, 0.42),
        (25000, 30000, 4500, 0.71, 0.55, 0.69), (50000, 40000, 6000, 0.94, 0.73, 0.92)]},
    "Esempio 2": {"focal_mm": 300.0, "overlap": 0.6, "rows": [
        (1000, 5000, 1500, 0.12, 0.09, 0.23), (2000, 8000, 2400, 0.19, 0.15, 0.37),
        (5000, 13000, 3900, 0.31, 0.24, 0.60), (10000, 18000, 5400, 0.42, 0.33, 0.83),
        (25000, 30000, 9000, 0.71, 0.55, 1.38), (50000, 40000, 12000, 0.94, 0.73, 1.84)]},
    "Esempio 3": {"focal_mm": 150.0, "overlap": 0.8, "rows": [
        (1000, 5000, 750, 0.19, 0.16, 0.23), (2000, 8000, 1200, 0.31, 0.26, 0.37),
        (5000, 13000, 1950, 0.50, 0.42, 0.60), (10000, 18000, 2700, 0.69, 0.58, 0.83),
        (25000, 30000, 4500, 1.15, 0.97, 1.38), (50000, 40000, 6000, 1.54, 1.29, 1.84)]},
}
STEREO_FRAME_MM, STEREO_SIGMA_MM = 230.0, 0.01   # the frame of a 23 cm camera, σ = 0.01 mm (both examples)


# ------------------------------------------------------------------------------------------------
# Survey textbook examples, through GNU Gama.  The input data of each example were transcribed from
# the book by F. Krumm, "Geodetic Network Adjustment Examples", Geodätisches Institut, Universität
# Stuttgart, rev. 3.5 (2020), and put into GNU Gama's test suite together with gama-local 2.18.5's
# adjustment of each (repository faludiz/gama-deformation, folder tests/gama-local/input/krumm/2D/,
# files <name>.gkf = input, <name>.xml = printed result).  We could not read the books' own result
# pages; the printed numbers compared are Gama's, which adjusts the books' data independently of us.
#
# Gama's conventions in these files (attributes axes-xy="en" angles="left-handed"): x east, y north,
# angles and directions clockwise, in gon; standard deviations of angles in cc (1e-4 gon), of
# lengths and coordinates in mm; σ0 printed a priori ("apriori") and a posteriori ("aposteriori", in
# the unit of the a-priori one), and the covariance printed is the a-posteriori one
# (<used>aposteriori</used>): σ̂0² Q_xx in mm².  Its x–y covariances have the opposite sign of the
# east–north ones (see docs/validation.md); GAMA_XY_SIGN converts.  Printed as strings, so that a
# test can take half a unit of the last printed digit as its tolerance.
# "approximate": the coordinates at which Gama linearised for the last time (its adjusted values
# are one Gauss-Newton step from there: Gama stops iterating when the step is below tol-abs = 1 m).
GAMA_XY_SIGN = -1.0
GAMA = {
    "ghilani_15_5": {   # Ghilani (2010), Ex. 15.5, p. 277: resection, angles ±5", ±6", ±6"
        "file": "examples/resection_ghilani_15_5.toml", "gkf": "Ghilani15_5_Angle_fix",
        "angles_dms": [(30, 29, 33), (38, 30, 31), (10, 29, 57)], "angles_gon": [
            "33.8805555555556", "42.7873456790123", "11.6657407407407"],
        "points": ["U"], "approximate": {"U": ("999.998893", "1000.025296")},
        "adjusted": {"U": ("999.9989005996715150", "1000.0253003033402592")},
        "sigma0_apriori": "1.0000000e+00", "sigma0_aposteriori": "6.0299770e-01", "dof": 1,
        "cov_mm2": ["4.2293878e+02", "7.2739474e+02", "1.8214591e+03"],   # upper triangle by rows
        # Gama's file rounds the book's 5", 6", 6" to 6 decimals of cc: 15.432099, 18.518519 (2.6e-8 off)
        "sigma_gama": [15.432099e-4, 18.518519e-4, 18.518519e-4],          # gon
    },
    "ghilani_15_4": {   # Ghilani (2010), Ex. 15.4, p. 271: intersection, four equally weighted angles
        "file": "examples/intersection_ghilani_15_4.toml", "gkf": "Ghilani15_4_Angle_fix",
        "angles_dms": [(50, 6, 50), (101, 30, 47), (98, 41, 17), (59, 17, 1)], "angles_gon": [
            "55.6820987654321", "112.792283950617", "109.653395061728", "65.8706790123457"],
        "points": ["U"], "approximate": {"U": ("6860.725965", "3727.475054")},
        "adjusted": {"U": ("6860.7260313087363102", "3727.4750605990343502")},
        "sigma0_apriori": "1.0000000e+01", "sigma0_aposteriori": "2.6773258e+01", "dof": 2,
        "cov_mm2": ["1.4301188e+05", "-4.9786066e+04", "3.1717404e+04"],
    },
    "ghilani_14_5": {   # Ghilani (2010), Ex. 14.5, p. 251: trilateration, five equally weighted distances
        "file": "examples/trilateration_ghilani_14_5.toml", "gkf": "Ghilani14_5_Distance_fix",
        "points": ["Campus", "Wisconsin"],
        "approximate": {"Campus": ("2416892.695519", "387603.255127"),
                        "Wisconsin": ("2415776.904381", "391043.294493")},
        "adjusted": {"Campus": ("2416892.6955155823379755", "387603.2551281698397361"),
                     "Wisconsin": ("2415776.9043780658394098", "391043.2944927674834616")},
        "sigma0_apriori": "1.0000000e+01", "sigma0_aposteriori": "1.3590536e+02", "dof": 1,
        "cov_mm2": ["1.0770936e+04", "-8.5051827e+03", "-1.8428108e+03", "-3.5824116e+03",
                    "7.3194399e+04", "2.5899928e+04", "5.0349283e+04",
                    "2.2137984e+04", "2.1430111e+04", "4.8667980e+04"],
    },
    "grossmann_170": {  # Grossmann (1969), Grundzüge der Ausgleichungsrechnung, 3rd ed., p. 170: directions
        "file": "examples/directions_grossmann.toml", "gkf": "Grossmann_Direction_fix",
        "points": ["P"], "approximate": {"P": ("8401.880000", "76607.850000")},
        "adjusted": {"P": ("8401.8637464754829125", "76607.8592534153576707")},
        "sigma0_apriori": "2.5000000e+01", "sigma0_aposteriori": "3.8473146e+01", "dof": 8,
        # the first two rows/columns of Gama's 6 × 6 matrix (P's x, y; the others are orientations)
        "cov_mm2": ["4.1242900e+03", "1.2929208e+03", "6.9646461e+03"],
        # adjusted orientation of each set [gon] (Gama's <orientation-shifts>, 6 decimals); Gama counts
        # them in its own axes: ours (clockwise from north, r = t − o) is 100 gon − Gama's, mod 400
        "orientations_gon": {"A": "319.959736", "C": "32.895024", "D": "98.176235", "P": "67.901072"},
    },
}

# Höpke W (1980), "Fehlerlehre und Ausgleichungsrechnung", de Gruyter, Ex. 35.5, pp. 120–123: the free
# trilateration network "Sattenhausen" (27 distances, 8 points, none held), through GNU Gama
# (tests/gama-local/input/krumm/2D/Hoepke_Distance_free.gkf/.xml, same repository and conventions as GAMA):
# all points constrained (adj="XY"), i.e. the inner-constraint datum over all points, σ = 1 mm each
# (the distances are in m, Gama's σ and covariances in mm / mm²).  Gama iterated here: its printed
# approximate coordinates equal the adjusted ones to 1e-7 m.  The covariance (a posteriori, 16 × 16,
# upper triangle by rows) is in the order of HOEPKE["points"].
HOEPKE = {
    "points": ["20", "75", "86", "87", "1006", "1011", "1059", "1087"],
    "approximate": {"20": ("3579041.404217", "5707194.403921"), "75": ("3575403.285332", "5707682.656477"),
                    "86": ("3575322.020264", "5708700.955380"), "87": ("3576581.785705", "5709938.099514"),
                    "1006": ("3578284.291981", "5708758.627489"), "1011": ("3577052.328740", "5708103.206962"),
                    "1059": ("3576852.960629", "5706633.576379"), "1087": ("3576213.669131", "5709199.931878")},
    "adjusted": {"20": ("3579041.4042169158346951", "5707194.4039207706227899"),
                 "75": ("3575403.2853325768373907", "5707682.6564771067351103"),
                 "86": ("3575322.0202641189098358", "5708700.9553800486028194"),
                 "87": ("3576581.7857039598748088", "5709938.0995138185098767"),
                 "1006": ("3578284.2919811313040555", "5708758.6274882610887289"),
                 "1011": ("3577052.3287402852438390", "5708103.2069619502872229"),
                 "1059": ("3576852.9606297723948956", "5706633.5763802826404572"),
                 "1087": ("3576213.6691312384791672", "5709199.9318777592852712")},
    "distances": [("86", "1006", 2962.832), ("86", "87", 1765.657), ("86", "1087", 1021.768), ("86", "75", 1021.536),
                  ("86", "1011", 1830.646), ("86", "20", 4012.921), ("86", "1059", 2572.516), ("1087", "87", 824.863),
                  ("1087", "20", 3466.722), ("1087", "1059", 2644.789), ("1087", "75", 1720.130),
                  ("1087", "1006", 2117.134), ("1087", "1011", 1380.633), ("1006", "75", 3075.373),
                  ("1006", "20", 1737.824), ("1006", "1059", 2562.134), ("1006", "1011", 1395.459),
                  ("1006", "87", 2071.154), ("1011", "87", 1894.263), ("1011", "75", 1701.824),
                  ("1011", "1059", 1483.088), ("1011", "20", 2186.853), ("1059", "20", 2259.167),
                  ("1059", "75", 1789.449), ("1059", "87", 3315.630), ("20", "87", 3684.782), ("20", "75", 3670.735)],
    "sigma_mm": 1.0, "dof": 14, "defect": 3,
    "sigma0_apriori": "1.0000000e+00", "sigma0_aposteriori": "4.9543928e+00",
    "cov_mm2": """
4.3739012e+00 -2.0388247e+00 -1.0277347e+00 -1.0226552e+00 -2.6122544e-01 -9.5014272e-01 3.8360306e-01
4.0409209e-01 -9.1444015e-01 1.8325330e+00 -9.9579190e-01 1.3175723e+00 -1.6067191e+00 3.4590453e-01
4.8407072e-02 1.1152065e-01 7.0193859e+00 1.3651759e+00 7.7583764e-01 -2.8979085e-01 1.3213250e+00
-2.3614105e+00 -6.3584988e-01 4.7368111e-01 -3.3496061e+00 1.4808025e+00 -2.9516985e+00 2.2658555e+00
-1.8266537e+00 -8.9548896e-01 -3.5274037e-01 5.3608210e+00 -1.7033654e-01 -1.0729482e+00 -1.1853973e-01
-1.2441652e+00 7.0589936e-02 -1.1206095e-01 -1.0701125e-01 6.6662518e-02 -7.1720125e-01 -1.1701075e+00
2.6506859e-01 -8.0046701e-01 -5.8774568e-01 7.0083602e+00 3.7133729e-01 -1.1445964e+00 2.2676773e+00
-2.2804047e+00 -9.3948930e-02 1.6512332e-03 -6.6995831e-01 -1.8415088e+00 -4.1723624e-01 -1.2507443e+00
-2.6487942e-01 -1.2685948e+00 4.4628466e+00 4.9848725e-02 -1.1628024e+00 -3.9169714e-01 -4.9836850e-01
-3.5904314e-01 -3.4986713e-01 4.0641522e-01 -6.9862827e-01 3.8854144e-01 -4.1900660e-01 -1.7561153e-01
5.7493371e+00 6.9959309e-01 -1.1203715e+00 4.8936156e-01 -3.2491471e-01 5.2405155e-01 -1.8011991e+00
-7.1842335e-01 -8.9427804e-01 2.4250874e-02 -1.7853024e+00 7.8021191e+00 -6.3725038e-01 -1.4881277e+00
-2.3346165e-01 -2.0133798e+00 3.8690347e-01 3.1459388e-01 2.6682919e-02 -2.5918409e+00 -1.4873424e-01
5.1249812e+00 5.0061022e-01 -8.8404068e-01 4.4439759e-01 1.1824958e-01 -3.0693549e-01 -1.4256830e-01
-8.3806830e-02 -1.7999572e-01 4.1109715e+00 -4.4685214e-01 3.2217392e-03 -8.2573061e-01 -5.4235626e-01
-4.2869235e-01 -5.5883962e-01 3.3157114e-01 7.1723019e+00 -8.7965221e-01 -1.1113129e+00 6.8404877e-01
-4.8596503e-01 -4.9056140e-01 -1.0181136e+00 5.7607475e+00 -1.2888621e+00 -1.6916312e+00 -2.0408954e-01
-7.7996171e-01 5.9331051e-01 7.4662982e+00 -2.6659617e-01 3.9649379e-01 9.8749913e-01 -2.7532220e-01
6.0879679e+00 -8.0558460e-01 -6.9311949e-01 -4.3512841e-01 4.4896359e+00 4.1216902e-01 -2.8592028e-01
5.7948283e+00 3.1081758e-01 5.1659894e+00""".split(),
}

# ---------------------------------------------------------------- space resections of aerial photos
# the project's shared reference, resections.json (its README): image x right, y up, positive photo, in mm; object
# coordinates right-handed, Z up, in m.  Columns of the points: x, y, X, Y, Z.
#
# E. M. Mikhail, J. S. Bethel, J. C. McGlone, Introduction to Modern Photogrammetry, Wiley 2001, sample data
# as in github jeffwalton/photogrammetry-resection (resect.inp, cam.inp; single_photo_resection.ipynb, the
# stored output of scipy's leastsq).  M = M_κ M_φ M_ω object → camera: our omega-phi-kappa.
WALTON = {
    "focal_mm": 152.222,
    "points": {"ph12": [56.515, -78.969, 913928.64, 575198.44, 189.64],
               "t19": [1.242, 1.134, 914270.77, 575432.35, 191.26],
               "ph11": [95.576, 97.171, 914684.64, 575022.09, 186.72],
               "ph21": [-70.988, 92.733, 914662.47, 575738.30, 191.94],
               "s311": [0.651, -30.068, 914137.97, 575435.45, 190.69]},
    "start": ([914250.0, 575400.0, 800.0], [0.0, 0.0, -1.57]),                 # cam.inp: XYZ [m], ω φ κ [rad]
    "centre": [914260.4218627542, 575441.8355519563, 839.1304372341308],       # printed (scipy leastsq)
    "omega_phi_kappa_rad": [-0.006507481143624354, -0.008521803654879007, -1.5753221236896509],
    "ssr_mm2": 0.000751104878973308,
    # the notebook's BFGS run differs from its leastsq by up to 2e-4 m: the printed digits beyond that are the
    # optimiser's stopping point, not the least-squares minimum
    "centre_digits": 1e-3, "angle_digits": 1e-7,
}

# Space resection example of the Wuhan University photogrammetry textbook (f = 153.24 mm, scale 1:40 000,
# x0 = y0 = 0), widely quoted.  Its rotation: R = R_φ(Y) R_ω(X) R_κ(Z) camera → object, R_φ =
# [[cos, 0, −sin], [0, 1, 0], [sin, 0, cos]], R_ω, R_κ counter-clockwise about X and Z (φ-ω-κ, Y primary).
# The textbook's approximate values: Xs, Ys the mean of the points, Zs = m f + mean Z, angles 0.
WUHAN = {
    "focal_mm": 153.24, "scale": 40000,
    "points": {"1": [-86.15, -68.99, 36589.41, 25273.32, 2195.17],
               "2": [-53.40, 82.21, 37631.08, 31324.51, 728.69],
               "3": [-14.78, -76.63, 39100.97, 24934.98, 2386.50],
               "4": [10.46, 64.43, 40426.54, 30319.81, 757.31]},
    "centre": [39795.45, 27476.46, 7572.69],                                   # printed, to 0.01 m
    "phi_omega_kappa_rad": [-0.003987, 0.002114, -0.067578],                   # printed, to 1e-6 rad
    "centre_digits": 0.01, "angle_digits": 1e-6,
}
