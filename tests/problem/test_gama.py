"""GNU Gama's network files (adjust/problem/gama.py): each convention on its own, and hostile files.

Gama's own suite (tests/test_gama_suite.py) checks the whole against Gama's printed results; these tests
take one convention at a time, comparing a file with another that says the same thing differently.
"""

import json
import re

import numpy as np
import pytest

import adjust
from adjust.cli import main
from adjust.errors import ProblemError
from adjust.problem.gama import gkf_to_dict
from gama_suite import DATA

GROSSMANN = (DATA / "krumm/2D/Grossmann_Direction_fix.gkf").read_text()


def solve_text(text, tmp_path, name="net.gkf"):
    path = tmp_path / name
    path.write_text(text)
    return adjust.solve(adjust.load(path))


def test_the_grossmann_file_is_the_example_in_the_toml_format(repo_root, tmp_path):
    ours = adjust.solve(adjust.load(repo_root / "examples/directions_grossmann.toml"))
    gkf = solve_text(GROSSMANN, tmp_path)
    assert np.allclose(gkf.stations["P"].xy, ours.stations["P"].xy, rtol=0, atol=1e-9)
    assert gkf.sigma0_post == pytest.approx(ours.sigma0_post, rel=1e-12)
    assert gkf.redundancy == ours.redundancy == 8


def _swap_xy(text):
    """The same network with x and y exchanged (x north, y east: axes-xy "ne" instead of "en")."""
    text = re.sub(r"x='([^']*)' y='([^']*)'", r"y='\1' x='\2'", text)
    return text.replace('axes-xy="en"', 'axes-xy="ne"')


def test_axes_ne_and_en_are_one_network(tmp_path):
    en, ne = solve_text(GROSSMANN, tmp_path), solve_text(_swap_xy(GROSSMANN), tmp_path, "ne.gkf")
    assert adjust.load(tmp_path / "ne.gkf").landmarks["A"].xy.tolist() == [9498.26, 78594.91]   # east, north
    assert np.allclose(ne.stations["P"].xy, en.stations["P"].xy, rtol=0, atol=1e-9)


def test_a_rotation_of_the_axes_rotates_the_coordinates_only(tmp_path):
    # "ws" (x west, y south) is "en" turned by 180°: Gama's numbers negated, the same directions
    text = re.sub(r"([xy])='([0-9.]+)'", lambda m: f"{m.group(1)}='-{m.group(2)}'", GROSSMANN)
    ws = solve_text(text.replace('axes-xy="en"', 'axes-xy="ws"'), tmp_path, "ws.gkf")
    assert np.allclose(ws.stations["P"].xy, solve_text(GROSSMANN, tmp_path).stations["P"].xy, rtol=0, atol=1e-9)


def test_right_handed_angles_are_counter_clockwise(tmp_path):
    def negate(match):
        return f'val="{(400 - float(match.group(1))) % 400:.4f}"'
    text = re.sub(r'val="([0-9.]+)"', negate, GROSSMANN).replace('angles="left-handed"', 'angles="right-handed"')
    right = solve_text(text, tmp_path, "right.gkf")
    left = solve_text(GROSSMANN, tmp_path)
    assert np.allclose(right.stations["P"].xy, left.stations["P"].xy, rtol=0, atol=1e-9)
    assert right.sigma0_post == pytest.approx(left.sigma0_post, rel=1e-9)


POINTS = """
  <point id="A" x="0" y="0" fix="xy"/> <point id="B" x="1000" y="0" fix="xy"/>
  <point id="C" x="0" y="1000" fix="xy"/> <point id="P" x="400" y="300" adj="xy"/>"""


def _network(observations, points=POINTS, attributes=""):
    return f"""<?xml version="1.0"?>
<gama-local xmlns="http://www.gnu.org/software/gama/gama-local"><network axes-xy="en">
<points-observations {attributes}>{points}
{observations}
</points-observations></network></gama-local>"""


