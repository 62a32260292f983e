"""What a person or another program reads: the report (:mod:`.report`), figures (:mod:`.plot`,
:mod:`.stereo_plot`), GIS export (:mod:`.geojson`, :mod:`.kml`), files written atomically (:mod:`.files`)
and the landmark picker (:mod:`.pick`).

Renders the results it is handed by their public attributes, so it sits below :mod:`adjust.location`
(whose :class:`~adjust.location.solution.Solution` calls it for ``summary()`` and ``plot()``).  Imports
:mod:`adjust.stats`, :mod:`adjust.problem`, :mod:`adjust.models`, :mod:`adjust.engine` and :mod:`adjust.errors`.
"""
