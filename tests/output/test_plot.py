"""The map and the residual plot: the artists drawn are the solution's (not only that a file exists)."""

import numpy as np
import pytest

import adjust
from adjust.output import plot as plot_module
from adjust.stats.ellipse import sigma_in_direction

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Ellipse  # noqa: E402


@pytest.fixture(scope="module")
def example1():
    root = __import__("pathlib").Path(__file__).resolve().parents[2] / "examples"
    solution = adjust.solve(adjust.load(root / "barcelona_port.toml"))
    ax = solution.plot()
    yield solution, ax
    plt.close(ax.figure)


def _by_gid(artists, gid):
    found = [a for a in artists if a.get_gid() == gid]
    assert len(found) == 1, f"{gid}: {len(found)} artists"
    return found[0]


def test_station_ellipses_are_the_standard_and_confidence_ellipses(example1):
    solution, ax = example1
    estimate = solution.stations["mirador"]
    for gid, ellipse in (("station-ellipse:mirador", estimate.ellipse),
                         ("station-confidence:mirador", estimate.ellipse_confidence)):
        patch = _by_gid(ax.patches, gid)
        assert isinstance(patch, Ellipse)
        np.testing.assert_allclose(patch.center, estimate.xy, rtol=1e-12)
        assert patch.width == pytest.approx(2 * ellipse["semi_major"], rel=1e-12)
        assert patch.height == pytest.approx(2 * ellipse["semi_minor"], rel=1e-12)
        assert patch.angle == pytest.approx(ellipse["angle_deg"], abs=1e-12)


def test_pedal_curve_is_sigma_of_theta(example1):
    solution, ax = example1
    estimate = solution.stations["mirador"]
    xy = _by_gid(ax.lines, "pedal:mirador").get_xydata() - estimate.xy
    radius, theta = np.hypot(xy[:, 0], xy[:, 1]), np.arctan2(xy[:, 1], xy[:, 0])
    np.testing.assert_allclose(radius, sigma_in_direction(estimate.covariance, theta), rtol=1e-9)


def test_one_ray_per_landmark_from_the_station(example1):
    solution, ax = example1
    rays = [line for line in ax.lines if (line.get_gid() or "").startswith("ray:")]
    assert sorted(line.get_gid() for line in rays) == [f"ray:photo1:{k}" for k in "ABCDE"]
    for line in rays:
        start, end = line.get_xydata()
        np.testing.assert_allclose(start, solution.stations["mirador"].xy)
        np.testing.assert_allclose(end, solution.landmarks[line.get_gid()[-1]]["xy"])


def test_landmarks_are_labelled_with_their_ids_and_ellipses(example1):
    solution, ax = example1
    labels = {t.get_text(): t for t in ax.texts if (t.get_gid() or "").startswith("landmark-label:")}
    assert sorted(labels) == list("ABCDE")
    for lid, text in labels.items():
        np.testing.assert_allclose(text.xy, solution.landmarks[lid]["xy"])
        patch = _by_gid(ax.patches, f"landmark-ellipse:{lid}")
        assert patch.width == pytest.approx(2 * 3.0, rel=1e-9) and patch.height == pytest.approx(2 * 3.0, rel=1e-9)


def test_chasles_conics_cross_at_the_station(example1):
    """Figure 4: both conics pass through A, B, C and through the station."""
    solution, ax = example1
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    # a contour vertex lies on every grid edge the zero line crosses: within a cell's diagonal of any point on it
    tolerance = np.hypot((x1 - x0), (y1 - y0)) / (plot_module.CONIC_GRID - 1)
    for name in ("r", "s"):
        contour = _by_gid(ax.collections, f"conic:{name}")
        vertices = np.vstack([path.vertices for path in contour.get_paths()])
        for point in [solution.stations["mirador"].xy] + [solution.landmarks[k]["xy"] for k in "ABC"]:
            assert np.min(np.linalg.norm(vertices - point, axis=1)) <= tolerance
        # and not through everything: D lies on the r conic only, E on the s conic only
        other = solution.landmarks["E" if name == "r" else "D"]["xy"]
        assert np.min(np.linalg.norm(vertices - other, axis=1)) > 10 * tolerance


def test_closed_form_conics_are_the_recomputed_ones(repo_root):
    problem = adjust.load(repo_root / "examples/barcelona_port.toml")
    closed = adjust.solve(problem, method="closed-form")
    adjusted = adjust.solve(problem)
    np.testing.assert_allclose(plot_module.chasles_conics(closed), plot_module.chasles_conics(adjusted), rtol=1e-12)


