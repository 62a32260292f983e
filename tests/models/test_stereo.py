"""The normal case of stereo photogrammetry: restitution, error formulas, the source's tables, and
what the adjustment says instead (seed 001)."""

import json

import numpy as np
import pytest
from scipy.integrate import trapezoid

import reference as ref
from adjust.cli import main
from adjust.models.collinearity import FramePhoto
from adjust.models.stereo import (normal_case, normal_restitution, precision_table, restitution, rigorous_errors,
                                  usual_errors, weighted_mean_errors)

C, B, H, SIGMA = 150.0, 92.0 * 5000, 150.0 * 5000, 0.01      # mm: the source's Esempio 1 at 1:5000


@pytest.mark.parametrize("name", list(ref.STEREO_TABLES))
def test_the_sources_tables_digit_for_digit(name):
    table = ref.STEREO_TABLES[name]
    rows = precision_table(table["focal_mm"], table["overlap"], ref.STEREO_FRAME_MM, ref.STEREO_SIGMA_MM,
                           [r[1] for r in table["rows"]], strategy="printed")
    for printed, row in zip(table["rows"], rows):
        _, scale, height, sx, sy, sz = printed
        assert row["flying_height_m"] == height
        assert (round(row["sigma_x_m"], 2), round(row["sigma_y_m"], 2), round(row["sigma_z_m"], 2)) == (sx, sy, sz), \
            (name, scale)


def test_the_heading_weighted_mean_does_not_give_the_tables():
    # the tables are headed "Errori calcolati come media pesata", but the source's weighted mean (5)
    # gives other numbers: σx 0.08 and σy 0.10 at 1:5000, not 0.12 and 0.09
    row = precision_table(150.0, 0.6, 230.0, 0.01, [5000], strategy="weighted-mean")[0]
    assert (round(row["sigma_x_m"], 2), round(row["sigma_y_m"], 2)) == (0.08, 0.10)


def test_normal_case_restitution_inverts_the_projection():
    point = np.array([210.0, -140.0, -H])
    e1, e2 = normal_case(B)
    model = FramePhoto(1)
    x1, y1 = model.predict(e1, np.array([C]), point)
    x2, y2 = model.predict(e2, np.array([C]), point)
    assert np.isclose(y1, y2)                           # no y-parallax in the normal case
    X, Y1, Y2, Z = normal_restitution(x1, y1, x2, y2, B, C)
    assert np.allclose([X, Y1, Y2, Z], [point[0], point[1], point[1], point[2]])
    assert np.allclose(restitution(e1, e2, C, (x1, y1), (x2, y2)), [X, Y1, Y2, Z])


def test_general_restitution_on_tilted_photos():
    e1 = np.array([0.0, 0.0, 0.0, 0.02, -0.03, 0.1])
    e2 = np.array([500.0, 20.0, 5.0, -0.01, 0.02, 0.08])
    point = np.array([240.0, 130.0, -1500.0])
    model = FramePhoto(1)
    xy1 = model.predict(e1, np.array([C]), point)
    xy2 = model.predict(e2, np.array([C]), point)
    X, Y1, Y2, Z = restitution(e1, e2, C, xy1, xy2)
    assert np.allclose([X, Y1, Y2, Z], [point[0], point[1], point[1], point[2]], atol=1e-6)


