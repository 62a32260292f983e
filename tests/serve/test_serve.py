"""adjust serve's HTTP API: the token, the caps, no traversal, and a solve equal to adjust.solve (adjust/serve)."""

from __future__ import annotations

import hashlib
import http.client
import json
import os
import re
import subprocess
import sys

import numpy as np
import pytest
from pyproj import Transformer

import adjust
from adjust.output.pick import level_u
from adjust.serve.document import page_from_file
from adjust.serve.layers import read_layer
from adjust.serve.server import MAX_BODY
from serve_helpers import EXAMPLE, example_page, request, running_server

from adjust.errors import ProblemError


def _made_by(text):
    """A report or KML without its record of the run (the date, the input's hash: the page's input is its own
    problem file, not the example's)."""
    text = re.sub(r"made by .*?(\n|</description>)", r"made by …\1", text)
    return re.sub(r"<ExtendedData>.*?</ExtendedData>", "<ExtendedData/>", text)


@pytest.fixture(scope="module")
def server():
    with running_server() as s:
        yield s


# ------------------------------------------------------------------ security
def test_every_request_without_the_token_is_refused(server):
    for method, path in (("GET", "/"), ("GET", "/static/app.js"), ("GET", "/api/config"), ("POST", "/api/solve")):
        status, _, body = request(server, method, path, body={} if method == "POST" else None, token=False)
        assert status == 403, path
        assert b"token" in body.lower()
    status, _, _ = request(server, "GET", "/?token=wrong", token=False)
    assert status == 403


def test_the_page_with_the_token_sets_a_cookie_for_its_files_but_not_for_the_api(server):
    status, headers, body = request(server, "GET", f"/?token={server.token}", token=False)
    assert status == 200 and b"leaflet.js" in body
    cookie = headers["Set-Cookie"].split(";")[0]
    assert "SameSite=Strict" in headers["Set-Cookie"] and "HttpOnly" in headers["Set-Cookie"]
    assert headers["Referrer-Policy"] == "strict-origin-when-cross-origin" and "script-src 'self'" in headers["Content-Security-Policy"]
    status, _, _ = request(server, "GET", "/static/app.js", headers={"Cookie": cookie}, token=False)
    assert status == 200
    # a cookie is what another site's page could make the browser send: the API wants the header
    status, _, _ = request(server, "POST", "/api/solve", body=example_page(), headers={"Cookie": cookie}, token=False)
    assert status == 403


def test_a_foreign_host_header_is_refused(server):
    status, _, _ = request(server, "GET", "/api/config", headers={"Host": f"evil.example:{server.server_port}"})
    assert status == 403
    status, _, _ = request(server, "GET", "/api/config", headers={"Host": f"localhost:{server.server_port}"})
    assert status == 200


def test_it_listens_on_the_loopback_only(server):
    assert server.server_address[0] == "127.0.0.1"


@pytest.mark.parametrize("path", ["/static/../server.py", "/static/%2e%2e/server.py", "/static/leaflet/../../api.py",
                                  "/static//etc/passwd", "/static/../../../../etc/passwd", "/static/",
                                  "/static/leaflet/", "/api/../server.py", "/static/nonexistent.js"])
def test_no_file_outside_the_static_folder_is_served(server, path):
    status, _, body = request(server, "GET", path)
    assert status == 404
    assert b"root:" not in body and b"import" not in body


def test_static_files_are_served(server):
    for path, media in (("/static/leaflet/leaflet.js", "text/javascript"), ("/static/app.css", "text/css"),
                        ("/static/leaflet/images/marker-icon.png", "image/png")):
        status, headers, body = request(server, "GET", path)
        assert status == 200 and headers["Content-Type"].startswith(media) and body


