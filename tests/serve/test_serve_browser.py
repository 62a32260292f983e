"""adjust serve and the HTML report in a real headless Chromium (Debian's chromium + chromedriver, via selenium).

The browser pairs example 1 (examples/barcelona_port.toml) on the page: a synthetic photo 1100 px wide
whose column c is the article's photo unit u = c (example 1 gives u only; the photo is shown at 1:1,
so a click at column c reads u = c), the landmarks picked from a CSV layer of named candidates
(x, y in map metres, L.CRS.Simple), then solves; the station and its covariance must equal those of
``adjust solve examples/barcelona_port.toml --json``.  ADJUST_WRITE_SCREENSHOTS=1 writes the
screenshots into docs/figures/ (otherwise into a temporary folder).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

import numpy as np
import pytest

from serve_helpers import EXAMPLE, ROOT, running_server
from helpers import need, need_program

CHROMIUM, DRIVER = Path("/usr/bin/chromium"), Path("/usr/bin/chromedriver")
WIDTH, HEIGHT = 1100, 420        # the photo [px]; u of example 1 runs from 66 to 1044


@pytest.fixture(scope="module")
def browser():
    need_program(CHROMIUM.exists() and DRIVER.exists(),
                 "Debian's chromium and chromium-driver (/usr/bin/chromium, /usr/bin/chromedriver)")
    webdriver = need("selenium.webdriver")
    from selenium.webdriver.chrome.service import Service
    profile = tempfile.mkdtemp(prefix="adjust-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 f"--user-data-dir={profile}", "--window-size=2400,1500", "--force-device-scale-factor=1"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(str(DRIVER)), options=options)
    driver.set_page_load_timeout(60)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture
def shots(tmp_path):
    """Where screenshots go: docs/figures/ with ADJUST_WRITE_SCREENSHOTS=1, else the test's temporary folder."""
    return ROOT / "docs" / "figures" if os.environ.get("ADJUST_WRITE_SCREENSHOTS") == "1" else tmp_path


def synthetic_photo(path, u):
    """A skyline photo: sky, sea, hills and a dark vertical at each landmark's u (column = u)."""
    from PIL import Image, ImageDraw
    image = Image.new("RGB", (WIDTH, HEIGHT), (170, 200, 230))
    draw = ImageDraw.Draw(image)
    draw.rectangle([0, 260, WIDTH, HEIGHT], fill=(40, 90, 140))
    hills = [(0, 260)] + [(x, 250 - 40 * np.sin(x / 130.0) ** 2) for x in range(0, WIDTH + 1, 20)] + [(WIDTH, 260)]
    draw.polygon(hills, fill=(120, 130, 110))
    for ident, column in u.items():
        draw.rectangle([column - 2, 120, column + 2, 262], fill=(60, 50, 40))
        draw.text((column + 5, 110), ident, fill=(0, 0, 0))
    image.save(path)


def wait_for(driver, script, timeout=60):
    """Wait until ``script`` returns true; on a time-out, say what the page's status line shows."""
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.support.ui import WebDriverWait
    try:
        return WebDriverWait(driver, timeout).until(lambda d: d.execute_script(script))
    except TimeoutException:
        shown = driver.execute_script("return document.getElementById('status')?.textContent")
        raise AssertionError(f"timed out on {script!r}; the page says {shown!r}") from None


def choose_file(driver, element_id, path):
    element = driver.find_element("id", element_id)
    driver.execute_script("arguments[0].hidden = false;", element)
    element.send_keys(str(path))
    driver.execute_script("arguments[0].hidden = true;", element)


