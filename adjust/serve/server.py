"""``adjust serve``: the pairing page on a local HTTP server (the standard library's ThreadingHTTPServer).

Security, as Jupyter's notebook server does it:

* it binds 127.0.0.1 only, and answers only requests whose ``Host`` is that address or
  ``localhost`` (a DNS-rebinding page cannot reach it under another name);
* a random token (:func:`secrets.token_urlsafe`, 32 bytes) is in the URL printed at start; the page
  request with ``?token=…`` sets it as a ``SameSite=Strict`` cookie for the static files, and every
  API call must carry it in the ``X-Adjust-Token`` header (a custom header, which no other site's page
  can send without a CORS preflight that this server never grants).  Anything else gets 403;
* request bodies are capped (:data:`MAX_BODY`, 5 MB of text: problem files, layers); the photo stays
  in the browser: only its first MiB goes to ``/api/photo``, for its EXIF (the page refuses photos
  above :data:`MAX_PHOTO`);
* it reads no file the user did not choose in the page: the API takes file contents, never paths,
  and static files come only from the package's ``static/`` folder, by names without ``..``
  resolved inside it;
* a Content-Security-Policy lets the page load scripts only from itself and images only from
  itself, ``blob:``/``data:`` (the photo, a scanned map) and the tile server, and
  ``Referrer-Policy: strict-origin-when-cross-origin`` (and the tile layer's ``referrerPolicy``) tells the
  tile server the page's origin, as OpenStreetMap's requires, and keeps the token out of its logs.
"""

from __future__ import annotations

import json
import secrets
import sys
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

from adjust.errors import ProblemError, SolveError, exit_status, one_line
from adjust.serve import api
from adjust.serve.document import SOURCE

__all__ = ["make_server", "serve", "STATIC", "MAX_BODY", "MAX_PHOTO", "OSM_TILES", "OSM_ATTRIBUTION"]

#: the page's files (index.html, app.js, app.css, the vendored Leaflet)
STATIC = Path(str(resources.files("adjust.serve") / "static"))
#: largest request body [bytes]: problem files and layers are text
MAX_BODY = 5 * 1024 * 1024
#: largest photo the page opens [bytes] (checked in the browser; photos are never uploaded)
MAX_PHOTO = 50 * 1024 * 1024
OSM_TILES = "https://tile.openstreetmap.org/{z}/{x}/{y}.png"
OSM_ATTRIBUTION = "© <a href='https://www.openstreetmap.org/copyright'>OpenStreetMap</a> contributors"
#: the media types of the static files served
MEDIA = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
         ".css": "text/css; charset=utf-8", ".png": "image/png", ".svg": "image/svg+xml", ".txt": "text/plain"}
COOKIE = "adjust_token"
#: what the page's requests tell other sites of where they come from: the origin only (http://127.0.0.1:PORT/),
#: never the URL with its token; OpenStreetMap's tile servers refuse requests without a Referer
#: (openstreetmap/tile-attribution #146, #148, #163, #276), which "no-referrer" made of every tile
REFERRER_POLICY = "strict-origin-when-cross-origin"


def _tile_origin(tiles):
    """scheme://host of a tile URL template, for the page's Content-Security-Policy (None: no tiles)."""
    if tiles is None:
        return None
    parts = urlsplit(tiles)
    if parts.scheme not in ("http", "https") or not parts.netloc:
        raise ProblemError(f"--tiles: expected an http(s) URL template such as {OSM_TILES}, or none; got {tiles!r}")
    host = parts.netloc.replace("{s}", "*")     # Leaflet's subdomains a., b., c.
    return f"{parts.scheme}://{host}"