def test_a_body_over_the_cap_is_refused_before_it_is_read(server):
    connection = http.client.HTTPConnection("127.0.0.1", server.server_port, timeout=30)
    connection.putrequest("POST", "/api/solve")
    connection.putheader("X-Adjust-Token", server.token)
    connection.putheader("Content-Length", str(MAX_BODY + 1))
    connection.endheaders()
    connection.send(b"{")           # the rest never comes: the server must answer without it
    response = connection.getresponse()
    assert response.status == 413 and b"at most" in response.read()
    connection.close()
    status, _, _ = request(server, "POST", "/api/solve", body=b"x" * 10,
                           headers={"Content-Length": "ten"})
    assert status == 400        # a Content-Length that is no count of bytes is a bad request (RFC 9110 §8.6)


def test_a_body_that_is_no_json_is_a_bad_request(server):
    status, _, body = request(server, "POST", "/api/solve", body=b"\xff\xfe not json")
    assert status == 400 and b"JSON" in body


# ---------------------------------------------------------------------- solve
def test_solve_equals_adjust_solve_of_the_example(server):
    status, _, body = request(server, "POST", "/api/solve", body=example_page())
    assert status == 200
    page = json.loads(body)
    direct = adjust.solve(adjust.load(EXAMPLE)).to_dict()
    st, ref = page["result"]["stations"]["mirador"], direct["stations"]["mirador"]
    np.testing.assert_array_equal(st["xy"], ref["xy"])
    np.testing.assert_array_equal(st["cov"], ref["cov"])
    assert page["result"]["observations"] == direct["observations"]
    # drawn: the station, its four… (r = 0: two) ellipses, five rays, in plane x, y
    kinds = [f["properties"]["kind"] for f in page["features"]["features"]]
    assert kinds.count("station") == 1 and kinds.count("ray") == 5 \
        and kinds.count("ellipse_1sigma") == kinds.count("ellipse_95") == 1
    station = next(f for f in page["features"]["features"] if f["properties"]["kind"] == "station")
    np.testing.assert_allclose(station["geometry"]["coordinates"], ref["xy"], atol=1e-9)
    assert [row["id"] for row in page["image"]] == list("ABCDE")
    assert _made_by(page["summary"]) == _made_by(adjust.solve(adjust.load(EXAMPLE)).summary()
                                                 .replace(str(EXAMPLE), "page.toml"))
    assert page["result"]["made_by"]["program"] == direct["made_by"]["program"]


def test_the_exported_problem_file_solves_the_same_with_the_cli(server, tmp_path):
    status, headers, body = request(server, "POST", "/api/export/toml", body=example_page())
    assert status == 200 and 'filename="page.toml"' in headers["Content-Disposition"]
    (tmp_path / "page.toml").write_bytes(body)
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "page.toml", "--format", "json"],
                         cwd=tmp_path, capture_output=True, text=True, check=True)
    _, _, solved = request(server, "POST", "/api/solve", body=example_page())
    assert json.loads(run.stdout)["stations"] == json.loads(solved)["result"]["stations"]
    # the page's result records the hash of the very file its export writes
    assert json.loads(solved)["result"]["source_sha256"] == hashlib.sha256(body).hexdigest() \
        == json.loads(run.stdout)["source_sha256"]


def test_errors_are_the_cli_s_one_line(server, tmp_path):
    page = example_page()
    page["landmarks"] = page["landmarks"][:2]
    status, _, body = request(server, "POST", "/api/solve", body=page)
    error = json.loads(body)
    _, _, text = request(server, "POST", "/api/export/toml", body=page)
    (tmp_path / "page.toml").write_bytes(text)
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "page.toml"], cwd=tmp_path,
                         capture_output=True, text=True)
    assert (status, error["exit_status"]) == ({2: 400, 3: 422}[run.returncode], run.returncode)
    assert error["error"] == run.stderr.strip() and "\n" not in error["error"]
    page["landmarks"][0]["map"] = ["x", 1]
    status, _, body = request(server, "POST", "/api/solve", body=page)
    assert status == 400 and json.loads(body)["error"].startswith("adjust: error: page.toml: landmarks[0].map[0]")


