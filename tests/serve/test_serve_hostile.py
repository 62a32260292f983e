"""The page's API against malformed requests and layers: a 4xx with one JSON message every time, never a 5xx, a
traceback or a held thread — each request below once answered 500 or nothing — and a property-based run of
generated junk at every route and every layer reader (adjust.serve.api as the server calls it)."""

from __future__ import annotations

import base64
import copy
import json
import random
import socket
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from adjust.errors import ProblemError, SolveError
from adjust.serve import api
from adjust.serve.document import page_from_file
from adjust.serve.layers import read_layer
from serve_helpers import EXAMPLE, ROOT, example_page, request, running_server


@pytest.fixture(scope="module")
def server():
    with running_server() as running:
        yield running


def _raw(server, head, body=b"", wait=10.0):
    """The status line of a raw HTTP exchange (head without its blank line)."""
    with socket.create_connection(("127.0.0.1", server.server_port), timeout=wait) as connection:
        connection.sendall(head.encode("utf-8") + b"\r\n\r\n" + body)
        answer = b""
        while b"\r\n\r\n" not in answer:
            part = connection.recv(65536)
            if not part:
                break
            answer += part
    return answer.split(b"\r\n", 1)[0].decode()


def _post_head(server, length):
    return (f"POST /api/layer HTTP/1.1\r\nHost: 127.0.0.1:{server.server_port}\r\nX-Adjust-Token: {server.token}\r\n"
            f"Content-Type: application/json\r\nContent-Length: {length}")


@pytest.mark.parametrize("length, status", [("²", 400), ("9" * 5000, 413), ("-5", 400), ("1e3", 400)])
def test_a_content_length_that_is_no_byte_count_is_refused(server, length, status):
    assert _raw(server, _post_head(server, length)).startswith(f"HTTP/1.1 {status}")


def test_a_body_shorter_than_its_length_is_refused_after_the_read_timeout(monkeypatch):
    from adjust.serve.server import Handler
    monkeypatch.setattr(Handler, "timeout", 1)
    with running_server() as server:
        start = time.monotonic()
        assert _raw(server, _post_head(server, 100), b'{"name": ', wait=20).startswith("HTTP/1.1 408")
        assert time.monotonic() - start < 10


@pytest.mark.parametrize("body, words", [
    (b'{"name": "a\\ud800.csv", "text": "x"}', "lone surrogate"),
    (b'{"name": "l.csv", "text": "name,x,y", "crs": NaN}', "NaN is no JSON number"),
    (b'{"name": "l.csv", "text": "x", "frame": 1e400}', "beyond the range of a float"),
    (b'{"name": "l.csv", "text": "x", "frame": ' + b"9" * 5000 + b"}", "digits"),
])
def test_request_bodies_that_no_text_can_be_are_bad_requests(server, body, words):
    status, _, answer = request(server, "POST", "/api/layer", body)
    assert status == 400 and words in json.loads(answer)["error"]


def _geojson(geometry, properties=None):
    return json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": properties or {"name": "A"}, "geometry": geometry}]}, allow_nan=True)


@pytest.mark.parametrize("text, name, crs, words", [
    (_geojson({"type": "Point", "coordinates": 5}), "l.geojson", None, "a position needs two numbers"),
    (_geojson({"type": "MultiPoint", "coordinates": 5}), "l.geojson", None, "a MultiPoint's coordinates are a list"),
    (_geojson({"type": ["Point"], "coordinates": [2.1, 41.3]}), "l.geojson", None, None),
    (_geojson({"type": "Point", "coordinates": [2.1, 41.3]}, {"name": "A", "height": float("nan")}), "l.geojson",
     None, "NaN is no JSON number"),
    (_geojson({"type": "Point", "coordinates": [True, False]}), "l.geojson", None, "expected numbers"),
    ("name,lon,lat\nA," + "9" * 131_073 + ",41.3\n", "l.csv", None, "invalid CSV (field larger than field limit"),
    ("name,lon,lat,lat\nA,2.1,41.3,41.4\n", "l.csv", None, "the header names lat twice"),
    ("name,x,y\nA,430000,4580000\n", "l.csv", "EPSG:5703", "is not a 2-D projected or geographic CRS"),
    ('<kml xmlns="http://www.opengis.net/kml/2.2"><Placemark><name>A</name><Point><coordinates>1</coordinates>'
     "</Point></Placemark></kml>", "l.kml", None, "coordinates: expected lon,lat[,alt], got '1'"),
])
def test_malformed_layers_are_refused_or_read_never_crash(text, name, crs, words):
    """Each raised a TypeError, ValueError, csv.Error or OverflowError inside the reader (a 500), or was read
    wrongly ([true, false] as [1, 0], the second of two lat columns, a vertical CRS as a plane)."""
    if words is None:                       # a geometry type that is no text: no candidate, no crash
        assert read_layer(text, name, "lonlat", crs)["candidates"] == []
        return
    with pytest.raises(ProblemError, match=words.replace("(", r"\(").replace(")", r"\)").replace("[", r"\[")):
        read_layer(text, name, "lonlat", crs)


