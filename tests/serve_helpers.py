"""A running ``adjust serve`` on a free port, and example 1 as the page's state (tests/test_serve*.py)."""

from __future__ import annotations

import http.client
import json
import threading
import tomllib
from contextlib import contextmanager
from pathlib import Path

from adjust.serve import make_server

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "barcelona_port.toml"


@contextmanager
def running_server(**options):
    """A :class:`adjust.serve.server.Server` on 127.0.0.1, any free port, serving in a thread."""
    server = make_server(port=0, tiles=options.pop("tiles", None), **options)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield server
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


def request(server, method, path, body=None, headers=None, token=True):
    """(status, headers, body bytes) of one request; ``token`` adds the X-Adjust-Token header."""
    connection = http.client.HTTPConnection("127.0.0.1", server.server_port, timeout=60)
    sent = dict(headers or {})
    if token:
        sent.setdefault("X-Adjust-Token", server.token)
    data = body if body is None or isinstance(body, bytes) else json.dumps(body).encode()
    try:
        connection.request(method, path, body=data, headers=sent)
        response = connection.getresponse()
        return response.status, dict(response.getheaders()), response.read()
    finally:
        connection.close()


def example_page(path=EXAMPLE, frame="plane"):
    """The page's state of an example problem, u typed (no clicks)."""
    data = tomllib.loads(Path(path).read_text(encoding="utf-8"))
    photo = data["photos"][0]
    key = "lonlat" if frame == "lonlat" else "xy"
    return {"title": data["title"], "sigma0": data["sigma0"], "frame": frame,
            "photo": {"id": photo["id"], "station": photo["station"], "camera": photo["camera"],
                      "sigma": photo["sigma"],
                      "station_name": next((st.get("name", "") for st in data.get("stations", [])
                                            if st["id"] == photo["station"]), "")},
            "landmarks": [{"id": lm["id"], "name": lm["name"], "map": lm[key], "sigma": lm["sigma"], "z": None,
                           "sigma_z": None, "pick": None, "u": photo["u"][lm["id"]], "v": None, "photos": {}}
                          for lm in data["landmarks"]], "others": [], "survey": {}}