def test_clicks_are_levelled_as_adjust_pick_does(server):
    page = example_page()
    horizon = [[10.0, 200.0], [1090.0, 219.0]]
    page["photo"].update(size=[1100, 400], horizon=horizon)
    picks = [[66.0, 150.0], [216.0, 80.0], [401.0, 300.0], [757.0, 20.0], [1044.0, 390.0]]
    for lm, pick in zip(page["landmarks"], picks):
        lm["pick"] = pick
    status, _, body = request(server, "POST", "/api/problem", body=page)
    out = json.loads(body)
    expected, tilt = level_u(picks, horizon, (1100, 400))
    assert status == 200 and out["tilt_deg"] == pytest.approx(tilt)
    np.testing.assert_allclose(list(out["u"].values()), expected, atol=5e-4)    # u kept to 0.001 px
    assert "tilt +1.008 deg" in out["toml"]


def test_landmarks_without_a_pair_are_left_out_and_named(server):
    page = example_page()
    page["landmarks"].append({"id": "F", "name": "", "map": None, "sigma": 3.0, "pick": [5.0, 5.0], "u": None})
    page["photo"]["size"] = [1100, 400]
    out = json.loads(request(server, "POST", "/api/problem", body=page)[2])
    assert out["left_out"] == ["F: no map position"] and "F" not in out["u"]


# -------------------------------------------------------------------- exports
def test_geojson_kml_and_report_exports(server, repo_root):
    page = example_page(repo_root / "examples/barcelona_port_lonlat.toml", frame="lonlat")
    direct = adjust.solve(adjust.load(repo_root / "examples/barcelona_port_lonlat.toml"))
    status, _, body = request(server, "POST", "/api/export/geojson", body=page)
    assert status == 200
    assert json.loads(body)["features"] == adjust.output.geojson.to_geojson(direct)["features"]
    status, _, body = request(server, "POST", "/api/export/kml", body=page)
    assert status == 200
    assert _made_by(body.decode()) == _made_by(adjust.output.kml.to_kml(direct).replace(direct.problem.source,
                                                                                       "page.toml"))
    status, headers, body = request(server, "POST", "/api/export/html", body=page)
    assert status == 200 and headers["Content-Type"].startswith("text/html")
    assert b"data:image/svg+xml;base64," in body and b"@media print" in body
    # a plane problem has no place on the Earth: the CLI's --geojson message
    status, _, body = request(server, "POST", "/api/export/geojson", body=example_page())
    assert status == 400 and "needs geographic coordinates" in json.loads(body)["error"]
    status, _, _ = request(server, "POST", "/api/export/pdf", body=example_page())
    assert status == 400


def test_a_problem_file_loads_back_into_the_page(server, repo_root):
    for name, frame in (("barcelona_port.toml", "plane"), ("barcelona_port_lonlat.toml", "lonlat")):
        text = (repo_root / "examples" / name).read_text()
        status, _, body = request(server, "POST", "/api/load", body={"name": name, "text": text})
        page = json.loads(body)["page"]
        assert status == 200 and page["frame"] == frame
        assert page == {**example_page(repo_root / "examples" / name, frame), "photo": page["photo"]}
    status, _, body = request(server, "POST", "/api/load", body={"name": "x.toml", "text": "landmarks = 3"})
    assert status == 400 and json.loads(body)["error"].startswith("adjust: error: x.toml:")


def test_the_page_refuses_files_it_cannot_edit(repo_root):
    """A survey network and a problem naming its DEM file: edited in a text editor (the page names the field)."""
    for name, message in (("monoplot/valley.toml", "valley.toml: dem: a problem read here may not name a file"),
                          ("intersection_ghilani_15_4.toml", "text editor")):
        text = (repo_root / "examples" / name).read_text()
        with pytest.raises(ProblemError, match=message):
            page_from_file(text, name)