def test_degrees_minutes_seconds_with_arcsecond_sigma():
    data, _ = gkf_to_dict(_network('<obs from="P"><angle bs="A" fs="B" val="57-32-28.428" stdev="3.24"/>'
                                   '<angle bs="A" fs="C" val="-0-30-0" stdev="1"/></obs>'))
    first, second = data["angles"]
    assert first["unit"] == "deg" and first["value"] == pytest.approx(57 + 32 / 60 + 28.428 / 3600, abs=1e-13)
    assert first["sigma"] == pytest.approx(3.24 / 3600, rel=1e-15)
    assert second["value"] == pytest.approx(359.5, abs=1e-12)         # a leading sign, the turn made positive
    # 60 seconds (a rounded 59.995) or more minutes: read as Gama reads them, with a note naming the value
    data, notes = gkf_to_dict(_network('<obs from="P"><angle bs="A" fs="B" val="187-33-60.00" stdev="1"/></obs>'))
    assert data["angles"][0]["value"] == pytest.approx(187 + 34 / 60, abs=1e-12)
    assert notes == ["points-observations/obs[1]/angle[1]: val = '187-33-60.00' has seconds of 60 or more; read as "
                     "GNU Gama reads it, 187.5666667°"]


def test_gon_values_with_cc_sigma_and_the_default_direction_sigma():
    data, _ = gkf_to_dict(_network('<obs from="P"><direction to="A" val="0"/><direction to="B" val="100.5"/></obs>',
                                   attributes='direction-stdev="10"'))
    (directions,) = data["directions"]
    assert directions["unit"] == "gon" and directions["values"] == {"A": 0.0, "B": 100.5}
    assert directions["sigma"] == pytest.approx(10e-4, rel=1e-15)


def test_the_distance_sigma_model_a_plus_b_d_to_the_c():
    # σ = a + b·D^c [mm], D in km (Gama's manual, "Points and observations")
    data, _ = gkf_to_dict(_network('<obs><distance from="A" to="P" val="2500"/></obs>',
                                   attributes='distance-stdev="5 3 2"'))
    assert data["distances"][0]["sigma"] == pytest.approx((5 + 3 * 2.5 ** 2) * 1e-3, rel=1e-14)
    data, _ = gkf_to_dict(_network('<obs><distance from="A" to="P" val="2500"/></obs>',
                                   attributes='distance-stdev="5"'))
    assert data["distances"][0]["sigma"] == pytest.approx(5e-3, rel=1e-15)       # b = 0: a alone
    with pytest.raises(ProblemError, match="distance-stdev"):
        gkf_to_dict(_network("", attributes='distance-stdev="5 x"'))


def test_a_band_covariance_as_in_gamas_manual():
    # the manual's example: dim 6, band 2, upper band by rows
    text = _network("""<obs from="P">
      <direction to="A" val="0"/> <direction to="B" val="100"/> <direction to="C" val="350"/>
      <cov-mat dim="3" band="1"> 100 20 110 30 120 </cov-mat></obs>""")
    (directions,) = gkf_to_dict(text)[0]["directions"]
    assert np.allclose(np.array(directions["cov"]) / 1e-8, [[100, 20, 0], [20, 110, 30], [0, 30, 120]], rtol=1e-14)
    with pytest.raises(ProblemError, match="expected 5 finite numbers"):
        gkf_to_dict(text.replace("100 20 110 30 120", "100 20 110 30"))


def test_observations_of_unused_points_are_dropped_with_a_note(tmp_path):
    text = _network('<obs from="P"><direction to="A" val="0" stdev="10"/><direction to="B" val="160.3" stdev="10"/>'
                    '<direction to="C" val="356.1" stdev="10"/><direction to="Q" val="50" stdev="10"/></obs>'
                    '<obs><distance from="P" to="Q" val="10" stdev="5"/><distance from="P" to="A" val="500" '
                    'stdev="5"/></obs>',
                    points=POINTS + '<point id="Q" x="5" y="5"/>')
    solution = solve_text(text, tmp_path)
    notes = [w for w in solution.warnings if "neither fixed nor adjusted" in w]
    assert len(notes) == 2 and all("'Q'" in n for n in notes)
    assert solution.redundancy == 3 + 1 - 3       # 3 directions and a distance, x, y and an orientation