def test_inset_zooms_on_a_small_ellipse(example1, monkeypatch):
    solution, ax = example1
    insets = [child for child in ax.child_axes if child.get_gid() == "inset:mirador"]
    assert len(insets) == 1            # a = 52 m on a map of ~3.9 km: under 5 %
    zoom = insets[0]
    _by_gid(zoom.patches, "station-ellipse:mirador:inset")
    assert zoom.get_xlim()[1] - zoom.get_xlim()[0] < 0.1 * (ax.get_xlim()[1] - ax.get_xlim()[0])
    monkeypatch.setattr(plot_module, "INSET_BELOW", 0.001)
    other = solution.plot()
    assert not other.child_axes
    plt.close(other.figure)


def test_scale_bar_and_north_arrow(example1):
    _, ax = example1
    bar = _by_gid(ax.artists, "scale-bar")
    assert bar.txt_label.get_text() == "1 km"     # a fifth of ~4.3 km, rounded to 1-2-5
    assert _by_gid(ax.texts, "north-label").get_text().startswith("N")


def test_photos_differ_by_line_style_for_grey_scale(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"))
    ax = solution.plot()
    styles = {}
    for line in ax.lines:
        gid = line.get_gid() or ""
        if gid.startswith("ray:") and not gid.endswith(":inset"):
            styles.setdefault(gid.split(":")[1], set()).add(line.get_linestyle())
    assert len(styles) == 2 and all(len(s) == 1 for s in styles.values())
    assert len(set.union(*styles.values())) == 2
    assert plot_module.chasles_conics(solution) is None          # two photos: no closed form to draw
    plt.close(ax.figure)


def test_residual_plot_has_the_residuals_of_each_photo(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"))
    fig = plot_module.plot_residuals(solution)
    assert len(fig.axes) == len(solution.problem.photos)
    for ax, photo in zip(fig.axes, solution.problem.photos):
        bars = [patch for patch in ax.patches if patch.get_gid() == f"residuals:{photo.id}:u"]
        expected = [r.residual for r in solution.observations if r.photo == photo.id]
        np.testing.assert_allclose([b.get_height() for b in bars], expected, rtol=1e-12)
    plt.close(fig)


def test_save_figure_refuses_other_formats(tmp_path, example1):
    from adjust.errors import ProblemError
    _, ax = example1
    with pytest.raises(ProblemError, match=r"\.png, \.svg or \.pdf"):
        plot_module.save_figure(ax.figure, tmp_path / "map.jpg")
    plot_module.save_figure(ax.figure, tmp_path / "map.svg")
    assert (tmp_path / "map.svg").read_text().lstrip().startswith("<?xml")
    assert [p.name for p in tmp_path.iterdir()] == ["map.svg"]     # no temporary file left


def _scene_solution(repo_root, photos, stations, landmarks):
    """A generated city archive (examples/city_archive/make_city_archive.py), solved."""
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_city_archive",
                                                  repo_root / "examples/city_archive/make_city_archive.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    data, _ = module.scene(photos, stations, landmarks, seed=3)
    return adjust.solve(adjust.from_dict(data, source="generated"))


@pytest.mark.parametrize("photos, stations, landmarks", [(48, 20, 60), (400, 200, 800)])
def test_residual_plot_is_bounded_and_holds_every_photo(repo_root, tmp_path, photos, stations, landmarks):
    """Was: one 2.6-inch panel per photo, 18,737 px tall for the 48-photo city archive."""
    from PIL import Image
    solution = _scene_solution(repo_root, photos, stations, landmarks)
    fig = plot_module.plot_residuals(solution)
    out = tmp_path / "r.png"
    plot_module.save_figure(fig, out, close=True)
    width, height = Image.open(out).size
    assert width <= 2000 and height <= 2000
    heat = next(image for ax in fig.axes for image in ax.images if image.get_gid() == "residuals:heat-map")
    cells = heat.get_array()
    assert cells.shape[0] == photos
    first = solution.problem.photos[0].id
    expected = [r.residual / r.sigma for r in solution.observations if r.photo == first]
    assert np.allclose(np.ma.filled(cells[0], np.nan)[:len(expected)], expected)
    labelled = [t.get_text() for t in fig.axes[0].get_yticklabels()]
    assert 6 <= len(labelled) <= plot_module.MAX_ROW_LABELS and labelled[0] == first


def test_few_photos_keep_their_bar_panels(repo_root):
    solution = adjust.solve(adjust.load(repo_root / "examples/two_photos_one_station.toml"))
    fig = plot_module.plot_residuals(solution)
    assert not any(ax.images for ax in fig.axes) and len(fig.axes) == 2