def test_pairing_example_1_on_the_page_gives_the_cli_s_station(browser, tmp_path, shots):
    from selenium.webdriver.common.action_chains import ActionChains
    data = tomllib.loads(EXAMPLE.read_text(encoding="utf-8"))
    u = data["photos"][0]["u"]
    synthetic_photo(tmp_path / "port.png", u)
    rows = ["id,name,x,y"] + [f"{lm['id']},\"{lm['name']}\",{lm['xy'][0]},{lm['xy'][1]}" for lm in data["landmarks"]]
    (tmp_path / "landmarks.csv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        from selenium.webdriver.support.ui import Select
        Select(browser.find_element("id", "frame")).select_by_value("plane")    # example 1 is in map metres
        for element_id, value in (("sigma-u", "2"), ("sigma-map", "3")):
            field = browser.find_element("id", element_id)
            field.clear()
            field.send_keys(value)
        choose_file(browser, "photo-file", tmp_path / "port.png")
        wait_for(browser, "return document.getElementById('photo').naturalWidth > 0")
        choose_file(browser, "layer-file", tmp_path / "landmarks.csv")
        wait_for(browser, "return document.querySelectorAll('path.candidate').length === 5")
        photo, the_map = browser.find_element("id", "photo"), browser.find_element("id", "map")
        assert browser.execute_script("return arguments[0].getBoundingClientRect().width", photo) == WIDTH
        for n, lm in enumerate(data["landmarks"]):
            ActionChains(browser).move_to_element_with_offset(
                photo, int(u[lm["id"]] - WIDTH / 2), int(200 - HEIGHT / 2)).click().perform()
            point = browser.execute_script("const p = window.adjustMap.latLngToContainerPoint(L.latLng(arguments[1],"
                                           " arguments[0])); return [p.x, p.y];", *lm["xy"])
            size = the_map.size
            ActionChains(browser).move_to_element_with_offset(
                the_map, int(round(point[0] - size["width"] / 2)), int(round(point[1] - size["height"] / 2))
            ).click().perform()
            wait_for(browser, f"return document.querySelectorAll('#landmarks tbody tr:not(.pending)').length === {n + 1}")
            if n == 2:
                browser.save_screenshot(str(shots / "serve_pairing.png"))
        table = browser.execute_script(
            "return Array.from(document.querySelectorAll('#landmarks tbody tr')).map(r => "
            "[r.querySelector('[name=id]').value, r.querySelector('[name=name]').value, "
            "Number(r.querySelector('[name=u]').value)])")
        assert table == [[lm["id"], lm["name"], u[lm["id"]]] for lm in data["landmarks"]]
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
        assert browser.find_element("id", "status").get_attribute("class") == "ok"
        # r = 0: the caveat is shown above the map and the photo, as the answer has it
        caveats = browser.execute_script("return Array.from(document.querySelectorAll('#caveats li'))"
                                         ".map(li => li.textContent)")
        (answer,) = page["result"]["answer"]["stations"].values()
        assert caveats == answer["caveats"] and len(caveats) == 1
        assert caveats[0].startswith("redundancy r = 0") and browser.find_element("id", "caveats").is_displayed()
        assert len(browser.find_elements("css selector", "#overlay line.predicted")) == 5
        browser.save_screenshot(str(shots / "serve_solved.png"))
    subprocess.run([sys.executable, "-m", "adjust.cli", "solve", str(EXAMPLE), "--json", "cli.json", "--quiet"],
                         cwd=tmp_path, capture_output=True, text=True, check=True)
    cli = json.loads((tmp_path / "cli.json").read_text())["stations"]["mirador"]
    (station,) = page["result"]["stations"].values()
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli["cov"], rtol=1e-9)
    assert page["toml"].count("[[landmarks]]") == 5


def test_the_html_report_renders_with_its_map(browser, tmp_path, shots):
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", str(EXAMPLE), "--format", "html"],
                         cwd=tmp_path, capture_output=True, text=True, check=True)
    (tmp_path / "report.html").write_text(run.stdout, encoding="utf-8")
    browser.set_window_size(1100, 1400)
    try:
        browser.get((tmp_path / "report.html").as_uri())
        wait_for(browser, "const i = document.querySelector('figure img'); return i && i.complete && i.naturalWidth > 0")
        figure = browser.execute_script("const i = document.querySelector('figure img'); "
                                        "return [i.naturalWidth, i.getBoundingClientRect().width]")
        width = browser.execute_script("return [document.documentElement.scrollWidth, window.innerWidth]")
        heading = browser.find_element("css selector", "h1").text
        cells = [td.text for td in browser.find_elements("css selector", "td")]
        browser.save_screenshot(str(shots / "report_html.png"))
    finally:
        browser.set_window_size(2400, 1500)
    assert figure[0] > 100 and 300 < figure[1] <= 1100
    assert width[0] <= width[1]                 # no horizontal scrolling at 1100 px
    assert heading.startswith("adjust — Example 1")
    assert "mirador" in cells and "global test" in cells


def test_names_from_a_layer_are_shown_as_text_never_as_markup(browser, tmp_path):
    """A CSV layer whose candidate names are HTML: the tooltips show the names literally (Leaflet would put a
    string in as HTML — an <img onerror>, a link, a form on the page); nothing of them becomes an element."""
    names = ['<img src=x onerror="window.pwned=1">', '<a href="javascript:alert(1)">link</a>', "<b>bold</b> & co"]
    rows = ["name,x,y"] + [f"\"{n.replace(chr(34), chr(34) * 2)}\",{100 * i},{50 * i}" for i, n in enumerate(names)]
    (tmp_path / "layer.csv").write_text("\n".join(rows) + "\n", encoding="utf-8")
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        from selenium.webdriver.support.ui import Select
        Select(browser.find_element("id", "frame")).select_by_value("plane")
        choose_file(browser, "layer-file", tmp_path / "layer.csv")
        wait_for(browser, f"return document.querySelectorAll('path.candidate').length === {len(names)}")
        browser.execute_script("window.adjustMap.eachLayer(l => { if (l.getTooltip && l.getTooltip()) l.openTooltip(); });")
        wait_for(browser, f"return document.querySelectorAll('.leaflet-tooltip').length === {len(names)}")
        shown = browser.execute_script("return Array.from(document.querySelectorAll('.leaflet-tooltip'))"
                                       ".map(t => t.textContent)")
        assert sorted(shown) == sorted(names)
        assert browser.execute_script("return document.querySelectorAll('.leaflet-tooltip *:not(span)').length") == 0
        assert browser.execute_script("return window.pwned === undefined")


