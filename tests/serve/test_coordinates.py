"""adjust.serve.coordinates: a position pasted on the page — decimal, degrees-minutes-seconds, map links."""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from adjust.errors import ProblemError
from adjust.serve.coordinates import MAX_TEXT, parse_position

NURNBERG = (11.07686, 49.45764)     # the Kaiserburg's terrace, lon, lat


@pytest.mark.parametrize("text, expected", [
    ("49.45764, 11.07686", NURNBERG),
    ("49.45764 11.07686", NURNBERG),
    ("49.45764; 11.07686", NURNBERG),
    ("49.45764 N, 11.07686 E", NURNBERG),
    ("11.07686 E, 49.45764 N", NURNBERG),
    ("N 49.45764 E 11.07686", NURNBERG),
    ("49°27'27.504\"N 11°4'36.696\"E", NURNBERG),
    ("49° 27′ 27.504″ N, 11° 4′ 36.696″ E", NURNBERG),
    ("49 27 27.504 N, 11 04 36.696 E", NURNBERG),
    ("N 49° 27.4584' E 11° 4.6116'", NURNBERG),
    ("https://www.openstreetmap.org/#map=17/49.45764/11.07686", NURNBERG),
    ("https://www.openstreetmap.org/?mlat=49.45764&mlon=11.07686#map=17/49.45764/11.07686", NURNBERG),
    ("https://www.google.com/maps/@49.45764,11.07686,17z", NURNBERG),
    ("https://maps.google.com/?q=49.45764,11.07686", NURNBERG),
    ("geo:49.45764,11.07686;u=42", NURNBERG),
    ("-33.8568, 151.2153", (151.2153, -33.8568)),
    ("33°51'24.48\"S 151°12'55.08\"E", (151.2153, -33.8568)),
    ("40°26'46\"N 79°58'56\"W", (-(79 + 58 / 60 + 56 / 3600), 40 + 26 / 60 + 46 / 3600)),
])
def test_a_pasted_position_is_read_as_people_and_map_sites_write_it(text, expected):
    lon, lat = parse_position(text)
    assert lon == pytest.approx(expected[0], abs=1e-9) and lat == pytest.approx(expected[1], abs=1e-9)


@pytest.mark.parametrize("text, message", [
    ("95, 10", "is not on the Earth"),
    ("49.5 N, 3.2 N", "both angles on one axis"),
    ("49°61'N 11°E", "minutes and seconds are below 60"),
    ("-49.5 N, 3 E", "a sign and a hemisphere letter together"),
    ("49.5, 11.2, 3", "expected two angles"),
    ("Nürnberg", "expected"),
    ("", "paste a position"),
    ("1" * (MAX_TEXT + 1), f"at most {MAX_TEXT} characters"),
])
def test_what_is_no_position_is_refused_saying_why(text, message):
    with pytest.raises(ProblemError, match=message):
        parse_position(text)


@settings(max_examples=300, deadline=None)
@given(lat=st.floats(-90, 90), lon=st.floats(-180, 180), form=st.sampled_from(["decimal", "letters", "dms", "osm",
                                                                                 "google", "geo"]))
def test_any_position_written_in_any_form_reads_back(lat, lon, form):
    """To the rounding of the written form: 1e-7° in decimal degrees, 1e-4″ (3e-8°) in seconds."""
    def dms(value, positive, negative):
        value, letter = (abs(value), positive if value >= 0 else negative)
        seconds = round(value * 3600, 4)
        d, rest = divmod(seconds, 3600)
        m, s = divmod(rest, 60)
        return f"{int(d)}°{int(m)}'{s:.4f}\"{letter}"
    text = {"decimal": f"{lat:.7f}, {lon:.7f}",
            "letters": f"{abs(lat):.7f} {'N' if lat >= 0 else 'S'}, {abs(lon):.7f} {'E' if lon >= 0 else 'W'}",
            "dms": f"{dms(lat, 'N', 'S')} {dms(lon, 'E', 'W')}",
            "osm": f"https://www.openstreetmap.org/#map=16/{lat:.7f}/{lon:.7f}",
            "google": f"https://www.google.com/maps/@{lat:.7f},{lon:.7f},15z",
            "geo": f"geo:{lat:.7f},{lon:.7f}"}[form]
    got_lon, got_lat = parse_position(text)
    tolerance = 1e-7 if form != "dms" else 1e-4 / 3600 * 1.01
    assert math.isclose(got_lat, lat, abs_tol=tolerance) and math.isclose(got_lon, lon, abs_tol=tolerance), text
