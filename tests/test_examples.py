"""The article's two examples through the public API, against the printed numbers.

The article evaluated its covariance at the station as printed (rounded to 0.01 m, or
0.001 m); we evaluate it at the exact station.  The allowed difference for each figure is
therefore derived, not tuned: half a unit of the printed digit, plus the change from the
exact to the printed station, plus the largest change over the station's rounding box
(the article may have typed any value that rounds to what it printed).
"""

import numpy as np
import pytest

import adjust
import reference as ref
from adjust.models import closed_form_covariance

FIGURES = ["var_x", "var_y", "cov_xy", "sd_x", "sd_y", "angle_max_deg", "var_max", "angle_min_deg", "var_min",
           "trace"]
CASES = [
    # (file, printed values, landmarks, u, σ_u, {our figure: key of the printed value})
    ("examples/barcelona_port.toml", ref.EXAMPLE1, ref.EXAMPLE1_LANDMARKS, ref.EXAMPLE1_U, 2.0,
     {k: k for k in FIGURES}),
    ("examples/barcelona_eixample.toml", ref.EXAMPLE2, ref.EXAMPLE2_LANDMARKS, ref.EXAMPLE2_U, 4.88,
     {k: k for k in FIGURES}),
    # the variant with σ_u = 4: the article prints only its trace
    ("examples/barcelona_eixample_4units.toml", ref.EXAMPLE2, ref.EXAMPLE2_LANDMARKS, ref.EXAMPLE2_U, 4.0,
     {"trace": "trace_sigma_u_4"}),
]


def _figures(cov):
    eigenvalues, eigenvectors = np.linalg.eigh(cov)
    angle = np.degrees(np.arctan2(eigenvectors[1, 1], eigenvectors[0, 1]))
    angle = (angle + 90) % 180 - 90
    return {"var_x": cov[0, 0], "var_y": cov[1, 1], "cov_xy": cov[0, 1], "var_max": eigenvalues[1],
            "var_min": eigenvalues[0], "angle_max_deg": angle, "angle_min_deg": angle + 90,
            "sd_x": np.sqrt(cov[0, 0]), "sd_y": np.sqrt(cov[1, 1]), "trace": np.trace(cov)}


@pytest.mark.parametrize("path, printed, landmarks, u, sigma_u, compared", CASES)
def test_example_reproduces_the_printed_station_and_covariance(repo_root, path, printed, landmarks, u,
                                                                 sigma_u, compared):
    solution = adjust.solve(adjust.load(repo_root / path))
    (station,) = solution.stations.values()
    xy, unit = printed["station"]
    assert np.all(np.abs(station.xy - np.array(xy)) <= np.array(unit) / 2)
    ours = _figures(station.covariance)

    def figures_at(x):
        return _figures(closed_form_covariance(landmarks, u, x, sigma_u ** 2 * np.eye(5),
                                               np.array([9.0 * np.eye(2)] * 5))["covariance"])

    at_printed = figures_at(np.array(xy, dtype=float))
    # the article may have typed any station within the rounding of the one it printed
    half = np.broadcast_to(np.array(unit, dtype=float) / 2, (2,))
    corners = [figures_at(np.array(xy) + half * np.array(s)) for s in ((1, 1), (1, -1), (-1, 1), (-1, -1))]
    # the allowance uses the closed form at our station, never our own covariance, so that an
    # error in the adjustment's covariance cannot widen its own tolerance
    at_ours = figures_at(station.xy)
    for key, printed_key in compared.items():
        value, digit = printed[printed_key]
        spread = max(abs(c[key] - at_printed[key]) for c in corners)
        tolerance = digit / 2 + abs(at_ours[key] - at_printed[key]) + spread
        assert abs(ours[key] - value) <= tolerance, (key, ours[key], value, tolerance)
        assert np.isclose(ours[key], at_ours[key], rtol=1e-8, atol=1e-9)
    ellipse = station.ellipse
    assert np.isclose(ellipse["semi_major"] ** 2, ours["var_max"]) and np.isclose(ellipse["angle_deg"],
                                                                                   ours["angle_max_deg"])