def test_tile_requests_carry_the_page_s_origin_and_never_its_token(browser):
    """OpenStreetMap's tile servers refuse a request without a Referer; the page's URL holds its token. A local
    tile server records what the browser sends: the origin alone."""
    import http.server
    import threading
    import time
    seen = []

    class Tiles(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            seen.append(self.headers.get("Referer"))
            self.send_response(404)
            self.send_header("Content-Length", "0")
            self.end_headers()

        def log_message(self, *args):
            pass

    tiles = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Tiles)
    threading.Thread(target=tiles.serve_forever, daemon=True).start()
    try:
        url = f"http://127.0.0.1:{tiles.server_port}/{{z}}/{{x}}/{{y}}.png"
        with running_server(tiles=url) as server:
            browser.get(server.url)
            wait_for(browser, "return document.body.dataset.ready === 'yes'")
            from selenium.webdriver.support.ui import Select
            Select(browser.find_element("id", "frame")).select_by_value("lonlat")      # the map with tiles
            wait_for(browser, "return document.querySelectorAll('img.leaflet-tile').length > 0")
            deadline = time.monotonic() + 20
            while not seen and time.monotonic() < deadline:
                time.sleep(0.1)
            policy = browser.execute_script("return document.querySelector('img.leaflet-tile').referrerPolicy")
        assert policy == "strict-origin-when-cross-origin"
        assert seen and all(r == f"http://127.0.0.1:{server.server_port}/" for r in seen), seen
    finally:
        tiles.shutdown()
        tiles.server_close()


def viewport_click(driver, x, y):
    """A left click at viewport pixel (x, y), as the mouse gives it."""
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    actions = ActionBuilder(driver)
    actions.pointer_action.move_to_location(int(round(x)), int(round(y)))
    actions.pointer_action.click()
    actions.perform()


def photo_screen_point(driver, column, row):
    """Where the photo's full-resolution pixel (column, row) is on the screen now (zoomed and panned)."""
    return driver.execute_script("const i = document.getElementById('photo'), r = i.getBoundingClientRect(); "
                                 "return [r.left + arguments[0] * r.width / i.naturalWidth, "
                                 "r.top + arguments[1] * r.height / i.naturalHeight];", column, row)