def test_a_problem_file_with_a_byte_order_mark_loads_on_the_page(server):
    """The CLI reads a TOML file that starts with U+FEFF; the page refused it."""
    status, _, answer = request(server, "POST", "/api/load", {"name": "port.toml",
                                                              "text": "\ufeff" + EXAMPLE.read_text(encoding="utf-8")})
    assert status == 200 and len(json.loads(answer)["page"]["landmarks"]) == 5


def test_a_page_state_with_an_integer_beyond_a_float_is_a_bad_request(server):
    page = example_page()
    page["sigma0"] = 10 ** 400
    status, _, answer = request(server, "POST", "/api/problem", json.dumps(page).encode())
    assert status == 400 and "beyond the range of a float" in json.loads(answer)["error"]


# ---------------------------------------------------------------- generated junk at every route and reader
_EXAMPLE_TEXT = EXAMPLE.read_text(encoding="utf-8")
_LONLAT_TEXT = (ROOT / "examples" / "barcelona_port_lonlat.toml").read_text(encoding="utf-8")
_POOL = [None, True, False, 0, -1, 5, 10 ** 400, -10 ** 400, 1e308, float("nan"), float("inf"), -0.0, 1.5, "",
         " ", "\ud800", "²", "1e400", "NaN", "lonlat", "plane", "EPSG:25831", "EPSG:5703", "Point", "MultiPoint",
         "x" * 300, "a\x0cb", "<b>x</b>", "9" * 5000]
ROUTES = ("layer-geojson", "layer-csv", "layer-kml", "layer-gpx", "load", "problem", "solve", "export", "photo", "dem",
          "body")
_NURNBERG = ROOT / "examples" / "nurnberg"
#: a photo's first bytes as the page sends them (a JPEG head with its EXIF), and cut short
_HEAD = base64.b64encode((_NURNBERG / "nurnberg.jpg").read_bytes()[:65536]).decode()
#: a DEM as the page sends it
_DEM = base64.b64encode((ROOT / "tests" / "data" / "dem_nurnberg_srtm3_N49E011.tif").read_bytes()).decode()


def junk(rnd, depth=0):
    """A JSON value, often a hostile one: huge or non-finite numbers, lone surrogates, control characters."""
    r = rnd.random()
    if depth < 2 and r < 0.15:
        return [junk(rnd, depth + 1) for _ in range(rnd.randrange(4))]
    if depth < 2 and r < 0.25:
        return {rnd.choice(["type", "coordinates", "name", "x", "id", "u", "map"]): junk(rnd, depth + 1)
                for _ in range(rnd.randrange(3))}
    return rnd.choice(_POOL)


def mutated(document, rnd, value):
    """``document`` with one node (chosen by ``rnd``) replaced by ``value`` or removed."""
    document = copy.deepcopy(document)
    paths = []

    def walk(node, path):
        paths.append(path)
        children = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
        for key, child in children:
            walk(child, path + [key])

    walk(document, [])
    path = rnd.choice(paths)
    if not path:
        return value
    parent = document
    for key in path[:-1]:
        parent = parent[key]
    if rnd.random() < 0.7:
        parent[path[-1]] = value
    else:
        parent.pop(path[-1])
    return document


def _layer_text(kind, rnd, value):
    if kind == "geojson":
        base = {"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {"name": "A"}, "geometry": {"type": "Point", "coordinates": [2.15, 41.37]}},
            {"type": "Feature", "properties": {"name": "B"},
             "geometry": {"type": "MultiPoint", "coordinates": [[2.16, 41.38], [2.17, 41.39]]}}]}
        return json.dumps(mutated(base, rnd, value), allow_nan=True)
    if kind == "csv":
        rows = ["name,lon,lat", "A,2.15,41.37", "B,2.16,41.38"]
        i = rnd.randrange(len(rows))
        cells = rows[i].split(",")
        cells[rnd.randrange(len(cells))] = value if isinstance(value, str) else str(value)
        rows[i] = ",".join(cells)
        return "\n".join(rows)
    shown = str(value).replace('"', "")
    if kind == "kml":
        return (f'<kml xmlns="http://www.opengis.net/kml/2.2"><Document><Placemark><name>{shown}</name><Point>'
                f'<coordinates>{shown if rnd.random() < 0.5 else "2.15,41.37"}</coordinates></Point></Placemark>'
                f"</Document></kml>")
    return f'<gpx><wpt lat="{shown if rnd.random() < 0.5 else 41.3}" lon="2.1"><name>{shown}</name></wpt></gpx>'


