"""The problem file: its data classes and validation (:mod:`.file`), its survey sections
(:mod:`.survey`), and coordinate systems (:mod:`.crs`).

Imports :mod:`adjust.engine` (parameter statuses), :mod:`adjust.models` and :mod:`adjust.errors`.
"""