def test_pairing_the_real_nurnberg_photo_at_full_zoom_and_a_reload_keeps_the_session(browser, tmp_path):
    """The real 4032 × 3024 Nürnberg photo: fitted to its panel one screen pixel is 3.4 photo pixels; zoomed
    32× about each landmark (the + key, the pointer on it), the click lands within 0.5 photo pixel of the
    case's own pixel. Paired with the six candidates of a GeoJSON layer in lon/lat and solved, the page's
    station equals adjust solve of the problem file the page made; a reload restores every pair, the
    photo and its zoom; undo and redo walk the pairs back and forth."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.actions.action_builder import ActionBuilder
    from selenium.webdriver.support.ui import Select
    case = json.loads((ROOT / "examples" / "real_photos" / "cases" / "nurnberg.json").read_text())
    layer = {"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": f"L{i + 1}"}, "geometry": {"type": "Point", "coordinates": [lon, lat]}}
        for i, (lat, lon) in enumerate(case["latlngs"])]}
    (tmp_path / "towers.geojson").write_text(json.dumps(layer))
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        Select(browser.find_element("id", "frame")).select_by_value("lonlat")
        choose_file(browser, "photo-file", ROOT / "examples" / "nurnberg" / "nurnberg.jpg")
        wait_for(browser, "return document.getElementById('photo').naturalWidth === 4032")
        choose_file(browser, "layer-file", tmp_path / "towers.geojson")
        wait_for(browser, "return document.querySelectorAll('path.candidate').length === 6")
        labels = browser.execute_script("return Array.from(document.querySelectorAll('.candidate-label'))"
                                        ".map(t => t.textContent)")
        assert sorted(labels) == [f"L{i + 1}" for i in range(6)]            # the names on the map, not on hover
        fitted = browser.execute_script("const i = document.getElementById('photo'); "
                                        "return i.naturalWidth / i.getBoundingClientRect().width")
        assert fitted > 3                                        # a click at this scale could be 3 px off
        for n, (column, row) in enumerate(case["projections"]):
            ActionChains(browser).send_keys("0").perform()            # fitted again
            x, y = photo_screen_point(browser, column, row)
            point = ActionBuilder(browser)
            point.pointer_action.move_to_location(int(round(x)), int(round(y)))
            point.perform()
            for _ in range(5):
                ActionChains(browser).send_keys("+").perform()
            zoom = browser.execute_script("return document.getElementById('zoom-info').textContent")
            assert zoom.startswith("zoom 32×"), zoom
            viewport_click(browser, *photo_screen_point(browser, column, row))
            wait_for(browser, f"return document.querySelectorAll('#landmarks tbody tr').length === {n + 1}")
            pick = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session'))"
                                          ".state.landmarks[arguments[0]].pick", n)
            assert abs(pick[0] - column) <= 0.5 and abs(pick[1] - row) <= 0.5, (n, pick, column, row)
            target = browser.execute_script(
                "const p = window.adjustMap.latLngToContainerPoint(L.latLng(arguments[0], arguments[1])); "
                "const r = document.getElementById('map').getBoundingClientRect(); return [r.left + p.x, r.top + p.y];",
                *case["latlngs"][n])
            viewport_click(browser, *target)
            wait_for(browser, f"return document.querySelectorAll('#landmarks tbody tr:not(.pending)').length === {n + 1}")
        names = browser.execute_script("return Array.from(document.querySelectorAll('#landmarks [name=name]'))"
                                       ".map(i => i.value)")
        assert names == [f"L{i + 1}" for i in range(6)]
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
        before = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session'))")
        browser.refresh()
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        wait_for(browser, "return document.getElementById('photo').naturalWidth === 4032")
        after = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session'))")
        assert after["state"] == before["state"] and after["view"] == before["view"]
        assert browser.find_element("id", "status").text.startswith("restored the session of")
        assert len(browser.find_elements("css selector", "#landmarks tbody tr:not(.pending)")) == 6
        browser.find_element("id", "undo").click()               # the last pair undone, then redone
        wait_for(browser, "return document.querySelectorAll('#landmarks tbody tr:not(.pending)').length === 5")
        browser.find_element("id", "redo").click()
        wait_for(browser, "return document.querySelectorAll('#landmarks tbody tr:not(.pending)').length === 6")
        browser.find_element("id", "new").click()                 # forgets the session: an empty page
        wait_for(browser, "return document.body.dataset.ready === 'yes' && "
                          "document.querySelectorAll('#landmarks tbody tr').length === 0")
    (tmp_path / "page.toml").write_text(page["toml"], encoding="utf-8")
    subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "page.toml", "--json", "cli.json", "--quiet"],
                   cwd=tmp_path, capture_output=True, text=True, check=True)
    cli = json.loads((tmp_path / "cli.json").read_text())["stations"]
    (sid, station), = page["result"]["stations"].items()
    np.testing.assert_allclose(station["xy"], cli[sid]["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli[sid]["cov"], rtol=1e-9)


def open_nurnberg(driver, server, when_asked=lambda: None):
    """A fresh page opens examples/nurnberg/nurnberg.toml, which asks for its photo (``when_asked`` then checks
    the page), and is given it; returns when the problem uses the photo's EXIF."""
    folder = ROOT / "examples" / "nurnberg"
    driver.get(server.url)
    wait_for(driver, "return document.body.dataset.ready === 'yes'")
    choose_file(driver, "problem-file", folder / "nurnberg.toml")
    wait_for(driver, "return document.getElementById('status').textContent.includes('choose the photo nurnberg.jpg')")
    when_asked()
    choose_file(driver, "photo-file", folder / "nurnberg.jpg")
    wait_for(driver, "return document.getElementById('exif-line').textContent.includes('used by the problem')")


def test_a_problem_naming_its_photo_opens_asks_for_the_photo_and_solves_as_the_cli(browser, tmp_path):
    """examples/nurnberg/nurnberg.toml (exif = "nurnberg.jpg") opened on the page: the page asks for the photo;
    chosen, its EXIF (read by the server from its first MiB) is shown and used, the GPS and its direction are
    drawn on the map, and the page's station equals adjust solve of the file beside the photo."""
    folder = ROOT / "examples" / "nurnberg"

    def asked():
        assert len(browser.find_elements("css selector", "#landmarks tbody tr")) == 6
        assert browser.find_element("id", "exif-line").text.startswith("the problem names the photo nurnberg.jpg")
    with running_server() as server:
        open_nurnberg(browser, server, asked)
        line = browser.find_element("id", "exif-line").text
        assert "4032 × 3024 px" in line and "GPS 49.457561, 11.077008" in line and "direction 206.0° T" in line
        assert browser.execute_script("return document.querySelectorAll('path.exif-gps, path.exif-direction').length") == 2
        assert browser.find_element("id", "use-exif").is_selected()
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
        answer = page["result"]["answer"]["stations"]["photographer"]
        assert browser.find_element("id", "status").text == (      # the answer, in lon/lat and the stated region
            f"solved: station photographer at lat {answer['lat_deg']:.6f}°, lon {answer['lon_deg']:.6f}°; 95% region "
            f"{answer['ellipse']['semi_major_m']:.1f} m × {answer['ellipse']['semi_minor_m']:.1f} m")
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", "nurnberg.toml", "--json", "-"], cwd=folder,
                         capture_output=True, text=True, check=True)
    cli = json.loads(run.stdout)["stations"]["photographer"]
    station = page["result"]["stations"]["photographer"]
    assert 'exif = "nurnberg.jpg"' in page["toml"]
    np.testing.assert_allclose(station["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(station["cov"], cli["cov"], rtol=1e-9)


def test_a_frame_photo_with_heights_opens_and_solves_on_the_page(browser, tmp_path):
    """examples/tilted_mountains.toml: a frame photo (u, v, distortion) of ten summits with heights; the table shows
    v, z and σz, the solve draws each adjusted (u, v) as a cross, and the station is the CLI's."""
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        choose_file(browser, "problem-file", EXAMPLE.parent / "tilted_mountains.toml")
        wait_for(browser, "return document.getElementById('status').textContent.includes('u, v come from the file')")
        assert browser.find_element("id", "camera").get_attribute("value") == "frame"
        z = browser.execute_script("return Array.from(document.querySelectorAll('#landmarks [name=z]'))"
                                   ".map(i => Number(i.value))")
        assert z[0] == 1824.8 and browser.find_element("css selector", "#landmarks [name=v]").is_displayed()
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", str(EXAMPLE.parent / "tilted_mountains.toml"),
                          "--json", "-"], capture_output=True, text=True, check=True)
    cli = json.loads(run.stdout)["stations"]
    (sid, station), = page["result"]["stations"].items()
    np.testing.assert_allclose(station["xy"], cli[sid]["xy"], rtol=0, atol=1e-9)
    assert sum(1 for row in page["image"] if row["axis"] == "v") == 10