def test_a_set_of_one_direction_is_dropped_with_a_note():
    data, notes = gkf_to_dict(_network('<obs from="P"><direction to="A" val="0" stdev="10"/></obs>'
                                       '<obs><distance from="P" to="A" val="500" stdev="5"/></obs>'))
    assert "directions" not in data and notes == ["points-observations/obs[1]: a set of one direction dropped "
                                                  "(its orientation takes it whole: no redundancy)"]


def test_a_point_to_adjust_without_coordinates_gets_them_from_the_observations(tmp_path):
    text = GROSSMANN.replace("<point id='P' x='8401.88' y='76607.85' adj='xy' />", "<point id='P' adj='xy' />")
    solution = solve_text(text, tmp_path)
    assert np.allclose(solution.stations["P"].xy, solve_text(GROSSMANN, tmp_path, "b.gkf").stations["P"].xy, atol=1e-9)
    assert solution.initial["P"]["source"].startswith("approximate coordinates")


@pytest.mark.parametrize("text, message", [
    ("not xml at all", "invalid XML"),
    ("<gama-local-adjustment/>", "not a gama-local file"),
    ("<gama-local><network axes-xy='up'/></gama-local>", "axes-xy = 'up'"),
    ("<gama-local><network angles='sideways'><points-observations/></network></gama-local>", "angles = 'sideways'"),
    ("<gama-local><network/></gama-local>", "no <points-observations>"),
    ("<gama-local><network><points-observations><point x='1' y='2'/></points-observations></network></gama-local>",
     "missing attribute 'id'"),
    ("<gama-local><network><points-observations><point id='A' x='1e999' y='2' fix='xy'/>"
     "</points-observations></network></gama-local>", "not a finite number"),
    ("<gama-local><network><points-observations><point id='A' fix='xy'/></points-observations></network>"
     "</gama-local>", "without coordinates"),
    ("<gama-local><network><points-observations><point id='A' x='1' y='1' fix='ab'/></points-observations>"
     "</network></gama-local>", "fix = 'ab'"),
    ("<gama-local><network><points-observations><level/></points-observations></network></gama-local>",
     "unknown element <level>"),
    ("<gama-local><network><points-observations><vectors><vec from='A' to='B' dx='1' dy='2' dz='3'/></vectors>"
     "</points-observations></network></gama-local>", "vectors need a <cov-mat> of dimension 3"),
    ("<gama-local><network><points-observations><point id='A' z='1' fix='z'/><point id='B' adj='z'/>"
     "<height-differences><dh from='A' to='B' val='1' dist='-4'/></height-differences></points-observations>"
     "</network></gama-local>", "dh[1]: dist = -4: a levelling line's length is positive"),
    ("<gama-local><network><points-observations><point id='A' x='0' y='0' z='0' fix='xyz'/>"
     "<point id='B' x='1' y='1' z='1' adj='xyz'/><obs from='A'><z-angle to='B' val='100'/></obs>"
     "</points-observations></network></gama-local>", "obs[1]/z-angle[1]: no standard deviation (stdev, a "
     "<cov-mat> or zenith-angle-stdev)"),
    ("<gama-local><network><points-observations><point id='A' x='0' y='0' z='0' fix='xyz'/>"
     "<point id='B' x='1' y='1' z='1' adj='xyz'/><obs from='A'><s-distance to='B' val='far' stdev='1'/></obs>"
     "</points-observations></network></gama-local>", "s-distance[1]: val = 'far' is not a number"),
])
def test_hostile_files_are_refused_naming_what(text, message):
    with pytest.raises(ProblemError, match=re.escape(message)):
        gkf_to_dict(text, "net.gkf")