class Handler(BaseHTTPRequestHandler):
    """The page, its static files and the JSON API (:mod:`adjust.serve.api`)."""

    server_version = "adjust-serve"
    protocol_version = "HTTP/1.1"
    #: seconds a connection may wait for the rest of a request (a short body held a thread forever)
    timeout = 30

    # ------------------------------------------------------------- plumbing
    def log_message(self, format, *args):      # no request log on the terminal (tokens are in URLs)
        if self.server.verbose:
            sys.stderr.write("adjust serve: " + (format % args).replace(self.server.token, "…") + "\n")

    def _send(self, status, body, media="application/json", headers=()):
        data = body if isinstance(body, bytes) else body.encode("utf-8")
        self.send_response(status)
        self.send_header("Content-Type", media)
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Referrer-Policy", REFERRER_POLICY)
        self.send_header("X-Frame-Options", "DENY")
        self.send_header("Content-Security-Policy", self.server.policy)
        for key, value in headers:
            self.send_header(key, value)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(data)

    def _json(self, status, document, headers=()):
        self._send(status, json.dumps(document, ensure_ascii=False, allow_nan=False), headers=headers)

    def _refuse(self, status, message):
        self.close_connection = True
        self._json(status, {"error": f"adjust serve: {message}"})

    def _host_allowed(self):
        host = self.headers.get("Host", "")
        return host in (f"127.0.0.1:{self.server.server_port}", f"localhost:{self.server.server_port}")

    def _token(self, query, cookie=True):
        """The request's token is the server's: header, query, or (for the page's files) the cookie."""
        given = [self.headers.get("X-Adjust-Token", "")] + query.get("token", [])
        if cookie:
            for part in self.headers.get("Cookie", "").split(";"):
                key, _, value = part.strip().partition("=")
                if key == COOKIE:
                    given.append(value)
        return any(secrets.compare_digest(g.encode(), self.server.token.encode()) for g in given if g)

    # --------------------------------------------------------------- routes
    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        parts = urlsplit(self.path)
        query = parse_qs(parts.query)
        if not self._host_allowed():
            return self._refuse(HTTPStatus.FORBIDDEN, "unknown Host header")
        if not self._token(query):
            return self._refuse(HTTPStatus.FORBIDDEN, "a token is needed: open the URL printed by adjust serve")
        if parts.path in ("/", "/index.html"):
            cookie = f"{COOKIE}={self.server.token}; HttpOnly; SameSite=Strict; Path=/"
            return self._static("index.html", [("Set-Cookie", cookie)])
        if parts.path == "/api/config":
            return self._json(HTTPStatus.OK, {"tiles": self.server.tiles, "attribution": self.server.attribution,
                                              "basemaps": self.server.basemaps,
                                              "max_photo": MAX_PHOTO, "max_body": MAX_BODY,
                                              "exports": list(api.EXPORTS)})
        if parts.path.startswith("/static/"):
            return self._static(parts.path.removeprefix("/static/"))
        return self._refuse(HTTPStatus.NOT_FOUND, "no such page")

    def _static(self, name, headers=()):
        """A file of the package's static folder; 404 for anything outside it or not a served kind."""
        target = (STATIC / name).resolve()
        if ".." in name.split("/") or not target.is_relative_to(STATIC.resolve()) or not target.is_file() \
                or target.suffix not in MEDIA:
            return self._refuse(HTTPStatus.NOT_FOUND, "no such file")
        self._send(HTTPStatus.OK, target.read_bytes(), MEDIA[target.suffix], headers)

    def do_POST(self):
        parts = urlsplit(self.path)
        if not self._host_allowed():
            return self._refuse(HTTPStatus.FORBIDDEN, "unknown Host header")
        if not self._token({}, cookie=False):
            return self._refuse(HTTPStatus.FORBIDDEN, "the API needs the X-Adjust-Token header")
        length = self.headers.get("Content-Length")
        if length is None:
            return self._refuse(HTTPStatus.LENGTH_REQUIRED, "a request body needs a Content-Length")
        # ASCII digits only ("²".isdigit() is true), and few of them (int() of 5000 digits raises)
        if not (length.isascii() and length.isdigit() and len(length) <= len(str(MAX_BODY))):
            if length.isascii() and length.isdigit():
                return self._refuse(HTTPStatus.REQUEST_ENTITY_TOO_LARGE, f"request body of {length[:20]}… bytes; "
                                    f"at most {MAX_BODY} (5 MB of text)")
            return self._refuse(HTTPStatus.BAD_REQUEST, "Content-Length: expected a number of bytes")
        if int(length) > MAX_BODY:
            return self._refuse(HTTPStatus.REQUEST_ENTITY_TOO_LARGE,
                                f"request body of {int(length)} bytes; at most {MAX_BODY} (5 MB of text)")
        try:
            raw = self.rfile.read(int(length))
        except TimeoutError:
            return self._refuse(HTTPStatus.REQUEST_TIMEOUT, f"the body did not come within {self.timeout:g} s")
        if len(raw) < int(length):
            return self._refuse(HTTPStatus.BAD_REQUEST, f"the body ended after {len(raw)} of {length} bytes")
        try:
            body = api.parse_body(raw)
        except ProblemError as exc:
            return self._refuse(HTTPStatus.BAD_REQUEST, str(exc))
        routes = {"/api/problem": api.problem, "/api/solve": api.solve_page, "/api/load": api.load_file,
                  "/api/layer": api.layer, "/api/photo": api.photo, "/api/position": api.position,
                  "/api/dem": api.dem, "/api/monoplot": api.monoplot}
        try:
            if parts.path.startswith("/api/export/"):
                name, media, text = api.export(parts.path.removeprefix("/api/export/"), body)
                return self._send(HTTPStatus.OK, text, f"{media}; charset=utf-8",
                                  [("Content-Disposition", f'attachment; filename="{name}"')])
            if parts.path not in routes:
                return self._refuse(HTTPStatus.NOT_FOUND, "no such API")
            return self._json(HTTPStatus.OK, routes[parts.path](body))
        except (ProblemError, SolveError) as exc:
            status = HTTPStatus.UNPROCESSABLE_ENTITY if exit_status(exc) == 3 else HTTPStatus.BAD_REQUEST
            return self._json(status, {"error": one_line(exc, SOURCE), "exit_status": exit_status(exc)})
        except Exception as exc:     # never a traceback: the CLI's internal-error line
            return self._json(HTTPStatus.INTERNAL_SERVER_ERROR,
                              {"error": f"adjust: internal error: {type(exc).__name__}: {exc} (please report with "
                                        f"the exported problem file)", "exit_status": 1})