def test_a_photo_s_gps_opens_the_map_there_and_a_pasted_position_places_the_landmark(browser):
    """A new session is in lon/lat; the Nürnberg photo's EXIF GPS moves the map to it; a landmark clicked on the
    photo takes a position pasted as degrees-minutes-seconds (the Sebalduskirche's towers, approximately)."""
    from selenium.webdriver.common.keys import Keys
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        assert browser.find_element("id", "frame").get_attribute("value") == "lonlat"
        choose_file(browser, "photo-file", ROOT / "examples" / "nurnberg" / "nurnberg.jpg")
        wait_for(browser, "return window.adjustMap.getZoom() === 15")
        centre = browser.execute_script("const c = window.adjustMap.getCenter(); return [c.lat, c.lng]")
        assert abs(centre[0] - 49.457561) < 1e-5 and abs(centre[1] - 11.077008) < 1e-5
        photo = browser.find_element("id", "photo")
        from selenium.webdriver.common.action_chains import ActionChains
        ActionChains(browser).move_to_element(photo).click().perform()
        wait_for(browser, "return document.querySelectorAll('#landmarks tbody tr.pending').length === 1")
        field = browser.find_element("id", "goto")
        field.send_keys("49°27'19.4\"N 11°04'34.2\"E", Keys.ENTER)
        wait_for(browser, "return document.querySelectorAll('#landmarks tbody tr:not(.pending)').length === 1")
        position = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session'))"
                                          ".state.landmarks[0].map")
    assert position == pytest.approx([11 + 4 / 60 + 34.2 / 3600, 49 + 27 / 60 + 19.4 / 3600], abs=1e-9)


def test_the_basemap_switcher_changes_the_tile_server(browser):
    """adjust serve --tiles A --tiles B: the page draws A's tiles, switched to B it asks B, switched to none it
    draws no tiles; the Content-Security-Policy lets both through."""
    import http.server
    import threading
    import time
    seen = {"a": 0, "b": 0}

    def handler(name):
        class Tiles(http.server.BaseHTTPRequestHandler):
            def do_GET(self):
                seen[name] += 1
                self.send_response(404)
                self.send_header("Content-Length", "0")
                self.end_headers()

            def log_message(self, *args):
                pass
        return Tiles

    servers = {n: http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler(n)) for n in seen}
    for s in servers.values():
        threading.Thread(target=s.serve_forever, daemon=True).start()
    try:
        urls = [f"http://127.0.0.1:{servers[n].server_port}/{n}/{{z}}/{{x}}/{{y}}.png" for n in ("a", "b")]
        with running_server(tiles=urls) as server:
            browser.get(server.url)
            wait_for(browser, "return document.body.dataset.ready === 'yes'")
            wait_for(browser, "return document.querySelectorAll('img.leaflet-tile').length > 0")
            options = browser.execute_script("return Array.from(document.getElementById('basemap').options)"
                                             ".map(o => o.textContent)")
            assert options == [f"127.0.0.1:{servers['a'].server_port}", f"127.0.0.1:{servers['b'].server_port}",
                               "none"]
            from selenium.webdriver.support.ui import Select
            before = dict(seen)
            Select(browser.find_element("id", "basemap")).select_by_index(1)
            deadline = time.monotonic() + 20
            while seen["b"] == before["b"] and time.monotonic() < deadline:
                time.sleep(0.1)
            sources = browser.execute_script("return Array.from(document.querySelectorAll('img.leaflet-tile'))"
                                             ".map(i => i.src)")
            assert seen["b"] > 0 and sources and all("/b/" in src for src in sources)
            Select(browser.find_element("id", "basemap")).select_by_visible_text("none")
            wait_for(browser, "return document.querySelectorAll('img.leaflet-tile').length === 0")
    finally:
        for s in servers.values():
            s.shutdown()
            s.server_close()


