"""A position pasted on the page: decimal degrees, degrees-minutes-seconds, or a map's link.

Accepted (latitude first unless the text says which is which, as people and map sites write them):

* decimal: ``49.45764, 11.07686`` (lat, lon, a comma, semicolon or slash between), with hemisphere
  letters in either order (``11.07686 E, 49.45764 N``), signs for S and W;
* degrees, minutes, seconds: ``49°27'27.5"N 11°04'36.7"E`` (° ' " or ′ ″, or d m s; minutes and
  seconds optional, decimals anywhere), ``N 49° 27.458' E 11° 4.612'``;
* links: OpenStreetMap (``#map=17/49.45764/11.07686`` or ``?mlat=…&mlon=…``), Google Maps
  (``@49.45764,11.07686,17z`` or ``?q=49.45764,11.07686``), ``geo:49.45764,11.07686`` (RFC 5870).

:func:`parse_position` returns (lon, lat) or raises ProblemError saying what it could not read.
"""

from __future__ import annotations

import math
import re

from adjust.errors import ProblemError

__all__ = ["parse_position", "MAX_TEXT"]

#: the longest text read as a position
MAX_TEXT = 2000

_NUMBER = r"[-+]?\d+(?:\.\d+)?"
_LINKS = (
    re.compile(r"#map=\d+(?:\.\d+)?/(" + _NUMBER + r")/(" + _NUMBER + r")"),                  # OSM: lat/lon
    re.compile(r"[?&]mlat=(" + _NUMBER + r")&mlon=(" + _NUMBER + r")"),                       # OSM marker
    re.compile(r"@(" + _NUMBER + r"),(" + _NUMBER + r")(?:,[\d.]+[zm])?"),                    # Google @lat,lon,17z
    re.compile(r"[?&](?:q|query|ll)=(" + _NUMBER + r"),\s*(" + _NUMBER + r")"),               # ?q=lat,lon
    re.compile(r"^geo:(" + _NUMBER + r"),(" + _NUMBER + r")"),                                # RFC 5870
)
def _float(text):
    return float(text)


def _checked(lat, lon, text):
    if not (math.isfinite(lat) and math.isfinite(lon) and -90 <= lat <= 90 and -180 <= lon <= 180):
        raise ProblemError(f"position {text[:80]!r}: lat {lat:g}, lon {lon:g} is not on the Earth "
                           f"(latitude in [-90, 90], longitude in [-180, 180])")
    return lon, lat


def _chunks(text):
    """The text cut into its two angles: at the hemisphere letters (before or after their numbers), else at a
    comma, semicolon or slash; each (its text, the letter or None)."""
    letters = list(re.finditer(r"(?<![A-Za-z])[NSEWnsew](?![A-Za-z])", text))
    if letters:
        if len(letters) != 2:
            raise ProblemError(f"position {text[:80]!r}: expected one N/S and one E/W, got {len(letters)} letters")
        first = text[:letters[0].start()].strip()
        if not re.search(r"\d", first):                           # letters before their numbers: N 49 … E 11 …
            parts = [text[letters[0].end():letters[1].start()], text[letters[1].end():]]
        else:                                                      # after: 49 … N 11 … E
            parts = [text[:letters[0].start()], text[letters[0].end():letters[1].start()]]
            if text[letters[1].end():].strip(" ,;"):
                raise ProblemError(f"position {text[:80]!r}: text after the second hemisphere letter")
        return [(parts[0], letters[0].group().upper()), (parts[1], letters[1].group().upper())]
    parts = re.split(r"[,;/]", text) if re.search(r"[,;/]", text) else \
        text.split() if re.fullmatch(r"\s*[-+]?\d+(?:\.\d+)?\s+[-+]?\d+(?:\.\d+)?\s*", text) else None
    if parts is None or len(parts) != 2:
        raise ProblemError(f"position {text[:80]!r}: expected two angles (lat, lon) separated by a comma, or "
                           f"with N/S and E/W")
    return [(parts[0], None), (parts[1], None)]


def _angle(chunk, text):
    """Degrees of one angle's text: d, d m or d m s (° ' \" or ′ ″ or spaces), decimals in the last, a sign."""
    chunk = chunk.strip(" \t,;/")
    numbers = re.findall(r"\d+(?:\.\d+)?", chunk)
    if not 1 <= len(numbers) <= 3 or re.search(r"[^\d\s.°º'′’\"″”+\-dmsDMS]", chunk):
        raise ProblemError(f"position {text[:80]!r}: cannot read {chunk.strip()[:40]!r} as an angle")
    values = [float(v) for v in numbers]
    if any(v != int(v) for v in values[:-1]) or any(v >= 60 for v in values[1:]):
        raise ProblemError(f"position {text[:80]!r}: {chunk.strip()[:40]!r}: only the last of degrees, minutes, "
                           f"seconds has decimals, and minutes and seconds are below 60")
    degrees = sum(v / 60 ** i for i, v in enumerate(values))
    return -degrees if chunk.strip().startswith("-") else degrees


def parse_position(text):
    """(lon, lat) [°] of a pasted position (module docstring); ProblemError naming what cannot be read."""
    if not isinstance(text, str) or not text.strip():
        raise ProblemError("position: paste a position (lat, lon), degrees-minutes-seconds or a map link")
    text = text.strip()
    if len(text) > MAX_TEXT:
        raise ProblemError(f"position: at most {MAX_TEXT} characters")
    for pattern in _LINKS:
        match = pattern.search(text)
        if match:
            return _checked(_float(match.group(1)), _float(match.group(2)), text)
    (first, ha), (second, hb) = _chunks(text)
    a, b = _angle(first, text), _angle(second, text)
    if ha in ("E", "W") and hb in ("N", "S"):
        (a, ha), (b, hb) = (b, hb), (a, ha)               # longitude given first
    if ha in ("E", "W") or hb in ("N", "S"):
        raise ProblemError(f"position {text[:80]!r}: both angles on one axis (N/S and E/W)")
    if (ha or hb) and (a < 0 or b < 0):
        raise ProblemError(f"position {text[:80]!r}: a sign and a hemisphere letter together")
    lat = -a if ha == "S" else a
    lon = -b if hb == "W" else b
    return _checked(lat, lon, text)
