"""Picking the image coordinates ``u`` of a photo by clicking on it (``adjust pick``).

The article (seed 000, "Aplicació pràctica", and its error source b) measures the
horizontal position of each landmark's vertical on the photo after turning the
scanned image until the sea horizon is level ("ha calgut girar la fotografia 1°"):
a tilted base line would measure the cross-ratios in a plane that is not
horizontal.  This module does the same on screen:

1. the user clicks two points on the horizon (or any line known to be
   horizontal); its angle θ in the image is the tilt that levelling removes;
2. then clicks, for each landmark in turn, any point of its vertical;
3. key ``u`` undoes the last click, Enter or ``q`` finishes, Escape (or closing
   the window) cancels.  Clicks made while the toolbar's zoom or pan is on are
   not picks: zoom in to click precisely (the article enlarged the image).

The picked ``u`` is the abscissa of the click in the *levelled* image, in pixels
from its left edge, growing to the right (as the article's FinishingTouch units):
the image rotated by −θ about its centre c = (W/2, H/2),

    u = c_x + (p − c) · (cos θ, sin θ),

with p = (column, row) of the click (rows grow downwards, so θ > 0 is a horizon
falling to the right).  Every point of a vertical (perpendicular to the horizon)
gives the same u.  The origin of u does not matter to the adjustment: the
principal point is an unknown of the projective camera.

Images are read by Pillow with their EXIF orientation applied.  The window shows a reduced
copy (longest side :data:`DISPLAY_SIDE`) placed at full-resolution coordinates, and a click
redraws only the markers and the prompt over a saved background (matplotlib blitting:
``copy_from_bbox``, ``restore_region``, ``draw_artist``, ``blit``), not the photo:
``benchmarks/pick.py`` measures it.  Levelling is optional (``level=False``: u is the pixel
column).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from itertools import count, islice, product
from string import ascii_uppercase

import numpy as np

from adjust.errors import ProblemError
from adjust.problem.inputs import regular_file
from adjust.output.files import write_atomic

__all__ = ["PickResult", "PickSession", "default_ids", "level_u", "read_image", "display_copy", "u_table",
           "landmarks_template", "DISPLAY_SIDE"]


def default_ids():
    """A, B, …, Z, AA, AB, … — the ids asked for when none are given."""
    for length in count(1):
        for letters in product(ascii_uppercase, repeat=length):
            yield "".join(letters)


def read_image(path):
    """The image as displayed (EXIF orientation applied), an array (rows, columns[, channels]).

    Read by Pillow (``ImageOps.exif_transpose``: a portrait phone photo stored sideways opens upright);
    ProblemError naming the file if unreadable.
    """
    from PIL import Image, ImageOps, UnidentifiedImageError
    path = regular_file(path, "image file")
    try:
        with Image.open(path) as opened:
            image = ImageOps.exif_transpose(opened)
            if image.mode not in ("L", "RGB", "RGBA"):
                image = image.convert("RGBA" if "A" in image.getbands() else "RGB")
            image = np.asarray(image)
    except FileNotFoundError:
        raise ProblemError(f"{path}: no such image file") from None
    except Image.DecompressionBombError as exc:      # a declared size Pillow will not decode
        raise ProblemError(f"{path}: {exc}") from None
    except (UnidentifiedImageError, OSError, ValueError, SyntaxError) as exc:
        raise ProblemError(f"{path}: cannot read the image ({exc})") from None
    if image.ndim not in (2, 3) or min(image.shape[:2]) < 2:
        raise ProblemError(f"{path}: not an image (array of shape {image.shape})")
    return image


#: Longest side [px] of the copy drawn on screen; clicks are still read in full-resolution pixels.
DISPLAY_SIDE = 2048


def display_copy(image, side=DISPLAY_SIDE):
    """(copy, k): every k-th pixel of ``image``, k the smallest integer that brings its longest side to ``side``."""
    k = max(1, -(-max(image.shape[:2]) // side))
    return (image if k == 1 else image[::k, ::k]), k


def level_u(points, horizon, size):
    """Abscissa [px] of image points in the levelled image (rotated by −θ about its centre).

    Parameters
    ----------
    points : array_like, shape (n, 2)
        (column, row) of the clicks [px].
    horizon : array_like, shape (2, 2)
        Two points of the horizon, (column, row) [px].
    size : tuple
        (width, height) of the image [px].

    Returns
    -------
    u : ndarray, shape (n,)
        u = c_x + (p − c)·(cos θ, sin θ), θ the angle of the horizon, c the image centre.
    theta_deg : float
        θ [°], positive for a horizon falling to the right (rows grow downwards).
    """
    (x1, y1), (x2, y2) = np.asarray(horizon, dtype=float)
    if x2 < x1:    # the horizon's direction is the one pointing right, whichever point came first
        x1, y1, x2, y2 = x2, y2, x1, y1
    theta = np.arctan2(y2 - y1, x2 - x1)
    centre = np.array(size, dtype=float) / 2
    direction = np.array([np.cos(theta), np.sin(theta)])
    u = centre[0] + (np.asarray(points, dtype=float).reshape(-1, 2) - centre) @ direction
    return u, float(np.degrees(theta))


@dataclass(frozen=True)
class PickResult:
    """The picked ``u`` [px in the levelled image] by landmark id, the horizon's tilt and the image size."""

    u: dict
    tilt_deg: float
    width: int
    height: int
    source: str = ""


