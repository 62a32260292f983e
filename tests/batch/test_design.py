"""adjust design: the ranking of K-subsets equals brute force.

Two independent brute forces: the single-problem adjustment (``adjust.solve``
and the engine's normal equations at the approximate station) over the 56
subsets of 8 candidates, and the full, unreduced Gauss-Markov normal matrix
(station, camera and 2K landmark unknowns; no elimination) over all 142,506
five-subsets of the 30-candidate example.  Tolerances: both sides invert the
same normal matrix (equilibrated condition ≲ 1e8 for the determined subsets) by
different eliminations, so they agree to ~cond·ε ≈ 1e-8 relative; 1e-6 leaves a
margin.  ``adjust.solve`` on noise-free data converges to the truth to ≲ 1e-10 σ,
where the design matrix is evaluated, so the same 1e-6 holds there.
"""

import json

import numpy as np
import pytest

import adjust
from adjust.cli import main
from adjust.batch.design import OBJECTIVES, alignment_widths, rank_subsets
from adjust.engine.linalg import NormalEquations
from adjust.models import HorizontalPhoto
from helpers import fan_of_landmarks, image_coordinates

RTOL = 1e-6
TRUTH = np.array([-250.0, 410.0])
CAMERA = (np.radians(70.0), 1500.0, -8.0)


def _candidates(n=8, noise=0.0, xy0=True, seed=4):
    rng = np.random.default_rng(seed)
    landmarks = fan_of_landmarks(n, station=TRUTH, heading_deg=70.0, spread_deg=110.0, near=200.0, seed=seed)
    u = image_coordinates(TRUTH, landmarks, *CAMERA) + noise * rng.normal(size=n)
    data = {"landmarks": [{"id": f"L{i}", "xy": [float(x), float(y)], **({"sigma": 2.0} if i % 2 else
                                                                          {"cov": [[9.0, 2.0], [2.0, 4.0]]})}
                          for i, (x, y) in enumerate(landmarks)],
            "photos": [{"id": "p", "station": "S", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}]}
    if xy0:
        data["stations"] = [{"id": "S", "xy0": TRUTH.tolist()}]
    return adjust.from_dict(data, source="candidates")


def _subproblem(problem, ids, xy0):
    photo = problem.photos[0]
    data = {"landmarks": [{"id": k, "xy": problem.landmarks[k].xy.tolist(),
                           "cov": problem.landmarks[k].covariance.tolist()} for k in ids],
            "photos": [{"id": "p", "station": "S", "sigma": 1.0,
                        "u": {k: float(photo.u[photo.landmarks.index(k)]) for k in ids}}],
            "stations": [{"id": "S", "xy0": list(xy0)}]}
    return adjust.from_dict(data, source="subset")


def test_noise_free_ranking_equals_the_single_path_solve_over_all_56_subsets():
    problem = _candidates()
    ranking = rank_subsets(problem, 5)
    np.testing.assert_allclose(ranking.station, TRUTH)
    assert len(ranking.values) == 56 and np.all(np.isfinite(ranking.values))
    for rank in range(56):
        solution = adjust.solve(_subproblem(problem, ranking.ids(rank), TRUTH))
        station = solution.stations["S"]
        np.testing.assert_allclose(station.xy, TRUTH, atol=1e-6)
        np.testing.assert_allclose(ranking.covariances[rank], station.covariance, rtol=RTOL,
                                   atol=RTOL * np.max(np.abs(station.covariance)))
    assert np.all(np.diff(ranking.values) >= 0)


@pytest.mark.parametrize("objective", sorted(OBJECTIVES))
def test_noisy_ranking_equals_the_engines_normal_equations_at_the_approximate_station(objective):
    """With noise, the design matrix is that of the adjustment at the approximate station and camera."""
    problem = _candidates(noise=1.0, xy0=False)
    ranking = rank_subsets(problem, 5, objective)
    np.testing.assert_allclose(ranking.station, adjust.solve(problem).stations["S"].xy)
    kappa, c, u0 = ranking.camera
    brute = {}
    for ids in (ranking.ids(r) for r in range(len(ranking.values))):
        adjustment, _ = adjust.build_adjustment(_subproblem(problem, ids, ranking.station))
        adjustment = adjustment.rescaled(start={"photo:p:orientation": [kappa], "photo:p:interior": [c, u0]})
        _, design = adjustment.linearize(adjustment.start_vector())
        cov = NormalEquations(design, adjustment.parameter_labels).inverse()[:2, :2]
        brute[tuple(ids)] = float(OBJECTIVES[objective][0](cov[None])[0])
    for rank, value in enumerate(ranking.values):
        assert value == pytest.approx(brute[tuple(ranking.ids(rank))], rel=RTOL)
    assert list(ranking.ids(0)) == list(min(brute, key=brute.get))