# --------------------------------------------------------------------- layers
def test_layers_give_named_candidates_in_the_page_s_frame():
    geojson = json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "Colom"}, "geometry": {"type": "Point", "coordinates": [2.1776, 41.3758]}},
        {"type": "Feature", "properties": {}, "geometry": {"type": "LineString", "coordinates": [[2, 41], [2.1, 41.1]]}}]})
    out = read_layer(geojson, "a.geojson")
    assert out["candidates"] == [{"name": "Colom", "map": [2.1776, 41.3758]}] and out["geojson"]["features"]
    # the header says which column is which: lat first is not swapped
    out = read_layer("name,lat,lon\nColom,41.3758,2.1776\n", "b.csv")
    assert out["candidates"] == [{"name": "Colom", "map": [2.1776, 41.3758]}]
    out = read_layer("id,x,y\nA,-2691,-1631\n", "c.csv", frame="plane")
    assert out["candidates"] == [{"name": "A", "map": [-2691.0, -1631.0]}]
    x, y = Transformer.from_crs("EPSG:4326", "EPSG:25831", always_xy=True).transform(2.1776, 41.3758)
    out = read_layer(f"name,x,y\nColom,{x!r},{y!r}\n", "d.csv", crs="EPSG:25831")
    np.testing.assert_allclose(out["candidates"][0]["map"], [2.1776, 41.3758], atol=1e-9)
    kml = ("<kml xmlns='http://www.opengis.net/kml/2.2'><Document><Placemark><name>Colom</name>"
           "<Point><coordinates>2.1776,41.3758,0</coordinates></Point></Placemark></Document></kml>")
    assert read_layer(kml, "e.kml")["candidates"] == [{"name": "Colom", "map": [2.1776, 41.3758]}]
    gpx = "<gpx><wpt lat='41.3758' lon='2.1776'><name>Colom</name></wpt></gpx>"
    assert read_layer(gpx, "f.gpx")["candidates"] == [{"name": "Colom", "map": [2.1776, 41.3758]}]


@pytest.mark.parametrize("text, name, frame, message", [
    ("x,y\n1,2\n", "a.csv", "lonlat", "give the layer's CRS"),
    ("lon,lat\n2,41\n", "a.csv", "plane", "plane map"),
    ("lon,lat\n200,41\n", "a.csv", "lonlat", "not a WGS 84 position"),
    ("lon,lat\n2,nan\n", "a.csv", "lonlat", "finite"),
    ("a,b\n1,2\n", "a.csv", "lonlat", "needs columns"),
    ("{", "a.geojson", "lonlat", "invalid GeoJSON"),
    ("<kml>", "a.kml", "lonlat", "invalid XML"),
    ("", "a.shp", "lonlat", "a layer must be"),
])
def test_hostile_layers_are_refused_in_one_line(text, name, frame, message):
    with pytest.raises(ProblemError, match=message):
        read_layer(text, name, frame)


def test_the_serve_command_prints_its_url_and_refuses_a_bad_port(tmp_path):
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "serve", "--port", "70000"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and run.stderr.strip() == "adjust: error: --port: expected 0 to 65535, got 70000"
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "serve", "--tiles", "ftp://x/{z}"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 2 and "--tiles" in run.stderr
    child = subprocess.Popen([sys.executable, "-m", "adjust.cli", "serve", "--port", "0", "--tiles", "none"],
                             cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                             env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        line = child.stdout.readline()
        assert line.startswith("adjust serve: open http://127.0.0.1:") and "?token=" in line
        url = line.split()[-1]
        port = int(url.split(":")[2].split("/")[0])
        connection = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        connection.request("GET", url.split(f":{port}", 1)[1])
        assert connection.getresponse().status == 200
        connection.close()
    finally:
        child.terminate()
        child.wait(30)


def _cli_stations(folder, name):
    import subprocess
    import sys
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", name, "--json", "-"], cwd=folder,
                         capture_output=True, text=True, check=True)
    return json.loads(run.stdout)["stations"]


