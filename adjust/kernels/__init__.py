"""Stacks of one-photo problems as arrays in and arrays out: the numpy stack (:mod:`.gauss_newton`,
:mod:`.initial`) and the compiled one (:mod:`.compiled`, numba), and the order of the start search
(:mod:`.search`).  Never a Problem object.

Imports :mod:`adjust.engine`, :mod:`adjust.models` and :mod:`adjust.errors`.
"""
