"""Text a problem or a layer may carry: printable characters only, and what each output makes of the rest.

A name, an id or a title read from a file ends up in a terminal, a Markdown or HTML report, a KML or SVG
file and the page. A control character there is an attack or an accident (a form feed pasted from OCR'd
catalogue text makes a KML invalid XML; ESC sequences repaint a terminal; U+202E reverses what follows), so
the readers refuse it (:func:`unprintable`, one rule), and the writers that also print text they did not
read from a problem (a file name) make it visible (:func:`visible`) or XML-safe (:func:`xml_safe`).

Refused: the C0 controls U+0000–U+001F (tab and newline included: a name is one line), DEL and the C1
controls U+007F–U+009F, the bidirectional formatting characters U+200E, U+200F, U+202A–U+202E and
U+2066–U+2069, the line and paragraph separators U+2028, U+2029, the byte-order mark U+FEFF inside a text,
lone surrogates U+D800–U+DFFF (not text: no encoding can write them) and the non-characters U+FFFE, U+FFFF.
"""

from __future__ import annotations

import re
import unicodedata

__all__ = ["unprintable", "describe", "refusal", "visible", "xml_safe", "has_lone_surrogate", "strict_json",
           "NotStrictJSON"]

_REFUSED = re.compile("[\x00-\x1f\x7f-\x9f\u200e\u200f\u2028\u2029\u202a-\u202e\u2066-\u2069\ufeff"
                      "\ud800-\udfff\ufffe\uffff]")
#: characters XML 1.0 cannot hold at all (its Char production), even escaped
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")


def unprintable(text):
    """(index, character) of the first character of ``text`` a name may not hold, or None."""
    found = _REFUSED.search(text)
    return None if found is None else (found.start(), found.group())


def describe(character):
    """``U+000C (FORM FEED (FF))``: a character named for an error message."""
    code = ord(character)
    if 0xD800 <= code <= 0xDFFF:
        return f"U+{code:04X} (a lone surrogate)"
    name = unicodedata.name(character, "").lower()
    aliases = {0x0C: "form feed", 0x1B: "escape", 0x07: "bell", 0x00: "null", 0x09: "tab", 0x0A: "line feed",
               0x0D: "carriage return"}
    return f"U+{code:04X} ({name or aliases.get(code, 'a control character')})"


def refusal(text):
    """The reason a text is refused — ``"U+000C (form feed) at character 3: a text holds printable characters
    only (…)"`` — or None when it holds none of the refused characters: the readers' one message."""
    found = unprintable(text)
    if found is None:
        return None
    return (f"{describe(found[1])} at character {found[0] + 1}: a text holds printable characters only (no control, "
            f"bidirectional-formatting or surrogate characters)")


def visible(text, keep=""):
    """``text`` for a terminal: every refused character but those in ``keep`` (a report's newlines) written as
    its escape (``\\x1b``, ``\\u202e``)."""
    return _REFUSED.sub(lambda m: m.group() if m.group() in keep else m.group().encode("unicode_escape").decode("ascii"),
                        text)


def xml_safe(text):
    """``text`` with the characters XML 1.0 cannot hold replaced by U+FFFD (escaping cannot write them)."""
    return _NOT_XML.sub("\ufffd", text)


def has_lone_surrogate(document):
    """Whether a decoded JSON document (its keys and texts, at any depth) holds a lone surrogate — which JSON's
    ``\\ud800`` escapes allow and no text can (UTF-8 cannot write it)."""
    import json
    try:
        json.dumps(document, ensure_ascii=False, allow_nan=True).encode("utf-8")
    except UnicodeEncodeError:
        return True
    return False


class NotStrictJSON(ValueError):
    """What :func:`strict_json` refuses that Python's ``json`` reads; its message is the reason."""


def strict_json(text):
    """``json.loads(text)`` as strictly as a problem file is read: no NaN or Infinity (no JSON, RFC 8259), no
    number beyond a float's range (1e400 would read as infinity), no lone surrogate in any text.

    Raises :class:`NotStrictJSON` with the reason; ``json.JSONDecodeError``, ``RecursionError`` and (an integer of
    more digits than Python converts) ``ValueError`` as ``json.loads`` does.
    """
    import json
    import math

    def constant(word):
        raise NotStrictJSON(f"{word} is no JSON number")

    def number(digits):
        value = float(digits)
        if not math.isfinite(value):
            raise NotStrictJSON(f"the number {digits[:40]} is beyond the range of a float")
        return value

    data = json.loads(text, parse_constant=constant, parse_float=number)
    if has_lone_surrogate(data):
        raise NotStrictJSON("a text holds a lone surrogate (U+D800–U+DFFF)")
    return data
