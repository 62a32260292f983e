"""Tests and estimators on an engine result: the global test, data snooping and reliability
(:mod:`.diagnostics`), robust estimation (:mod:`.robust`), variance components (:mod:`.vce`), and
confidence ellipses (:mod:`.ellipse`).

Imports :mod:`adjust.engine` and :mod:`adjust.errors` only.
"""