def _full_normal_brute_force(problem, station, camera, subsets, chunk=20_000):
    """tr Σ_XX of every subset from the unreduced normal matrix of station, camera and landmarks."""
    photo = problem.photos[0]
    points = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    weights = np.array([np.linalg.inv(problem.landmarks[k].covariance) for k in photo.landmarks])
    kappa, c, u0 = camera
    _, jac = HorizontalPhoto(len(points)).evaluate(station, np.array([kappa]), np.array([c, u0]), *points)
    core = np.column_stack(jac[:3])                                       # (n, 5): station, κ, c, u0
    g = np.array([jac[3 + i][i] for i in range(len(points))])             # (n, 2): ∂u_i/∂ℓ_i
    k = subsets.shape[1]
    out = np.empty(len(subsets))
    for start in range(0, len(subsets), chunk):
        s = subsets[start:start + chunk]
        m = len(s)
        design = np.zeros((m, k, 5 + 2 * k))
        design[:, :, :5] = core[s]
        for j in range(k):
            design[:, j, 5 + 2 * j:7 + 2 * j] = g[s[:, j]]
        u_weight = np.linalg.inv(photo.covariance[s[:, :, None], s[:, None, :]])
        normal = np.swapaxes(design, 1, 2) @ u_weight @ design
        for j in range(k):
            normal[:, 5 + 2 * j:7 + 2 * j, 5 + 2 * j:7 + 2 * j] += weights[s[:, j]]
        with np.errstate(all="ignore"):
            cov = np.linalg.inv(normal)[:, :2, :2]
        out[start:start + chunk] = cov[:, 0, 0] + cov[:, 1, 1]
    return out


def test_the_30_candidate_example_equals_the_full_normal_matrix_brute_force(repo_root, tmp_path):
    """All 142,506 five-subsets: the CLI's best subsets are the brute force's, with its values."""
    out = tmp_path / "design.json"
    assert main(["design", str(repo_root / "examples" / "design_candidates.toml"), "--choose", "5",
                 "--json", str(out)]) == 0
    document = json.loads(out.read_text())
    problem = adjust.load(repo_root / "examples" / "design_candidates.toml")
    ranking = rank_subsets(problem, 5)
    assert document["evaluated"] == 142_506 and len(document["subsets"]) == 10
    assert [row["landmarks"] for row in document["subsets"]] == [ranking.ids(r) for r in range(10)]
    brute = _full_normal_brute_force(problem, ranking.station, ranking.camera, ranking.subsets)
    determined = np.isfinite(ranking.values)
    # the subsets the design calls undetermined are near-singular in the full matrix too
    assert np.all(~(brute[~determined] < 1e6 * np.min(brute)))
    # the two eliminations agree to ~cond·ε: to 1e-6 where the trace is within 10⁴ of the best (a variance
    # 10⁴ times larger means a condition ~10⁴ times larger, ≲ 1e8); the worse ones only need to stay worse
    good = ranking.values < 1e4 * ranking.values[0]
    assert good.sum() > 100_000
    np.testing.assert_allclose(ranking.values[good], brute[good], rtol=RTOL)
    assert np.all(brute[determined & ~good] > 1e3 * ranking.values[0])
    best = np.argsort(np.where(determined, brute, np.inf))[:10]
    assert [ranking.ids(r) for r in best] == [row["landmarks"] for row in document["subsets"]]
    for row, value in zip(document["subsets"], brute[best]):
        assert row["objective"] == pytest.approx(value, rel=RTOL)


