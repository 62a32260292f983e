"""One problem → an adjustment → a :class:`~adjust.location.solution.Solution`: initial values
(:mod:`.initial`), frame photos (:mod:`.frame_photos`), survey observations (:mod:`.survey`), geometric
checks (:mod:`.configuration`), the stacked starts of many stations (:mod:`.stack`), and the solver with
the closed form as a method (:mod:`.solver`).

Imports every layer below it: :mod:`adjust.output`, :mod:`adjust.kernels`, :mod:`adjust.problem`,
:mod:`adjust.stats`, :mod:`adjust.models`, :mod:`adjust.engine`, :mod:`adjust.errors`.
"""