def throw(seed, pages):
    """One generated request at one route, as the server makes it: the body through :func:`api.parse_body`,
    the answer through the JSON the server writes. Only the program's own errors may come out."""
    rnd = random.Random(seed)
    value, route = junk(rnd), rnd.choice(ROUTES)

    def send(function, body, *arguments):
        try:
            body = api.parse_body(json.dumps(body, allow_nan=True).encode("ascii"))
            answer = function(*arguments, body)
            if not isinstance(answer, tuple):
                json.dumps(answer, ensure_ascii=False, allow_nan=False).encode("utf-8")
        except (ProblemError, SolveError):
            pass

    if route.startswith("layer"):
        kind = route.split("-")[1]
        send(api.layer, {"name": f"l.{kind}", "text": _layer_text(kind, rnd, value),
                         "frame": rnd.choice(["lonlat", "plane", value]),
                         "crs": rnd.choice([None, "EPSG:25831", "EPSG:5703", value])})
    elif route == "load":
        lines = rnd.choice([_EXAMPLE_TEXT, _LONLAT_TEXT]).splitlines()
        i = rnd.randrange(len(lines))
        lines[i] = lines[i].split("=")[0] + "= " + (json.dumps(value) if rnd.random() < 0.7 else str(value))
        send(api.load_file, {"name": rnd.choice(["p.toml", "p.json", str(value)[:50]]), "text": "\n".join(lines)})
    elif route in ("problem", "solve"):
        send(api.problem if route == "problem" else api.solve_page, mutated(rnd.choice(pages), rnd, value))
    elif route == "photo":
        head = rnd.choice([_HEAD, _HEAD[:rnd.randrange(len(_HEAD))], base64.b64encode(str(value).encode("utf-8", "surrogatepass")).decode()])
        send(api.photo, mutated({"name": "p.jpg", "head": head}, rnd, value) if rnd.random() < 0.5
             else {"name": "p.jpg", "head": head})
    elif route == "dem":
        body = {"name": rnd.choice(["d.tif", "N49E011.hgt", "d.zip", str(value)[:50]]),
                "data": rnd.choice([_DEM, _DEM[:rnd.randrange(len(_DEM))], _HEAD]), "frame": "lonlat",
                "landmarks": [{"id": "A", "map": [11.07, 49.45]}, {"id": "B", "map": [11.08, 49.44]}]}
        send(api.dem, mutated(body, rnd, value) if rnd.random() < 0.7 else body)
    elif route == "export":
        send(api.export, mutated(rnd.choice(pages), rnd, value), rnd.choice([*api.EXPORTS, str(value)[:50]]))
    else:
        for function in (api.layer, api.load_file, api.problem, api.solve_page, api.photo, api.dem):
            send(function, value)


def example_pages():
    """The pages the junk is thrown at: example 1 in the plane and in lon/lat, Nürnberg with its photo's EXIF
    (exif = …), and the tilted mountains' frame photo with heights."""
    from adjust.problem.exif import read_exif
    nurnberg = page_from_file((_NURNBERG / "nurnberg.toml").read_text(encoding="utf-8"), "nurnberg.toml")
    nurnberg["photo"]["exif"]["info"] = read_exif(_NURNBERG / "nurnberg.jpg").to_dict()
    tilted = page_from_file((ROOT / "examples" / "tilted_mountains.toml").read_text(encoding="utf-8"), "t.toml")
    return [page_from_file(_EXAMPLE_TEXT, "port.toml"), page_from_file(_LONLAT_TEXT, "port_lonlat.toml"), nurnberg,
            tilted]


@pytest.fixture(scope="module")
def pages():
    return example_pages()


@settings(max_examples=300, deadline=None, suppress_health_check=list(HealthCheck), derandomize=True)
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_generated_junk_at_every_route_and_reader_gets_only_the_program_s_errors(pages, seed):
    """The CI budget; `python tests/serve/test_serve_hostile.py 10000` runs 10,000 seeds (docs/usage.md)."""
    throw(seed, pages)


if __name__ == "__main__":        # the long run: python tests/serve/test_serve_hostile.py [count]
    import sys
    count = int(sys.argv[1]) if len(sys.argv) > 1 else 10_000
    known = example_pages()
    start = time.perf_counter()
    for s in range(count):
        throw(s, known)
    print(f"{count} generated requests: no error but the program's own ({time.perf_counter() - start:.0f} s)")