def _intersection(x1, y1, observe_y2, stochastic_c=None, stochastic_base=None):
    """σ of a normal-case point by the adjustment (the example script's function, used by the docs)."""
    import importlib.util
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "examples" / "stereo_formulas_vs_adjustment.py"
    spec = importlib.util.spec_from_file_location("stereo_example", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    redundancy, sigma = module.intersection(x1, y1, observe_y2, stochastic_c, stochastic_base)
    return redundancy, sigma


@pytest.mark.parametrize("x1, y1", [(0.0, 0.0), (60.0, -90.0), (-20.0, 110.0), (115.0, 115.0)])
def test_adjustment_of_x1_x2_y1_reproduces_the_rigorous_formulas_exactly(x1, y1):
    redundancy, sigma = _intersection(x1, y1, observe_y2=False)
    assert redundancy == 0
    assert np.allclose(sigma, rigorous_errors(x1, y1, -H, B, C, SIGMA), rtol=1e-9)


def test_the_usual_formulas_drop_the_correlation_term():
    x1, y1 = 100.0, 100.0
    rigorous = np.array(rigorous_errors(x1, y1, -H, B, C, SIGMA))
    usual = np.array(usual_errors(x1, y1, -H, B, C, SIGMA))
    p = C * B / H                                                   # the parallax, 92 mm
    # σ_X² differs by the cross term 2 x₁/p (H σ/c)²; σ_Y and σ_Z agree
    assert np.isclose(usual[0] ** 2 - rigorous[0] ** 2, 2 * x1 / p * (H / C * SIGMA) ** 2)
    assert np.allclose(usual[1:], rigorous[1:])


def test_the_full_four_observation_adjustment():
    # y₂ adds the redundancy 1 (the y-parallax): σ_Y shrinks, σ_X and σ_Z do not change
    x1, y1 = 60.0, -90.0
    redundancy, full = _intersection(x1, y1, observe_y2=True)
    _, three = _intersection(x1, y1, observe_y2=False)
    assert redundancy == 1
    assert full[1] < three[1] and np.allclose(full[[0, 2]], three[[0, 2]], rtol=1e-9)
    # independent check: the adjustment takes Y from the mean of y₁ and y₂, so the first term of σ_Y²
    # halves and the parallax term stays: σ_Y² = (Hσ/c)²/2 + 2 (y₁/p)² (Hσ/c)²
    p = C * B / H
    s = H / C * SIGMA
    assert np.isclose(full[1] ** 2, s ** 2 / 2 + 2 * (y1 / p) ** 2 * s ** 2, rtol=1e-9)


def test_uncertain_principal_distance_and_base_against_dense_propagation():
    # the restitution X = B x₁/(x₁−x₂), Y = B y₁/(x₁−x₂), Z = cB/(x₂−x₁) differentiated numerically
    # in (x₁, x₂, y₁, c, B) and propagated; the adjustment with stochastic c and B must agree
    x1, y1 = 40.0, 70.0
    sc, sb = 0.005, 50.0
    dz = -H
    x2 = x1 + C * B / dz
    inputs = np.array([x1, x2, y1, C, B])

    def f(z):
        a1, a2, b1, c, base = z
        X, Y, _, Z = normal_restitution(a1, b1, a2, b1, base, c)
        return np.array([X, Y, Z])

    jac = np.column_stack([(f(inputs + h) - f(inputs - h)) / (2 * np.linalg.norm(h))
                           for h in np.diag(1e-6 * np.maximum(1, np.abs(inputs)))])
    dense = jac @ np.diag([SIGMA ** 2, SIGMA ** 2, SIGMA ** 2, sc ** 2, sb ** 2]) @ jac.T
    _, sigma = _intersection(x1, y1, observe_y2=False, stochastic_c=sc, stochastic_base=sb)
    assert np.allclose(sigma, np.sqrt(np.diag(dense)), rtol=1e-5)


def test_weighted_mean_formula_equals_its_integral():
    # (5) is the x₁-weighted mean of σ_X²(x₁) over [a, b]; integrate numerically
    a, b = -0.1 * 230, 0.5 * 230
    x = np.linspace(a, b, 200001)
    sx2 = usual_errors(x, 0.0, -H, B, C, SIGMA)[0] ** 2
    numeric = trapezoid(x * sx2, x) / trapezoid(x, x)     # scipy: numpy.trapezoid is numpy ≥ 2 only
    assert np.isclose(weighted_mean_errors(-H, B, C, SIGMA, 0.6, 230.0)[0] ** 2, numeric, rtol=1e-8)


def test_stereo_precision_command(capsys, tmp_path):
    out = tmp_path / "table.json"
    status = main(["stereo-precision", "--focal-mm", "150", "--overlap", "0.6", "--frame-mm", "230",
                   "--sigma-mm", "0.01", "--photo-scales", "5000,8000,13000,18000,30000,40000", "--json", str(out)])
    text = capsys.readouterr().out
    assert status == 0 and "0.94     0.73     0.92" in text
    doc = json.loads(out.read_text())
    assert doc["strategy"] == "printed" and len(doc["rows"]) == 6
    assert main(["stereo-precision", "--focal-mm", "150", "--photo-scales", "5000,abc"]) == 2
    assert "--photo-scales" in capsys.readouterr().err


def test_precision_map_draws_the_three_fields_and_the_model(tmp_path, capsys):
    from matplotlib.patches import Rectangle

    from adjust.output.stereo_plot import precision_map
    fig = precision_map(150.0, 0.6, 230.0, 0.01, 13000, grid=11)
    axes = [ax for ax in fig.axes if ax.get_title().startswith("σ")]
    assert [ax.get_title().split()[0] for ax in axes] == ["σX", "σY", "σZ"]
    for ax in axes:
        model = [p for p in ax.patches if isinstance(p, Rectangle) and p.get_linewidth() == 2.0]
        assert len(model) == 1
        # the stereo model spans x₁ ∈ [−0.1 l, 0.5 l] on the ground: −299 m … 1495 m at 1:13000
        assert np.isclose(model[0].get_x(), -0.1 * 230 * 13) and np.isclose(model[0].get_width(), 0.6 * 230 * 13)
    assert any("everywhere" in t.get_text() for t in axes[2].texts)           # σZ is constant
    assert len(axes[0].collections) >= 2 and len(axes[1].collections) >= 2   # filled and line contours
    out = tmp_path / "map.png"
    assert main(["stereo-precision", "--focal-mm", "150", "--photo-scales", "13000", "--plot", str(out)]) == 0
    assert out.stat().st_size > 10000
    assert main(["stereo-precision", "--focal-mm", "150", "--photo-scales", "13000", "--plot", str(tmp_path / "m.gif")]) == 2
    capsys.readouterr()


def test_strategies_100mm_maximum_and_the_weighted_mean_sigma_y():
    row = {s: precision_table(150.0, 0.6, 230.0, 0.01, [5000], strategy=s)[0]
           for s in ("100mm", "maximum", "weighted-mean")}
    # σX of (2) is smallest at x₁ = p/2 = 46 mm: 100 mm is near the minimum, the edges give the maximum
    assert row["maximum"]["sigma_x_m"] > row["100mm"]["sigma_x_m"]
    a, b = -23.0, 115.0
    edge = max(rigorous_errors(x, 0.0, -H, B, C, SIGMA)[0] for x in (a, b)) / 1000
    assert np.isclose(row["maximum"]["sigma_x_m"], edge, rtol=1e-9)
    # the source's weighted-mean σY is σY at the frame edge y₁ = l/2
    assert np.isclose(row["weighted-mean"]["sigma_y_m"], usual_errors(0.0, 115.0, -H, B, C, SIGMA)[1] / 1000)


def test_precision_map_by_the_adjustment():
    from adjust.output.stereo_plot import precision_map
    fig = precision_map(150.0, 0.6, 230.0, 0.01, 13000, method="adjustment", grid=4)
    assert "adjustment of x1, y1, x2, y2" in fig.get_suptitle()


@pytest.mark.parametrize("args", [["--plot-scale", "nan"], ["--plot-scale", "0"], ["--overlap", "0"],
                                  ["--sigma-mm", "inf"]])
def test_stereo_precision_rejects_impossible_numbers(args, capsys, tmp_path):
    argv = ["stereo-precision", "--focal-mm", "150", "--photo-scales", "5000", "--plot", str(tmp_path / "m.png"), *args]
    assert main(argv) == 2
    assert capsys.readouterr().err.count("\n") == 1
