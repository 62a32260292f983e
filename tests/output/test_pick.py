"""adjust pick: the session driven headless by synthetic mouse and key events (Agg backend)."""

import sys
import tomllib

import matplotlib

matplotlib.use("Agg")

import matplotlib.image  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backend_bases import KeyEvent, MouseEvent  # noqa: E402

from adjust.output import pick  # noqa: E402
from adjust.cli import main  # noqa: E402

WIDTH, HEIGHT = 400, 300


def click(session, column, row, button=1):
    """A press of ``button`` at image point (column, row), through the canvas's callbacks."""
    x, y = session.ax.transData.transform((column, row))
    event = MouseEvent("button_press_event", session.figure.canvas, x, y, button)
    session.figure.canvas.callbacks.process("button_press_event", event)


def key(session, name):
    event = KeyEvent("key_press_event", session.figure.canvas, name, 0, 0)
    session.figure.canvas.callbacks.process("key_press_event", event)


def image_point(u, v, tilt_deg):
    """The pixel (column, row) of the levelled point (u, v): the image rotated by +θ about its centre."""
    theta = np.radians(tilt_deg)
    centre = np.array([WIDTH, HEIGHT]) / 2
    along, across = np.array([np.cos(theta), np.sin(theta)]), np.array([-np.sin(theta), np.cos(theta)])
    return centre + (u - centre[0]) * along + (v - centre[1]) * across


@pytest.fixture
def photo():
    return np.zeros((HEIGHT, WIDTH, 3))


def test_a_level_horizon_gives_the_pixel_column(photo):
    session = pick.PickSession(photo, ids=["A", "B"])
    click(session, 10, 100), click(session, 390, 100)
    click(session, 66.25, 40), click(session, 216.5, 250)
    assert session.complete
    key(session, "enter")
    # the click goes display → data through the same affine transform: exact to rounding (1e-9 px)
    assert session.result.u == pytest.approx({"A": 66.25, "B": 216.5}, abs=1e-9)
    assert session.result.tilt_deg == pytest.approx(0, abs=1e-9)


@pytest.mark.parametrize("tilt_deg", [1.0, -7.5])
def test_a_tilted_horizon_measures_u_along_the_levelled_horizontal(photo, tilt_deg):
    u_true = {"A": 66.0, "B": 216.0, "C": 301.5}
    session = pick.PickSession(photo)         # ids asked for as A, B, C
    # the horizon clicked right point first: its direction is still the one pointing right
    click(session, *image_point(350, 80, tilt_deg)), click(session, *image_point(40, 80, tilt_deg))
    for i, u in enumerate(u_true.values()):
        click(session, *image_point(u, 60 + 70 * i, tilt_deg))    # anywhere on the landmark's vertical
    key(session, "q")
    assert session.result.tilt_deg == pytest.approx(tilt_deg, abs=1e-9)
    assert session.result.u == pytest.approx(u_true, abs=1e-9)
    # the tilt is not negligible: the raw columns differ from u by (v − c_y)·sin θ, several pixels here
    raw = image_point(u_true["A"], 60, tilt_deg)[0]
    assert abs(raw - u_true["A"]) > 0.5


def test_undo_removes_the_last_click_then_the_horizon(photo):
    session = pick.PickSession(photo, ids=["A"])
    click(session, 0, 10), click(session, 399, 10)
    click(session, 123, 50)
    key(session, "u")
    assert session.clicks == [] and len(session.horizon) == 2
    key(session, "u")
    assert len(session.horizon) == 1
    click(session, 399, 20)        # a new second horizon point: tilted now
    click(session, 200, 150)       # the centre: u = c_x whatever the tilt
    click(session, 300, 150)       # ignored: every id is picked
    click(session, 250, 150, button=3)   # ignored: not button 1
    key(session, "enter")
    assert session.result.u == pytest.approx({"A": 200.0}, abs=1e-9)
    assert session.result.tilt_deg == pytest.approx(np.degrees(np.arctan2(10, 399)), abs=1e-9)


@pytest.mark.parametrize("end", ["escape", "close", "enter"])
def test_a_cancelled_or_empty_session_has_no_result(photo, end):
    session = pick.PickSession(photo)
    click(session, 0, 10), click(session, 399, 10)
    if end != "enter":          # Enter with no landmark picked: nothing to write either
        click(session, 100, 100)
    if end == "close":
        session.figure.canvas.callbacks.process("close_event", None)
    else:
        key(session, end)
    assert session.finished and session.result is None


