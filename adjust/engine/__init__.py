"""The generic Gauss-Markov engine: parameter blocks, the model contract, the adjustment, normal equations
(dense and Schur), the result with its statistics, the inner-constraint datum and the solver backends.

Knows nothing of photos, problem files or output: imports only :mod:`adjust.errors`, numpy, scipy
(and numba, pyceres on first use).
"""