class Server(ThreadingHTTPServer):
    """The HTTP server with the session's token, tile URL and Content-Security-Policy."""

    daemon_threads = True

    def __init__(self, port, tiles, attribution, token, verbose=False, more_tiles=()):
        super().__init__(("127.0.0.1", port), Handler)
        self.token, self.tiles, self.attribution, self.verbose = token, tiles, attribution, verbose
        #: the page's basemap switcher: the tile servers it may use, the first the default ("none" is always there)
        self.basemaps = [{"name": urlsplit(url).netloc.replace("{s}.", ""), "url": url,
                          "attribution": attribution if url == tiles else ""}
                         for url in ([tiles] if tiles else []) + [u for u in more_tiles if u != tiles]]
        origins = " ".join(dict.fromkeys(_tile_origin(b["url"]) for b in self.basemaps))
        self.policy = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
                       f"img-src 'self' data: blob:{' ' + origins if origins else ''}; connect-src 'self'; "
                       "frame-ancestors 'none'; base-uri 'none'; form-action 'none'")

    @property
    def url(self):
        """The page's address with the token (what ``adjust serve`` prints)."""
        return f"http://127.0.0.1:{self.server_port}/?token={self.token}"


def make_server(port=8765, tiles=OSM_TILES, attribution=None, token=None, verbose=False):
    """A :class:`Server` bound to 127.0.0.1:``port`` (0: any free port), not yet serving.

    ``tiles``: a Leaflet URL template, or None for no tiles (offline: vector layers and a scanned map); or a
    list of them, the first the default, all in the page's basemap switcher (a satellite or historical map).
    """
    urls = [tiles] if tiles is None or isinstance(tiles, str) else list(tiles)
    urls = [u for u in urls if u is not None and u.lower() != "none"]
    for url in urls:
        _tile_origin(url)                       # an URL that is no http(s) template is refused before listening
    first = urls[0] if urls else None
    if attribution is None:
        attribution = OSM_ATTRIBUTION if first == OSM_TILES else ""
    try:
        return Server(port, first, attribution, token or secrets.token_urlsafe(32), verbose, urls[1:])
    except OSError as exc:
        raise ProblemError(f"--port {port}: cannot listen on 127.0.0.1 ({exc.strerror})") from None


def serve(port=8765, tiles=OSM_TILES, open_browser=False, verbose=False):
    """Serve the page until interrupted; prints its URL (with the token) on stdout."""
    server = make_server(port, tiles, verbose=verbose)
    print(f"adjust serve: open {server.url}", flush=True)
    print("adjust serve: Ctrl-C stops the server", file=sys.stderr, flush=True)
    if open_browser:
        import webbrowser
        webbrowser.open(server.url)
    try:
        server.serve_forever()
    finally:
        server.server_close()