def test_entity_expansion_is_refused():
    # the "billion laughs": expat (≥ 2.4.1, every Python this project supports) stops the amplification
    entities = '<!ENTITY a "aaaaaaaaaa">' + "".join(
        f'<!ENTITY {chr(98 + i)} "{("&" + chr(97 + i) + ";") * 10}">' for i in range(8))
    text = f'<?xml version="1.0"?><!DOCTYPE gama-local [{entities}]><gama-local><network>' \
           f'<description>&i;</description></network></gama-local>'
    with pytest.raises(ProblemError, match="invalid XML"):
        gkf_to_dict(text, "bomb.gkf")


def test_the_command_line_solves_a_gkf_and_refuses_a_broken_one(capsys, tmp_path):
    good = tmp_path / "grossmann.gkf"
    good.write_text(GROSSMANN)
    assert main(["solve", str(good), "--json", str(tmp_path / "out.json")]) == 0
    bad = tmp_path / "bad.gkf"
    bad.write_text(GROSSMANN.replace("val=\"52.0596\"", "val=\"fifty\""))
    capsys.readouterr()
    assert main(["solve", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "bad.gkf" in err[0] and "val = 'fifty' is not a number" in err[0]
    assert not (tmp_path / "out2.json").exists()


def test_a_cov_mat_correlating_entries_becomes_a_correlations_entry():
    body = ('<obs from="P"><direction to="A" val="0" stdev="10"/><direction to="B" val="100" stdev="10"/>'
            '<distance to="A" val="100" stdev="2"/><cov-mat dim="3" band="2">100 0 8  100 0  4</cov-mat></obs>')
    for angles, sign in (("left-handed", 1.0), ("right-handed", -1.0)):
        text = _network(body).replace('axes-xy="en"', f'axes-xy="en" angles="{angles}"')
        data, _ = gkf_to_dict(text)
        cluster, = data["correlations"]
        assert cluster["observations"] == ["directions[0]", "distances[0]"]
        # ρ(direction to A, distance) = 8 / (10 · 2); a direction turned by right-handed angles turns it
        assert np.allclose(cluster["correlation"], [[1, 0, sign * 0.4], [0, 1, 0], [sign * 0.4, 0, 1]])


def test_observed_heights_correlated_with_each_other_are_a_joint_prior_and_with_x_y_are_refused():
    points = ('<point id="A" x="0" y="0" z="10" adj="xyz"/><point id="B" x="100" y="0" z="12" adj="xyz"/>'
              '<point id="C" x="0" y="100" z="11" fix="xyz"/>')
    levelling = '<height-differences><dh from="C" to="A" val="-1" stdev="1"/></height-differences>'
    heights = ('<coordinates><point id="A" z="10.001"/><point id="B" z="12.002"/>'
               '<cov-mat dim="2" band="1">4 2 9</cov-mat></coordinates>')
    data, _ = gkf_to_dict(_network(levelling + heights, points=points))
    assert data["height_covariance"] == [{"ids": ["A", "B"], "cov": [[4e-6, 2e-6], [2e-6, 9e-6]]}]
    stations = {s["id"]: s for s in data["stations"]}
    assert stations["A"]["z"] == 10.001 and "sigma_z" not in stations["A"]      # its σ is the joint block's
    mixed = ('<coordinates><point id="A" x="0.01" y="0.02" z="10.001"/><point id="B" z="12.002"/>'
             '<cov-mat dim="4" band="3">4 0 0 1  4 0 0  4 0  9</cov-mat></coordinates>')
    with pytest.raises(ProblemError, match=r"coordinates\[1\]: <cov-mat> correlates the observed height of 'B' "
                                           r"with another point's x, y"):
        gkf_to_dict(_network(levelling + mixed, points=points))


def test_an_observed_point_with_its_height_correlated_to_its_x_y_is_a_position_in_space():
    points = '<point id="A" x="0" y="0" z="10" adj="xyz"/><point id="C" x="0" y="100" z="11" fix="xyz"/>'
    body = ('<obs from="C"><s-distance to="A" val="100" stdev="2"/></obs><coordinates>'
            '<point id="A" x="0.01" y="0.02" z="10.001"/><cov-mat dim="3" band="2">4 1 2  9 3  16</cov-mat>'
            '</coordinates>')
    data, _ = gkf_to_dict(_network(body, points=points))      # axes en, clockwise angles: y negated inside Gama
    position, = data["positions"]
    assert position["point"] == "A" and position["xyz"] == [0.01, 0.02, 10.001]
    assert np.allclose(np.array(position["cov"]) * 1e6, [[4, -1, 2], [-1, 9, -3], [2, -3, 16]])


@pytest.mark.parametrize("name, point, part", [("krumm/1D/Ghilani12_6_Height_fix", "B", "heights"),
                                               ("krumm/3D/Wolf_3D_DistanceVerticalAngle_fix", None, "stations")])
def test_levelling_and_3d_networks_solve_from_the_command_line(tmp_path, capsys, name, point, part):
    from pathlib import Path
    source = Path(__file__).parents[1] / "data" / "gama-local" / f"{name}.gkf"
    out = tmp_path / "out.json"
    assert main(["solve", str(source), "--json", str(out), "--quiet"]) == 0, capsys.readouterr().err
    document = json.loads(out.read_text())
    assert document["converged"] and document[part]
    if point:                                      # Gama's printed height (…/Ghilani12_6_Height_fix.xml)
        assert document["heights"][point]["z"] == pytest.approx(448.1087117287866022, abs=1e-9)
    else:
        station, = document["stations"].values()
        assert station["z"] is not None and station["sigma_z"] > 0


def test_any_value_in_a_space_network_is_read_solved_or_refused_in_one_line():
    # hypothesis puts arbitrary text or numbers into the attributes of a small 3-D network: the reader and the
    # solver either give a solution or a ProblemError/SolveError (exit 2 or 3), nothing else
    from hypothesis import given, settings, strategies as st
    from adjust.errors import SolveError
    values = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.text(max_size=6),
                       st.sampled_from(["0", "-1", "1e308", "400", "1-60-60", " 7 ", ""]))

    @settings(max_examples=150, derandomize=True, deadline=None, database=None)
    @given(values, values, values, values, values, values)
    def run(s, zenith, dh_height, stdev, dist, dx):
        text = (f'<gama-local><network><points-observations><point id="A" x="0" y="0" z="0" fix="xyz"/>'
                f'<point id="C" x="0" y="100" z="2" fix="xyz"/><point id="B" x="100" y="1" z="1" adj="xyz"/>'
                f'<obs from="A"><s-distance to="B" val={_quote(s)} stdev="2"/>'
                f'<z-angle to="B" val={_quote(zenith)} from_dh={_quote(dh_height)} stdev="10"/>'
                f'<direction to="B" val="0" stdev={_quote(stdev)}/><direction to="C" val="100" stdev="10"/></obs>'
                f'<height-differences><dh from="C" to="B" val="-1" dist={_quote(dist)}/></height-differences>'
                f'<vectors><vec from="C" to="B" dx={_quote(dx)} dy="-99" dz="-1"/>'
                f'<cov-mat dim="3" band="0">4 4 4</cov-mat></vectors></points-observations></network></gama-local>')
        try:
            adjust.solve(adjust.from_dict(gkf_to_dict(text, "h.gkf")[0]))
        except (ProblemError, SolveError) as exc:
            assert "\n" not in str(exc)
    run()


def _quote(value):
    """An XML attribute value, quoted and escaped."""
    from xml.sax.saxutils import quoteattr
    return quoteattr(value)