def test_q_finishes_instead_of_closing_the_window():
    keymap = pick.session_rc()["keymap.quit"]
    assert "q" not in keymap and "q" in matplotlib.rcParams["keymap.quit"]
    assert set(keymap) == set(matplotlib.rcParams["keymap.quit"]) - {"q"}


def test_clicks_while_zooming_are_not_picks(photo):
    session = pick.PickSession(photo, ids=["A"])

    class Zooming:
        mode = "zoom rect"
    session.figure.canvas.toolbar = Zooming()
    click(session, 0, 10)
    assert session.horizon == []
    session.figure.canvas.toolbar = None
    click(session, 0, 10)
    assert len(session.horizon) == 1


def test_the_table_is_the_problem_file_syntax():
    result = pick.PickResult({"A": 66.0, "torre 2": 216.125}, 1.0, 1153, 800, "photo.jpg")
    text = pick.u_table(result)
    assert tomllib.loads(text) == {"u": {"A": 66.0, "torre 2": 216.12}}
    assert "1153 x 800 px" in text and "+1.000 deg" in text and "left edge" in text


def test_jpeg_is_read_through_pillow(tmp_path):
    from PIL import Image
    path = tmp_path / "photo.jpg"
    Image.fromarray(np.full((30, 40, 3), 128, dtype=np.uint8)).save(path)
    assert pick.read_image(path).shape == (30, 40, 3)


