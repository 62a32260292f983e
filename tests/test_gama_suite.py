"""GNU Gama's test suite, network by network: read, adjusted, compared with Gama's printed results.

The comparisons and their bounds are in tests/gama_suite.py; the table of docs/validation.md is its output
(``python tests/gama_suite.py``).  Every network of the suite is either compared (and agrees), read without a
result of Gama's to compare, or refused for a reason named here: a network newly read, or refused for
another reason, fails until this file says so.
"""

import pytest

import gama_suite as suite

#: the networks the reader refuses, with the reason (what the problem format cannot hold yet; issue 22)
REFUSED: dict = {}
#: converged, ours differs from Gama's beyond the bound only by Gama's reduction of the instrument and target
#: heights to the marks at its approximate coordinates (docs/validation.md): σ̂0 20.286 here, 20.295 Gama's
#: (gross errors, σ̂0 ≈ 20 σ0, make the reductions' change between the two solutions count)
REDUCTION_DIFFERS = ("removed/2.16/zoltan-test_3d_dms", "removed/2.16/zoltan-test_3d_gon")
#: read, but the suite holds no adjustment of Gama's to compare them with
WITHOUT_RESULT = ("fixed-constrained", "skorepa-dusek", "scale-cov-dms", "scale-cov-gon")


def test_the_suite_is_all_here():
    names = suite.networks()
    assert len(names) == 88
    assert set(REFUSED) <= set(names) and set(WITHOUT_RESULT) <= set(names)


@pytest.mark.parametrize("name", suite.networks())
def test_each_network_is_reproduced_or_refused_for_its_reason(name):
    kind, detail = suite.status(name)
    if name in REFUSED:
        assert kind == "refused" and REFUSED[name] in detail, detail
        return
    if name in WITHOUT_RESULT:
        assert kind == "no result"
        suite.adjust.solve(suite.load(name))          # read and solved all the same
        return
    assert kind == "compared", detail
    one_step, converged, gama_model = detail
    assert not isinstance(converged, str), converged      # our own approximate coordinates and adjustment
    assert one_step.agrees, one_step                       # Gama's printed digits from its own start
    if name in REDUCTION_DIFFERS:
        # our model of the heights above the marks moves σ̂0; Gama's own model solved here agrees
        assert not converged.agrees and gama_model.agrees, (converged, gama_model)
        return
    assert converged.agrees, converged                     # our converged adjustment, within Gama's early stop


def test_right_handed_axes_flip_the_printed_xy_covariance():
    # Gama prints covariances in its internal left-handed axes: for axes-xy = "en" the x–y covariance
    # has the opposite sign of the east–north one (tests/test_textbook.py fixes the sign independently)
    gama = suite.GamaResult("en", {}, {}, None, None, "1", "1", "apriori", 0, False)
    printed = suite.to_gama_covariance(gama, [[4e-6, 1e-6], [1e-6, 9e-6]])
    assert printed.tolist() == [[4.0, -1.0], [-1.0, 9.0]]
    gama = replace_axes(gama, "sw")          # x south, y west: x = −N, y = −E, nothing changes sign
    assert suite.to_gama_covariance(gama, [[4e-6, 1e-6], [1e-6, 9e-6]]).tolist() == [[9.0, 1.0], [1.0, 4.0]]


def replace_axes(gama, axes):
    from dataclasses import replace
    return replace(gama, axes=axes)


def test_heights_keep_their_sign_in_right_handed_axes():
    # only y changes sign in Gama's internal left-handed system: x–z keeps its sign, y–z flips
    gama = suite.GamaResult("en", {}, {}, None, None, "1", "1", "apriori", 0, True)
    cov = [[4e-6, 1e-6, 2e-6], [1e-6, 9e-6, 3e-6], [2e-6, 3e-6, 16e-6]]    # E, N, z
    printed = suite.to_gama_covariance(gama, cov, ["xy", "z"])          # x = E, y = N for "en"
    assert printed.tolist() == [[4.0, -1.0, 2.0], [-1.0, 9.0, -3.0], [2.0, -3.0, 16.0]]


def test_a_correlated_cluster_in_dms_and_in_gon_is_one_network():
    # scale-cov-dms and -gon hold one network (Charamza's ZDIBY 15-F) with a <cov-mat> correlating directions
    # with distances, its angles in d-m-s with σ in arcseconds and in gon with σ in cc; Gama's suite holds no
    # result of them, but the two must give one adjustment (to round-off: κ ε ≈ 1e-11 m on 1e5 m coordinates)
    dms, gon = (suite.adjust.solve(suite.load(f"scale-cov-{unit}")) for unit in ("dms", "gon"))
    for sid in gon.stations:
        assert abs(dms.stations[sid].xy - gon.stations[sid].xy).max() < 1e-9
        assert abs(dms.stations[sid].covariance - gon.stations[sid].covariance).max() < \
            1e-12 * abs(gon.stations[sid].covariance).max()
    assert dms.sigma0_post == pytest.approx(gon.sigma0_post, rel=1e-9)


def test_the_numbers_docs_validation_gives_for_gamas_ways_are_the_quirks_command_s():
    from pathlib import Path
    printed = suite.quirks()
    doc = (Path(__file__).resolve().parents[1] / "docs" / "validation.md").read_text(encoding="utf-8")
    for number in ("4.0e-05 m", "8784 times", "1.6e-04 mm²", "20.286 here, Gama's 20.295"):
        assert number in printed, printed
    for number in ("4.0e-5 m", "8784 times", "1.6e-4 mm²", "20.295 against 20.286"):
        assert number in doc, number