def _script(repo_root, name):
    import importlib.util
    spec = importlib.util.spec_from_file_location(name, repo_root / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_two_photo_example_is_what_its_script_writes(repo_root):
    script = _script(repo_root, "make_two_photos")
    assert (repo_root / "examples/two_photos_one_station.toml").read_text() == script.render()


def test_two_photo_example_solves_with_the_stated_redundancy(repo_root):
    script = _script(repo_root, "make_two_photos")
    truth = script.scene()[0]
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"))
    assert solution.redundancy == 10 and solution.sigma0_post is not None
    station = solution.stations["hill"]
    # the truth lies within the 99.9 % ellipse of the a-priori covariance
    from scipy.stats import chi2
    d = station.xy - truth
    assert d @ np.linalg.solve(station.covariance, d) < chi2.ppf(0.999, 2)


def test_reproduce_article_script_runs(repo_root, capsys):
    _script(repo_root, "reproduce_article").main()
    out = capsys.readouterr().out
    assert "Example 1" in out and "2688.792" in out and "295.472" in out


def test_direction_rule_script_runs(repo_root, capsys):
    _script(repo_root, "direction_rule").main()
    out = capsys.readouterr().out
    assert "AB ∥ CD (article's rule)" in out and out.count("generic") >= 6


def test_stereo_formulas_vs_adjustment_script_runs(repo_root, capsys):
    _script(repo_root, "stereo_formulas_vs_adjustment").main()
    out = capsys.readouterr().out
    assert "0.0545 0.0917 0.1153" in out and "0.0770 0.1066 0.1434" in out


def test_space_resection_example_recovers_the_orientation(repo_root, capsys):
    module = _script(repo_root, "space_resection")
    result = module.solve()
    assert result.redundancy == 6 and result.converged
    sigma = np.sqrt(np.diag(result.covariance("exterior")))
    assert np.all(np.abs(result.value("exterior") - module.TRUTH) <= 4 * sigma)
    module.main()
    assert "space resection: redundancy 6" in capsys.readouterr().out


def test_stereo_pair_example_matches_the_formula_for_sigma_z(repo_root, capsys):
    module = _script(repo_root, "stereo_pair")
    from adjust.models.stereo import rigorous_errors
    _, cov, redundancy = module.intersect(np.array([300.0, 200.0, -module.H]), np.random.default_rng(0))
    assert redundancy == 1
    # σZ ∝ Z²: evaluated at the adjusted (noisy) point it differs by 2·δZ/H, δZ within 4 σZ
    formula = rigorous_errors(0, 0, -module.H, module.B, module.C, module.SIGMA)[2]
    assert np.isclose(np.sqrt(cov[2, 2]), formula, rtol=2 * 4 * formula / module.H)
    module.main()
    assert capsys.readouterr().out.count("\n") == 10


def test_city_archive_is_what_its_script_writes(repo_root):
    script = _script(repo_root, "city_archive/make_city_archive")
    problem, truth = script.scene()
    assert (repo_root / "examples/city_archive/city_archive.toml").read_text() == script.render(problem, truth)


def test_city_archive_viewpoints_agree_with_the_truth(repo_root):
    from scipy.stats import chi2
    script = _script(repo_root, "city_archive/make_city_archive")
    truth = script.scene()[1]["stations"]
    solution = adjust.solve(adjust.load(repo_root / "examples/city_archive/city_archive.toml"))
    result = solution.adjustment
    columns = result.adjustment.columns
    # the joint Mahalanobis distance of all viewpoints (their cross-covariances included) is χ² with
    # 2·(number of viewpoints) degrees of freedom if the covariance is right; its 99.9 % quantile
    index = np.concatenate([np.arange(columns[f"station:{s}"].start, columns[f"station:{s}"].stop) for s in truth])
    joint = result.normal_equations.selected(index, index)
    d = np.concatenate([solution.stations[s].xy - np.array(xy) for s, xy in truth.items()])
    assert d @ np.linalg.solve(joint, d) < chi2.ppf(0.999, d.size)
    assert solution.global_test.passed


def test_correlated_map_example_adds_the_common_shift_to_the_station(repo_root):
    """examples/barcelona_port_correlated_map.toml: Σ_S = Σ_S(σ_P = 1 m, independent) + 2² I, exactly."""
    from dataclasses import replace
    problem = adjust.load(repo_root / "examples/barcelona_port_correlated_map.toml")
    block = problem.landmark_covariances[0]
    assert np.array_equal(block.covariance, 4.0 * np.kron(np.ones((5, 5)), np.eye(2)) + np.eye(10))
    correlated = adjust.solve(problem).stations["mirador"]
    plain = adjust.load(repo_root / "examples/barcelona_port.toml")
    own = replace(plain, landmarks={k: replace(v, covariance=np.eye(2)) for k, v in plain.landmarks.items()})
    independent = adjust.solve(own).stations["mirador"]
    assert np.allclose(correlated.xy, independent.xy, atol=1e-8)
    assert np.allclose(correlated.covariance, independent.covariance + 4.0 * np.eye(2), rtol=1e-9)


def test_ellipse_shrinks_script_tables(repo_root, capsys):
    script = _script(repo_root, "ellipse_shrinks")
    rows = {label: trace for label, _, _, _, _, trace in script.rows()}
    # nested sub-problems: more photos or more landmarks never enlarge the station's covariance
    assert rows["left + middle + right"] < min(rows["left + middle"], rows["middle + right"])
    assert rows["left + middle"] < min(rows["left"], rows["middle"])
    assert rows["middle (first 7 landmarks)"] < rows["middle (first 6 landmarks)"] < rows["middle (first 5 landmarks)"]
    script.main()
    assert "left + middle + right" in capsys.readouterr().out


def test_panorama_is_what_its_script_writes(repo_root):
    assert (repo_root / "examples/panorama.toml").read_text() == _script(repo_root, "make_panorama").render()


def test_georeferenced_examples_are_what_their_script_writes(repo_root):
    for name, text in _script(repo_root, "make_georeferenced").texts().items():
        assert (repo_root / "examples" / name).read_text(encoding="utf-8") == text


def _helmert(source, target):
    """The 2-D similarity by its closed form on centred coordinates (Ghilani §18.4; Mikhail & Ackermann):
    a = Σ(x′X′ + y′Y′)/Σ(x′² + y′²), b = Σ(x′Y′ − y′X′)/Σ(x′² + y′²), t = T̄ − R·S̄ — no least-squares solver."""
    s0, t0 = source.mean(axis=0), target.mean(axis=0)
    (x, y), (X, Y) = (source - s0).T, (target - t0).T
    norm = np.sum(x ** 2 + y ** 2)
    a, b = np.sum(x * X + y * Y) / norm, np.sum(x * Y - y * X) / norm
    rotation = np.array([[a, -b], [b, a]])
    return a, b, t0 - rotation @ s0


def test_the_similarity_fit_is_the_closed_form(repo_root):
    script = _script(repo_root, "make_georeferenced")
    rng = np.random.default_rng(7)
    source = rng.uniform(-3000, 3000, (5, 2))
    angle, scale, shift = np.radians(45.1), 1.004, np.array([432000.0, 4583000.0])
    exact = scale * source @ np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]]) + shift
    fit = script.fit_similarity(source, exact)            # no noise: recovered exactly, residuals 0
    assert fit["scale"] == pytest.approx(scale, rel=1e-12)
    assert fit["rotation_deg"] == pytest.approx(45.1, abs=1e-9) and np.max(np.abs(fit["residuals"])) < 1e-6
    noisy = exact + rng.normal(0, 20, exact.shape)
    ids, real, _ = script.real_utm()
    plane = script.article_map()
    for source_, target in ((source, noisy), (np.array([plane[k] for k in ids]), real)):
        fit = script.fit_similarity(source_, target)
        a, b, t = _helmert(source_, target)
        np.testing.assert_allclose([fit["a"], fit["b"]], [a, b], rtol=1e-10)
        np.testing.assert_allclose(fit["t"], t, rtol=1e-12, atol=1e-6)
        np.testing.assert_allclose(fit["residuals"], (source_ @ np.array([[a, b], [-b, a]]) + t) - target, atol=1e-6)


def test_the_sources_agree_with_the_tramway(repo_root):
    """Torre de Jaume I stands almost exactly halfway along the 1292 m tramway: D–E ≈ 646 m."""
    ids, real, _ = _script(repo_root, "make_georeferenced").real_utm()
    assert abs(np.linalg.norm(real[ids.index("D")] - real[ids.index("E")]) - 1292 / 2) < 10


def test_validation_quotes_what_the_comparison_prints(repo_root):
    """docs/validation.md's 'Example 1 in its real place' is the output of make_georeferenced.py."""
    script = _script(repo_root, "make_georeferenced")
    validation = (repo_root / "docs/validation.md").read_text(encoding="utf-8")
    for line in script.report(script.comparison()):
        assert line in validation, line