def run(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def drive(events):
    """A stand-in for the window: plays ``events`` on the session instead of waiting for a user."""
    def show(session):
        for kind, *args in events:
            (click if kind == "click" else key)(session, *args)
    return show


def test_cli_writes_the_table_atomically(capsys, tmp_path, monkeypatch):
    image = tmp_path / "photo.png"
    matplotlib.image.imsave(image, np.zeros((HEIGHT, WIDTH)))
    monkeypatch.setattr(pick, "show", drive([("click", 0, 150), ("click", 399, 150), ("click", 66, 20),
                                             ("click", 216, 280), ("key", "enter")]))
    out = tmp_path / "u.toml"
    status, stdout, err = run(capsys, "pick", image, "--out", out, "--ids", "P1,P2")
    assert status == 0, err
    assert tomllib.loads(out.read_text()) == {"u": {"P1": 66.0, "P2": 216.0}}
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_cli_cancelled_writes_nothing(capsys, tmp_path, monkeypatch):
    image = tmp_path / "photo.png"
    matplotlib.image.imsave(image, np.zeros((HEIGHT, WIDTH)))
    monkeypatch.setattr(pick, "show", drive([("click", 0, 150), ("click", 399, 150), ("click", 66, 20),
                                             ("key", "escape")]))
    out = tmp_path / "u.toml"
    status, _, err = run(capsys, "pick", image, "--out", out)
    assert status == 2 and err.count("\n") == 1 and "nothing written" in err
    assert not out.exists()


def test_cli_without_a_window_says_so(capsys, tmp_path):
    image = tmp_path / "photo.png"
    matplotlib.image.imsave(image, np.zeros((HEIGHT, WIDTH)))
    status, _, err = run(capsys, "pick", image, "--out", tmp_path / "u.toml")   # Agg: no window
    assert status == 2 and err.count("\n") == 1 and "backend" in err
    assert not (tmp_path / "u.toml").exists()


@pytest.mark.parametrize("content", [None, b"not an image"])
def test_cli_missing_or_unreadable_image_exits_2(capsys, tmp_path, content):
    image = tmp_path / "photo.jpg"
    if content is not None:
        image.write_bytes(content)
    status, out, err = run(capsys, "pick", image, "--out", tmp_path / "u.toml")
    assert status == 2 and out == "" and err.count("\n") == 1 and str(image) in err
    assert not (tmp_path / "u.toml").exists()


@pytest.mark.parametrize("ids", ["A,B,A", " , "])
def test_cli_refuses_repeated_or_empty_ids(capsys, tmp_path, ids):
    image = tmp_path / "photo.png"
    matplotlib.image.imsave(image, np.zeros((HEIGHT, WIDTH)))
    status, _, err = run(capsys, "pick", image, "--out", tmp_path / "u.toml", "--ids", ids)
    assert status == 2 and err.count("\n") == 1 and "--ids" in err


@pytest.mark.parametrize("environ, words", [
    ({"MPLBACKEND": "TkAgg"}, ["no display", "DISPLAY"]),                # was: "set MPLBACKEND", though it was set
    ({"DISPLAY": ":0", "MPLBACKEND": "Agg"}, ["MPLBACKEND=Agg", "unset it"]),
    ({"DISPLAY": ":0"}, ["draws no window"]),
])
def test_the_reason_for_no_window_is_the_real_one(environ, words, monkeypatch):
    monkeypatch.setattr(sys, "platform", "linux")
    message = pick.no_window_reason("agg", environ)
    for word in words:
        assert word in message


def test_a_large_photo_is_shown_reduced_and_clicks_stay_full_resolution():
    big = np.zeros((3024, 4032, 3), dtype=np.uint8)
    session = pick.PickSession(big, ids=["A"], level=False)
    shown = session.ax.images[0].get_array()
    assert max(shown.shape[:2]) <= pick.DISPLAY_SIDE
    click(session, 3001.25, 1500)
    key(session, "enter")
    assert session.result.u == pytest.approx({"A": 3001.25}, abs=1e-9) and session.result.tilt_deg == 0


def test_a_click_blits_instead_of_drawing_the_photo(photo, monkeypatch):
    session = pick.PickSession(photo, ids=["A", "B"])
    session.figure.canvas.draw()
    draws, blits = [], []
    monkeypatch.setattr(session.figure.canvas, "draw", lambda *a, **k: draws.append(1))
    monkeypatch.setattr(session.figure.canvas, "blit", lambda *a, **k: blits.append(1))
    click(session, 10, 100), click(session, 390, 100), click(session, 50, 50)
    key(session, "u")
    assert draws == [] and len(blits) == 4
    assert all(a.get_animated() for artists in session.artists for a in artists)


def test_exif_orientation_opens_a_portrait_photo_upright(tmp_path):
    from PIL import Image
    stored = np.zeros((30, 40, 3), dtype=np.uint8)
    stored[:, :5] = 255                          # a bright left edge in the stored (sideways) image
    exif = Image.Exif()
    exif[0x0112] = 6                             # "rotate 90° clockwise to display"
    Image.fromarray(stored).save(tmp_path / "p.jpg", exif=exif, quality=95)
    shown = pick.read_image(tmp_path / "p.jpg")
    assert shown.shape == (40, 30, 3)
    assert shown[:5].mean() > 200 and shown[-5:].mean() < 50     # the left edge is now the top


def test_cli_writes_a_landmarks_template_and_the_exif_line(capsys, tmp_path, monkeypatch):
    from PIL import Image
    image = tmp_path / "photo.jpg"
    exif = Image.Exif()
    exif.get_ifd(0x8769)[0xA405] = 26
    Image.fromarray(np.zeros((HEIGHT, WIDTH, 3), dtype=np.uint8)).save(image, exif=exif)
    monkeypatch.setattr(pick, "show", drive([("click", 66, 20), ("click", 216, 280), ("key", "enter")]))
    out, marks = tmp_path / "u.toml", tmp_path / "landmarks.toml"
    status, _, err = run(capsys, "pick", image, "--out", out, "--ids", "P1,P2", "--names", 'Tower, "Old" bridge',
                         "--no-level", "--landmarks", marks)
    assert status == 0, err
    table = tomllib.loads(out.read_text())
    assert table["u"] == {"P1": 66.0, "P2": 216.0} and table["exif"] == str(image)
    assert "camera = \"calibrated\" uses it" in out.read_text() and "not levelled" in out.read_text()
    template = tomllib.loads(marks.read_text())["landmarks"]
    assert [(m["id"], m["name"]) for m in template] == [("P1", "Tower"), ("P2", '"Old" bridge')]
    status, _, err = run(capsys, "pick", image, "--out", tmp_path / "v.toml", "--names", "x")
    assert status == 2 and "--names" in err


def test_incremental_blits_show_what_a_full_draw_shows(photo):
    # the markers kept in a saved background, a click adding only its own, an undo starting again from the
    # photo: after clicks, an undo and more clicks the canvas holds the pixels of one full draw of that state
    rng = np.random.default_rng(3)
    session = pick.PickSession(rng.uniform(0, 1, (HEIGHT, WIDTH, 3)), ids=list("ABCDE"))
    session.figure.canvas.draw()
    for column in (20, 380, 20, 300):       # the horizon, then A and B
        click(session, column, 100 if column in (20, 380) and len(session.horizon) < 2 else 150)
    key(session, "u")                        # B undone
    click(session, 250, 120), click(session, 120, 80)
    incremental = np.array(session.figure.canvas.buffer_rgba()).copy()
    session.figure.canvas.draw()             # the photo, then every marker and the prompt (_on_draw)
    full = np.array(session.figure.canvas.buffer_rgba())
    assert len(session.clicks) == 3 and np.array_equal(incremental, full)