def test_a_problem_naming_its_photo_is_solved_with_the_photo_s_exif_as_the_cli_solves_it(server, repo_root):
    """examples/nurnberg/nurnberg.toml (exif = "nurnberg.jpg"): loaded, the page asks for the photo; its first MiB
    read by /api/photo gives the EXIF of adjust exif; with it the page's station is the CLI's beside the photo."""
    from adjust.problem.exif import read_exif
    from adjust.problem.inputs import HEAD_BYTES
    import base64
    folder = repo_root / "examples" / "nurnberg"
    status, _, body = request(server, "POST", "/api/load",
                              body={"name": "nurnberg.toml", "text": (folder / "nurnberg.toml").read_text()})
    assert status == 200
    page = json.loads(body)["page"]
    assert page["photo"]["exif"] == {"name": "nurnberg.jpg", "info": None} and page["frame"] == "lonlat"
    status, _, body = request(server, "POST", "/api/problem", body=page)
    assert "choose the photo nurnberg.jpg on the page" in json.loads(body)["error"]
    head = (folder / "nurnberg.jpg").read_bytes()[:HEAD_BYTES]
    status, _, body = request(server, "POST", "/api/photo",
                              body={"name": "nurnberg.jpg", "head": base64.b64encode(head).decode()})
    exif = json.loads(body)["exif"]
    assert status == 200 and exif == {**read_exif(folder / "nurnberg.jpg").to_dict(), "path": "nurnberg.jpg"}
    page["photo"]["exif"]["info"] = exif
    status, _, body = request(server, "POST", "/api/solve", body=page)
    assert status == 200, body
    solved = json.loads(body)
    assert 'exif = "nurnberg.jpg"' in solved["toml"]
    cli = _cli_stations(folder, "nurnberg.toml")["photographer"]
    station = solved["result"]["stations"]["photographer"]
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli["cov"], rtol=1e-9)
    status, _, body = request(server, "POST", "/api/photo", body={"name": "x.jpg", "head": "§§"})
    assert status == 400 and "x.jpg: head: expected base64" in json.loads(body)["error"]


def test_a_frame_photo_with_heights_loads_and_solves_on_the_page_as_the_cli_solves_it(server, repo_root):
    """examples/tilted_mountains.toml: a frame photo (u, v, distortion) of ten summits with heights and σ_z."""
    folder = repo_root / "examples"
    status, _, body = request(server, "POST", "/api/load",
                              body={"name": "tilted_mountains.toml", "text": (folder / "tilted_mountains.toml").read_text()})
    assert status == 200
    page = json.loads(body)["page"]
    assert page["photo"]["camera"] == "frame" and page["photo"]["distortion"] is True
    assert all(lm["z"] is not None and lm["v"] is not None for lm in page["landmarks"])
    status, _, body = request(server, "POST", "/api/solve", body=page)
    assert status == 200, body
    solved = json.loads(body)
    (sid, station), = solved["result"]["stations"].items()
    cli = _cli_stations(folder, "tilted_mountains.toml")[sid]
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli["cov"], rtol=1e-9)
    # clicked on the page instead: (u, v) = (column, H − row) of a photo 3000 × 2000 px
    clicked = {**page, "photo": {**page["photo"], "size": [3000, 2000]},
               "landmarks": [{**lm, "pick": [lm["u"], 2000 - lm["v"]], "u": None, "v": None} for lm in page["landmarks"]]}
    status, _, body = request(server, "POST", "/api/problem", body=clicked)
    out = json.loads(body)
    assert out["error"] is None and out["toml"].split("\n", 1)[1] == solved["toml"].split("\n", 1)[1]


def test_two_photos_of_one_station_load_and_solve_on_the_page_as_the_cli_solves_them(server, repo_root):
    """examples/two_photos_one_station.toml: the first photo shown, the second among the page's others with each
    landmark's u on it; the page's station is the CLI's, and the file it writes has both photos again."""
    folder = repo_root / "examples"
    text = (folder / "two_photos_one_station.toml").read_text()
    status, _, body = request(server, "POST", "/api/load", body={"name": "two.toml", "text": text})
    assert status == 200, body
    page = json.loads(body)["page"]
    assert len(page["others"]) == 1 and page["others"][0]["station"] == page["photo"]["station"]
    second = page["others"][0]["id"]
    assert any(second in lm["photos"] for lm in page["landmarks"])
    status, _, body = request(server, "POST", "/api/solve", body=page)
    assert status == 200, body
    solved = json.loads(body)
    assert solved["toml"].count("[[photos]]") == 2
    (sid, station), = solved["result"]["stations"].items()
    cli = _cli_stations(folder, "two_photos_one_station.toml")[sid]
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli["cov"], rtol=1e-9)


