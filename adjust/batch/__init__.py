"""Many problems at once: :func:`~adjust.batch.many.solve_many`, the design pre-analysis
(:mod:`.design`), Monte Carlo (:mod:`.simulate`) and the Dask cluster (:mod:`.distributed`).

Imports :mod:`adjust.location` and every layer below it.
"""