def test_alignments_measure_two_exact_alignments_as_zero_spread():
    """Landmarks placed on two rays from the station: the rule of thumb's ideal has spreads 0."""
    rays = [np.radians(40.0)] * 2 + [np.radians(100.0)] * 3
    distances = [300.0, 1500.0, 400.0, 900.0, 2500.0]
    points = TRUTH + np.array([[d * np.cos(t), d * np.sin(t)] for t, d in zip(rays, distances)])
    phi = np.arctan2(*(points - TRUTH).T[::-1]) - np.radians(70.0)
    assert alignment_widths(phi, np.array([[0, 1, 2, 3, 4]]))[0] == pytest.approx(0.0, abs=1e-12)


def test_the_rule_of_thumb_and_the_alignments_of_the_best_subsets_are_reported(repo_root):
    ranking = rank_subsets(adjust.load(repo_root / "examples" / "design_candidates.toml"), 5)
    a = ranking.alignments(0)
    assert sorted(sum(a["groups"], [])) == sorted(ranking.ids(0)) and min(len(g) for g in a["groups"]) >= 2
    rule = ranking.rule_of_thumb(2.0)
    widths = alignment_widths(np.angle(np.exp(1j * (np.arctan2(*(ranking.points - ranking.station).T[::-1])
                                                    - ranking.camera[0]))), ranking.subsets)
    first = int(np.flatnonzero((widths <= np.radians(2.0)) & np.isfinite(ranking.values))[0])
    assert rule["rank"] == first + 1 and max(rule["alignments"]["spread_deg"]) <= 2.0
    assert "rule of thumb" in ranking.summary(3)


@pytest.mark.parametrize("argv, message", [
    (["--choose", "4"], "needs at least 5 landmarks"),
    (["--choose", "31"], "there are 30 candidates"),
    (["--choose", "5", "--top", "-1"], "--top"),
    (["--choose", "5", "--objective", "volume"], "invalid choice"),
])
def test_cli_input_errors_exit_2_with_one_line(repo_root, capsys, argv, message):
    assert main(["design", str(repo_root / "examples" / "design_candidates.toml")] + argv) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_the_example_file_is_what_its_script_writes(repo_root):
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_design_candidates",
                                                  repo_root / "examples" / "make_design_candidates.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert (repo_root / "examples" / "design_candidates.toml").read_text(encoding="utf-8") == module.toml_text()


@pytest.mark.parametrize("off_mm", [0.0, 1.0])
def test_a_subset_on_a_conic_with_the_station_is_undetermined_by_the_single_paths_rule(off_mm):
    """Five landmarks on a circle through the station: the projective resection's danger conic (Chasles), where
    the five determine no station.  The ranking calls that subset undetermined, by the singularity rule the
    single path raises with (its adjustment of the five is singular), and every other subset determined.
    One landmark 1 mm off the circle: the condition is ~3e13, above CONDITION_LIMIT (1e12) and below 1e16 (a
    limit 10⁴ times too lenient would call it determined)."""
    centre = TRUTH + 300 * np.array([np.cos(np.radians(70)), np.sin(np.radians(70))])
    angles = np.radians(250 + np.array([150, 165, 180, 195, 210]))
    radii = 300 + np.array([0.0, 0.0, off_mm / 1000, 0.0, 0.0])
    circle = centre + radii[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
    others = TRUTH + np.array([[r * np.cos(np.radians(a)), r * np.sin(np.radians(a))]
                               for r, a in [(500, 40), (700, 95), (400, 110)]])
    landmarks = np.vstack([circle, others])
    u = image_coordinates(TRUTH, landmarks, *CAMERA)
    data = {"landmarks": [{"id": f"L{i}", "xy": [float(x), float(y)], "sigma": 2.0}
                          for i, (x, y) in enumerate(landmarks)],
            "photos": [{"id": "p", "station": "S", "sigma": 1.0, "u": {f"L{i}": float(v) for i, v in enumerate(u)}}],
            "stations": [{"id": "S", "xy0": TRUTH.tolist()}]}
    problem = adjust.from_dict(data, source="conic")
    ranking = rank_subsets(problem, 5)
    undetermined = [ranking.ids(r) for r in range(len(ranking.values)) if not np.isfinite(ranking.values[r])]
    assert undetermined == [["L0", "L1", "L2", "L3", "L4"]]
    with pytest.raises(adjust.SingularConfigurationError):
        adjust.solve(_subproblem(problem, undetermined[0], TRUTH))