def test_a_session_file_moves_the_whole_work_to_a_fresh_page(browser, tmp_path):
    """The Nürnberg problem with its photo, exported as a session (the page, the photo, the undo steps); on a page
    of a new server (another origin: nothing in its storage) the session file restores the pairs, the photo and
    its EXIF, and solves to the same station."""
    browser.execute_cdp_cmd("Browser.setDownloadBehavior", {"behavior": "allow", "downloadPath": str(tmp_path)})
    from selenium.webdriver.support.ui import Select
    with running_server() as server:
        open_nurnberg(browser, server)
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        first = browser.execute_script("return window.adjustSolved")["result"]["stations"]["photographer"]
        Select(browser.find_element("id", "export-kind")).select_by_value("session")
        browser.find_element("id", "export").click()
        wait_for(browser, "return document.getElementById('status').textContent.startsWith('exported page.session.json')")
    import time
    deadline = time.monotonic() + 30
    while not (tmp_path / "page.session.json").exists() and time.monotonic() < deadline:
        time.sleep(0.1)
    session = json.loads((tmp_path / "page.session.json").read_text())
    assert session["format"] == "adjust-serve-session" and session["photo"]["data"].startswith("data:image/jpeg;base64,")
    with running_server() as server:            # a new port: a new origin, an empty storage
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        assert len(browser.find_elements("css selector", "#landmarks tbody tr")) == 0
        choose_file(browser, "problem-file", tmp_path / "page.session.json")
        wait_for(browser, "return document.getElementById('photo').naturalWidth === 4032")
        wait_for(browser, "return document.getElementById('status').textContent.includes('restored')")
        assert len(browser.find_elements("css selector", "#landmarks tbody tr:not(.pending)")) == 6
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        again = browser.execute_script("return window.adjustSolved")["result"]["stations"]["photographer"]
    np.testing.assert_allclose(again["xy"], first["xy"], rtol=0, atol=1e-9)


def click_when_settled(driver, selector, status, tries=20):
    """Click the element of ``selector`` until the page's status line starts with ``status``: found anew while
    the page redraws it (each answer of the server redraws the table), and clicked again when a redraw took
    the click (on a loaded machine the button can be replaced between Selenium's finding and its click)."""
    import time
    from selenium.common.exceptions import StaleElementReferenceException
    confirmed = f"return document.getElementById('status').textContent.startsWith({json.dumps(status)})"
    for _ in range(tries):
        try:
            driver.find_element("css selector", selector).click()
        except StaleElementReferenceException:
            time.sleep(0.1)
            continue
        try:
            wait_for(driver, confirmed, timeout=3)
            return
        except AssertionError:
            continue
    raise AssertionError(f"{selector} kept being redrawn, or its click never said {status!r}")


def test_two_photos_of_one_station_on_the_page(browser, tmp_path):
    """examples/two_photos_one_station.toml: the page lists both photos; switched to the second, the table shows
    the landmarks' u on it; a landmark placed on the second photo by a click keeps its u on the first; solved,
    the station is the CLI's."""
    from PIL import Image
    from selenium.webdriver.support.ui import Select
    folder = EXAMPLE.parent
    data = tomllib.loads((folder / "two_photos_one_station.toml").read_text(encoding="utf-8"))
    first, second = data["photos"]
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        choose_file(browser, "problem-file", folder / "two_photos_one_station.toml")
        wait_for(browser, "return document.getElementById('status').textContent.includes('12 landmark(s) loaded')")
        assert browser.execute_script("return document.getElementById('photo-select').options.length") == 2
        read_u = ("return Object.fromEntries(Array.from(document.querySelectorAll('#landmarks tbody tr'))"
                  ".map(r => [r.dataset.id, r.querySelector('[name=u]').value]))")
        shown = browser.execute_script(read_u)
        assert {k: float(v) for k, v in shown.items() if v} == first["u"]
        Select(browser.find_element("id", "photo-select")).select_by_value(second["id"])
        wait_for(browser, f"return document.getElementById('status').textContent.startsWith('photo {second['id']}')")
        shown = browser.execute_script(read_u)
        assert {k: float(v) for k, v in shown.items() if v} == second["u"]
        # an image for the second photo, and one landmark it did not see placed on it by a click
        unseen = next(k for k in first["u"] if k not in second["u"])
        width = int(max(second["u"].values()) + 200)
        Image.new("RGB", (width, 600), (150, 170, 190)).save(tmp_path / "second.png")
        choose_file(browser, "photo-file", tmp_path / "second.png")
        wait_for(browser, f"return document.getElementById('photo').naturalWidth === {width}")
        click_when_settled(browser, f"#landmarks tr[data-id='{unseen}'] button.place",      # the table redraws
                           f"click {unseen} on photo {second['id']}")
        x, y = photo_screen_point(browser, 100.0, 300.0)
        viewport_click(browser, x, y)
        wait_for(browser, f"return document.getElementById('status').textContent.startsWith('{unseen} placed')")
        u = float(browser.execute_script(f"return document.querySelector(\"#landmarks tr[data-id='{unseen}'] "
                                         f"[name=u]\").value"))
        assert abs(u - 100.0) <= 1.0
        Select(browser.find_element("id", "photo-select")).select_by_value(first["id"])
        wait_for(browser, f"return document.getElementById('status').textContent.startsWith('photo {first['id']}')")
        assert float(browser.execute_script(read_u)[unseen]) == first["u"][unseen]      # its u on the first kept
        browser.find_element("id", "undo").click()          # the switch back undone: the second photo again
        wait_for(browser, f"return document.getElementById('photo-select').value === '{second['id']}'")
        browser.find_element("id", "undo").click()          # and the placing click
        wait_for(browser, f"return document.querySelector(\"#landmarks tr[data-id='{unseen}'] [name=u]\").value === ''")
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
    assert page["toml"].count("[[photos]]") == 2
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", str(folder / "two_photos_one_station.toml"),
                          "--json", "-"], capture_output=True, text=True, check=True)
    cli = json.loads(run.stdout)["stations"]
    (sid, station), = page["result"]["stations"].items()
    np.testing.assert_allclose(station["xy"], cli[sid]["xy"], rtol=0, atol=1e-9)