def test_a_dem_the_user_chooses_gives_the_landmarks_the_heights_dem_gives_a_problem_file(server, repo_root):
    """The Nürnberg SRTM crop sent as bytes: each landmark's height is the one Terrain.heights_at reads from the
    file (the reader of dem = …), σ the SRTM one; a plane map, bad base64 and a file that is no DEM are refused."""
    import base64
    from adjust.problem.dem import DEM_SIGMA_M, read_dem
    path = repo_root / "tests" / "data" / "dem_nurnberg_srtm3_N49E011.tif"
    page = json.loads(request(server, "POST", "/api/load", body={
        "name": "n.toml", "text": (repo_root / "examples" / "nurnberg" / "nurnberg.toml").read_text()})[2])["page"]
    body = {"name": path.name, "data": base64.b64encode(path.read_bytes()).decode(), "frame": "lonlat",
            "landmarks": [{"id": lm["id"], "map": lm["map"]} for lm in page["landmarks"]]
            + [{"id": "far", "map": [2.0, 41.0]}]}
    status, _, answer = request(server, "POST", "/api/dem", body=body)
    out = json.loads(answer)
    assert status == 200 and out["sigma_m"] == DEM_SIGMA_M and out["crs"] == "EPSG:4326"
    expected = read_dem(path).heights_at([lm["map"] for lm in page["landmarks"]])
    assert [out["heights"][lm["id"]] for lm in page["landmarks"]] == expected.tolist()
    assert out["heights"]["far"] is None and 300 < expected.min() < expected.max() < 330
    for change, message in (({"frame": "plane"}, "a DEM needs the lon/lat map"), ({"data": "§"}, "expected base64"),
                            ({"data": base64.b64encode(b"no raster").decode()}, "cannot read the DEM")):
        status, _, answer = request(server, "POST", "/api/dem", body={**body, **change})
        assert status == 400 and message in json.loads(answer)["error"], answer


def test_a_problem_in_a_projected_crs_opens_on_the_lon_lat_map_and_keeps_its_coordinates(server, repo_root):
    """examples/barcelona_port_utm.toml (crs = "EPSG:25831"): the page draws its landmarks in lon/lat, writes the
    file's own E/N back (the station is the CLI's to 1e-9 m), and a landmark moved on the map is written in the CRS
    (its lon/lat taken to E/N by PROJ, to 0.1 mm)."""
    from pyproj import Transformer
    folder = repo_root / "examples"
    text = (folder / "barcelona_port_utm.toml").read_text()
    status, _, body = request(server, "POST", "/api/load", body={"name": "utm.toml", "text": text})
    assert status == 200, body
    page = json.loads(body)["page"]
    assert page["crs"] == "EPSG:25831" and page["frame"] == "lonlat"
    assert 2.1 < page["landmarks"][0]["map"][0] < 2.2 and page["landmarks"][0]["map_crs"] == [431243.383, 4580801.936]
    status, _, body = request(server, "POST", "/api/solve", body=page)
    solved = json.loads(body)
    assert 'crs = "EPSG:25831"' in solved["toml"] and "431243.383" in solved["toml"]
    (sid, station), = solved["result"]["stations"].items()
    cli = _cli_stations(folder, "barcelona_port_utm.toml")[sid]
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    moved = json.loads(json.dumps(page))
    moved["landmarks"][0]["map"] = [2.1777, 41.3758]
    del moved["landmarks"][0]["map_crs"]
    status, _, body = request(server, "POST", "/api/problem", body=moved)
    expected = Transformer.from_crs("EPSG:4326", "EPSG:25831", always_xy=True).transform(2.1777, 41.3758)
    assert f"{round(expected[0], 4)}" in json.loads(body)["toml"]
    status, _, body = request(server, "POST", "/api/problem", body={**page, "crs": "EPSG:5703"})
    assert status == 400 and "crs:" in json.loads(body)["error"]