_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _toml_string(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _toml_key(ident):
    return ident if _BARE_KEY.match(ident) else _toml_string(ident)


def u_table(result, exif=None, levelled=True):
    """The ``u`` table in the problem-file syntax (TOML), with a comment saying how it was measured.

    ``exif`` (an :class:`adjust.problem.exif.ExifInfo`) adds ``exif = "…"`` when the photo's tags give a
    focal length or a GPS position, with what they give as a comment (to paste into ``[[photos]]``).
    """
    entries = ", ".join(f"{_toml_key(k)} = {v:.2f}" for k, v in result.u.items())
    how = (f"horizon tilted by {result.tilt_deg:+.3f} deg, levelled" if levelled else "not levelled")
    text = (f"# adjust pick {result.source}: {result.width} x {result.height} px; {how}\n"
            f"# u: pixels from the left edge of the {'levelled ' if levelled else ''}image, growing to the right\n")
    if exif is not None and (exif.principal_distance is not None or exif.has_gps):
        said = []
        if exif.principal_distance is not None:
            said.append(f"c = {exif.principal_distance:.1f} px from {exif.principal_distance_source}: "
                        f"camera = \"calibrated\" uses it")
        if exif.has_gps:
            said.append(f"GPS lat {exif.lat:.6f}, lon {exif.lon:.6f}")
        text += f"# EXIF: {'; '.join(said)}\nexif = {_toml_string(result.source)}\n"
    return text + f"u = {{ {entries} }}\n"


def landmarks_template(ids, names=None):
    """A ``[[landmarks]]`` table per id (and name) to fill in from a map: the position lines are comments."""
    names = list(names or [])
    blocks = []
    for i, ident in enumerate(ids):
        name = names[i] if i < len(names) else ""
        blocks.append(f"[[landmarks]]\nid = {_toml_string(ident)}\nname = {_toml_string(name)}\n"
                      f"# lonlat = [lon, lat]     # from a web map (it copies \"lat, lon\": then latlon = [lat, lon])\n"
                      f"sigma = 5.0               # metres on the ground: how well the map shows it\n")
    return "# adjust pick: the landmarks clicked, to complete with their map positions\n\n" + "\n".join(blocks)


class PickSession:
    """A matplotlib figure on which the user marks the horizon and then each landmark's vertical.

    Mouse button 1 on the image adds a point; key ``u`` undoes the last one; Enter or
    ``q`` finishes; Escape or closing the window cancels.  After the session,
    :attr:`result` is a :class:`PickResult` (None when cancelled or nothing was picked).

    Parameters
    ----------
    image : ndarray
        The photo, as from :func:`read_image`.
    ids : sequence of str, optional
        Landmark ids in the order they are asked for (default A, B, C, …).
    source : str
        File name written in the comment of the table.
    """

    def __init__(self, image, ids=None, source="", level=True):
        import matplotlib.pyplot as plt
        self.image = image
        self.height, self.width = image.shape[:2]
        self.ids = list(ids) if ids else None
        self.source = source
        self.level = level
        self.horizon = []          # up to two (column, row)
        self.clicks = []           # one (column, row) per landmark, in the order of the ids
        self.result = None
        self.finished = False
        self.figure, self.ax = plt.subplots(figsize=(10, 10 * self.height / max(self.width, 1) + 0.6))
        # a reduced copy on screen, placed so that data coordinates stay full-resolution pixels
        shown, k = display_copy(image)
        self.ax.imshow(shown, cmap="gray" if image.ndim == 2 else None, interpolation="antialiased",
                       extent=(-0.5, shown.shape[1] * k - 0.5, shown.shape[0] * k - 0.5, -0.5))
        self.ax.set_xlim(-0.5, self.width - 0.5)
        self.ax.set_ylim(self.height - 0.5, -0.5)
        self._artists = []         # one list of artists per click, removed on undo
        # markers and the prompt are blitted over a saved background: a click redraws them, not the photo
        self._title = self.ax.set_title("", fontsize=10, animated=True)
        self._background = None    # the photo alone, after a full draw
        self._marked = None        # the photo with the first _drawn clicks' markers
        self._drawn = 0
        canvas = self.figure.canvas
        self._connections = [canvas.mpl_connect("button_press_event", self._on_click),
                             canvas.mpl_connect("key_press_event", self._on_key),
                             canvas.mpl_connect("close_event", self._on_close),
                             canvas.mpl_connect("draw_event", self._on_draw)]
        self._prompt()

    # ------------------------------------------------------------- state
    def _id(self, i):
        if self.ids is None:
            return next(islice(default_ids(), i, None))
        return self.ids[i]

    @property
    def artists(self):
        """The markers drawn, one tuple of artists per click (undo removes the last)."""
        return tuple(tuple(artists) for artists in self._artists)

    @property
    def complete(self):
        """All the given ids are picked (never, without --ids: the user says when)."""
        return self.ids is not None and len(self.clicks) == len(self.ids)

    def _prompt(self):
        if self.level and len(self.horizon) < 2:
            text = f"click point {len(self.horizon) + 1} of 2 on the horizon (a level line)"
        elif self.complete:
            text = "all landmarks picked: Enter to write, u to undo"
        else:
            text = f"click the vertical of landmark {self._id(len(self.clicks))}   (u undo, Enter/q finish)"
        self._title.set_text(text + "   Esc cancels")
        self._refresh()

    # ----------------------------------------------------------- drawing
    def _on_draw(self, event):
        """After a full draw (the first, a zoom, a resize): keep the photo's background, draw the markers on it."""
        canvas = self.figure.canvas
        self._background = canvas.copy_from_bbox(self.figure.bbox)
        self._marked, self._drawn = None, 0
        self._draw_markers()
        self.figure.draw_artist(self._title)

    def _draw_markers(self):
        """Draw the clicks not yet in the marked background onto the canvas, and keep that background.

        A click then costs its own few artists, whatever the number before it; an undo starts again
        from the photo's background.
        """
        canvas = self.figure.canvas
        canvas.restore_region(self._background if self._marked is None else self._marked)
        for artists in self._artists[self._drawn:]:
            for artist in artists:
                self.figure.draw_artist(artist)
        if self._marked is None or self._drawn < len(self._artists):
            self._marked, self._drawn = canvas.copy_from_bbox(self.figure.bbox), len(self._artists)

    def _refresh(self):
        """The markers and the prompt over the saved background (matplotlib blitting); a full draw only once."""
        canvas = self.figure.canvas
        if self._background is None:
            canvas.draw()                      # calls _on_draw
            return
        self._draw_markers()
        self.figure.draw_artist(self._title)
        canvas.blit(self.figure.bbox)

    def _levelled(self, points):
        if not self.level:                      # no levelling: u is the pixel column
            return np.asarray(points, dtype=float).reshape(-1, 2)[:, 0], 0.0
        return level_u(points, self.horizon, (self.width, self.height))

    # ------------------------------------------------------------ events
    def _on_click(self, event):
        if self.finished or event.inaxes is not self.ax or event.button != 1 or event.xdata is None:
            return
        toolbar = getattr(self.figure.canvas, "toolbar", None)
        if toolbar is not None and getattr(toolbar, "mode", ""):   # zooming or panning to look closer
            return
        point = (float(event.xdata), float(event.ydata))
        if self.level and len(self.horizon) < 2:
            self.horizon.append(point)
            artists = self.ax.plot(*point, "c+", markersize=12, animated=True)
            if len(self.horizon) == 2:
                artists += self.ax.plot(*zip(*self.horizon), "c-", linewidth=1, animated=True)
        elif not self.complete:
            self.clicks.append(point)
            artists = self._mark_vertical(point, self._id(len(self.clicks) - 1))
        else:
            return
        self._artists.append(artists)
        self._prompt()

    def _mark_vertical(self, point, ident):
        """A line through the click, perpendicular to the horizon, and its id."""
        _, tilt = self._levelled([point])
        theta = np.radians(tilt)
        normal = np.array([-np.sin(theta), np.cos(theta)]) * max(self.width, self.height)
        p = np.array(point)
        line = np.array([p - normal, p + normal])
        artists = self.ax.plot(line[:, 0], line[:, 1], "y-", linewidth=0.8, animated=True)
        artists += self.ax.plot(*point, "yo", markersize=4, animated=True)
        artists.append(self.ax.annotate(ident, point, xytext=(4, 4), textcoords="offset points", color="yellow",
                                        animated=True))
        return artists

    def undo(self):
        """Remove the last click (a landmark's, else a horizon point)."""
        if self.clicks:
            self.clicks.pop()
        elif self.horizon:
            self.horizon.pop()
        else:
            return
        for artist in self._artists.pop():
            artist.remove()
        self._marked, self._drawn = None, 0       # the marked background held them: from the photo again
        self._prompt()

    def finish(self):
        """End the session; :attr:`result` holds the picks (None if no landmark was picked)."""
        if self.finished:
            return
        self.finished = True
        if (len(self.horizon) == 2 or not self.level) and self.clicks:
            u, tilt = self._levelled(self.clicks)
            names = [self._id(i) for i in range(len(self.clicks))]
            self.result = PickResult(dict(zip(names, (float(v) for v in u))), tilt, self.width, self.height,
                                     self.source)
        self._close()

    def cancel(self):
        """End the session without a result."""
        self.finished = True
        self.result = None
        self._close()

    def _close(self):
        import matplotlib.pyplot as plt
        for cid in self._connections:
            self.figure.canvas.mpl_disconnect(cid)
        plt.close(self.figure)

    def _on_key(self, event):
        if self.finished:
            return
        if event.key == "u":
            self.undo()
        elif event.key in ("enter", "q"):
            self.finish()
        elif event.key == "escape":
            self.cancel()

    def _on_close(self, event):
        if not self.finished:
            self.cancel()


def session_rc():
    """rcParams for the window: ``q`` finishes the session, so it must not also be matplotlib's "close"."""
    import matplotlib
    return {"keymap.quit": [k for k in matplotlib.rcParams["keymap.quit"] if k != "q"]}


def show(session):
    """Show the session's window and wait until it is finished or closed (needs an interactive backend)."""
    import matplotlib
    import matplotlib.pyplot as plt
    try:                                   # matplotlib ≥ 3.9
        from matplotlib.backends import BackendFilter, backend_registry
        interactive = backend_registry.list_builtin(BackendFilter.INTERACTIVE)
    except ImportError:                    # matplotlib 3.8
        from matplotlib.rcsetup import interactive_bk as interactive
    backend = matplotlib.get_backend()
    if backend.lower() not in {b.lower() for b in interactive}:
        session.cancel()
        raise ProblemError(no_window_reason(backend))
    with matplotlib.rc_context(session_rc()):
        plt.show(block=True)


def no_window_reason(backend, environ=None):
    """Why no window can open, in the words of the real cause: no display, or a non-interactive backend."""
    import os
    import sys
    environ = os.environ if environ is None else environ
    headless = sys.platform.startswith("linux") and not (environ.get("DISPLAY") or environ.get("WAYLAND_DISPLAY"))
    if headless:
        return (f"adjust pick needs a window, and this session has no display (DISPLAY and WAYLAND_DISPLAY are "
                f"unset, so matplotlib fell back to the backend {backend!r}): run it on a desktop, or over ssh -X")
    if environ.get("MPLBACKEND"):
        return (f"adjust pick needs a window, but MPLBACKEND={environ['MPLBACKEND']} selects the non-interactive "
                f"backend {backend!r}: unset it or set an interactive one (TkAgg, QtAgg)")
    return (f"adjust pick needs a window: matplotlib's backend is {backend!r}, which draws no window (set "
            f"MPLBACKEND to TkAgg or QtAgg, and install tkinter or PySide6)")


def pick(path, ids=None, level=True):
    """Open ``path`` for picking and return the :class:`PickResult` (None: cancelled or nothing picked)."""
    session = PickSession(read_image(path), ids, source=str(path), level=level)
    show(session)
    if not session.finished:    # the window went away without a close event
        session.cancel()
    return session.result


def write_u_table(path, result, exif=None, levelled=True):
    """Write the ``u`` table (:func:`u_table`) to ``path`` atomically."""
    write_atomic(path, u_table(result, exif, levelled))