def test_a_dem_chosen_on_the_page_gives_the_landmarks_their_heights(browser):
    """The Nürnberg problem and the SRTM crop chosen with DEM…: each landmark's z is the DEM's (as dem = … reads it),
    σz SRTM's; a frame photo then has its heights."""
    from adjust.problem.dem import DEM_SIGMA_M, read_dem
    path = ROOT / "tests" / "data" / "dem_nurnberg_srtm3_N49E011.tif"
    with running_server() as server:
        open_nurnberg(browser, server)
        choose_file(browser, "dem-file", path)
        wait_for(browser, "return document.getElementById('status').textContent.includes('heights of 6 landmark(s)')")
        saved = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session')).state")
    expected = read_dem(path).heights_at([lm["map"] for lm in saved["landmarks"]])
    assert [lm["z"] for lm in saved["landmarks"]] == [round(z, 2) for z in expected.tolist()]
    assert all(lm["sigma_z"] == round(DEM_SIGMA_M, 2) for lm in saved["landmarks"])


def test_a_line_drawn_on_the_photo_is_monoplotted_on_the_page_as_adjust_monoplot_places_it(browser, tmp_path):
    """The synthetic valley in lon/lat (examples/monoplot/valley_lonlat.toml), a 4000 × 3000 image, its DEM chosen
    with DEM…: a line of three vertices clicked along the road, monoplotted — the map shows the line, its three
    95 % ellipses and the footprint, and every vertex is where adjust monoplot puts the same clicks on the page's
    problem file with the same DEM (to 1e-9°)."""
    from PIL import Image
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.keys import Keys
    folder = ROOT / "examples" / "monoplot"
    Image.new("RGB", (4000, 3000), (140, 160, 150)).save(tmp_path / "view.png")
    road = json.loads((folder / "road.geojson").read_text())["features"][0]["geometry"]["coordinates"]
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        choose_file(browser, "problem-file", folder / "valley_lonlat.toml")
        wait_for(browser, "return document.getElementById('status').textContent.includes('u, v come from the file')")
        choose_file(browser, "photo-file", tmp_path / "view.png")
        wait_for(browser, "return document.getElementById('photo').naturalWidth === 4000")
        choose_file(browser, "dem-file", folder / "terrain.tif")
        wait_for(browser, "return document.getElementById('status').textContent.includes('terrain.tif')")
        field = browser.find_element("id", "sigma-dem")
        field.send_keys("1")
        browser.find_element("id", "draw").click()
        for u, v in road[::12]:                                  # three vertices: the road's first, middle, last
            viewport_click(browser, *photo_screen_point(browser, u, 3000 - v))
        wait_for(browser, "return JSON.parse(localStorage.getItem('adjust-serve-session'))"
                          ".state.features[0].pick.length === 3")
        ActionChains(browser).send_keys(Keys.ENTER).perform()
        browser.find_element("id", "monoplot").click()
        wait_for(browser, "return document.body.dataset.monoplotted === 'yes'")
        page = browser.execute_script("return window.adjustMonoplot")
        ellipses = len(browser.find_elements("css selector", "path.monoplot-ellipse"))
        saved = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session')).state")
        toml = browser.find_element("id", "toml").get_attribute("textContent")
    assert ellipses == 3
    (tmp_path / "page.toml").write_text(toml.split("\n# not solvable yet")[0], encoding="utf-8")
    drawn = {"type": "FeatureCollection", "image_size": [4000, 3000], "features": [
        {"type": "Feature", "properties": {"id": "F1"},
         "geometry": {"type": "LineString", "coordinates": [[c, 3000 - r] for c, r in saved["features"][0]["pick"]]}}]}
    (tmp_path / "drawn.geojson").write_text(json.dumps(drawn))
    subprocess.run([sys.executable, "-m", "adjust.cli", "monoplot", "page.toml", "drawn.geojson", "--dem",
                    str(folder / "terrain.tif"), "--sigma-dem", "1", "--json", "cli.json", "-q"], cwd=tmp_path,
                   capture_output=True, text=True, check=True)
    cli = json.loads((tmp_path / "cli.json").read_text())["vertices"]
    shown = [f for f in page["geojson"]["features"] if f["properties"]["kind"] == "vertex"]
    assert len(shown) == len(cli) == 3
    for vertex, row in zip(shown, cli):
        np.testing.assert_allclose(vertex["geometry"]["coordinates"], row["lonlat"], rtol=0, atol=1e-9)
        assert vertex["properties"]["semi_major_m"] == pytest.approx(row["ellipse"]["semi_major"], abs=1e-4)


def test_a_photo_added_to_the_session_can_have_its_own_station(browser):
    """'+ photo' adds photo2 at the station of the first; its station typed anew, the problem file has two
    stations' photos (the list names each photo with its station)."""
    with running_server() as server:
        browser.get(server.url)
        wait_for(browser, "return document.body.dataset.ready === 'yes'")
        browser.find_element("id", "add-photo").click()
        wait_for(browser, "return document.getElementById('photo-select').options.length === 2")
        field = browser.find_element("id", "station")
        assert field.get_attribute("value") == "station"
        field.clear()
        field.send_keys("east")
        browser.find_element("id", "title").click()              # the change takes effect when the field is left
        wait_for(browser, "return Array.from(document.getElementById('photo-select').options)"
                          ".map(o => o.textContent).join() === 'photo2 (east),photo1 (station)'")
        saved = browser.execute_script("return JSON.parse(localStorage.getItem('adjust-serve-session')).state")
    assert saved["photo"]["id"] == "photo2" and saved["photo"]["station"] == "east"
    assert saved["others"][0]["station"] == "station"


def test_a_problem_in_a_projected_crs_opens_on_the_lon_lat_map(browser):
    """examples/barcelona_port_utm.toml (EPSG:25831): its landmarks drawn on the lon/lat map, solved to the CLI's
    station (the file's own E/N kept)."""
    path = EXAMPLE.parent / "barcelona_port_utm.toml"
    with running_server() as server:
        open_problem_file(browser, server, path, "5 landmark(s) loaded")
        lon = float(browser.find_element("css selector", "#landmarks [name=x]").get_attribute("value"))
        assert 2.1 < lon < 2.2
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
    cli = cli_stations(path)
    (sid, station), = page["result"]["stations"].items()
    np.testing.assert_allclose(station["xy"], cli[sid]["xy"], rtol=0, atol=1e-9)


def open_problem_file(driver, server, path, says):
    """A fresh page of ``server`` opens the problem file ``path``; returns when its status ``says`` so."""
    driver.get(server.url)
    wait_for(driver, "return document.body.dataset.ready === 'yes'")
    choose_file(driver, "problem-file", path)
    wait_for(driver, f"return document.getElementById('status').textContent.includes({json.dumps(says)})")


def cli_stations(path):
    """The stations of ``adjust solve PATH --json -``."""
    run = subprocess.run([sys.executable, "-m", "adjust.cli", "solve", str(path), "--json", "-"], capture_output=True,
                         text=True, check=True)
    return json.loads(run.stdout)["stations"]


def test_survey_observations_of_a_problem_file_are_shown_and_solved_with_the_photo(browser):
    """examples/barcelona_port_gnss.toml: its [[positions]] GNSS fix shown on the page and solved with the photo,
    to the CLI's station."""
    path = EXAMPLE.parent / "barcelona_port_gnss.toml"
    with running_server() as server:
        open_problem_file(browser, server, path, "5 landmark(s) loaded")
        assert browser.find_element("id", "survey-box").is_displayed()
        shown = browser.find_element("id", "survey").text
        assert shown.startswith("positions: 1 entry") and "mirador" in shown
        browser.find_element("id", "solve").click()
        wait_for(browser, "return document.body.dataset.solved === 'yes'")
        page = browser.execute_script("return window.adjustSolved")
    assert "[[positions]]" in page["toml"]
    cli = cli_stations(path)["mirador"]
    np.testing.assert_allclose(page["result"]["stations"]["mirador"]["xy"], cli["xy"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(page["result"]["stations"]["mirador"]["cov"], cli["cov"], rtol=1e-9)
