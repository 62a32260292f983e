"""Standard error ellipse of a 2-D position.

For a covariance Σ = [[σx², σxy], [σxy, σy²]] the semi-axes are the square
roots of its eigenvalues (the article's principal variances, seed 000 §5) and
the major axis makes the angle θ with +x, tan 2θ = 2σxy / (σx² − σy²).
"""

from __future__ import annotations

import numpy as np

__all__ = ["error_ellipse"]


def error_ellipse(covariance):
    """Semi-axes (1σ) and direction of the standard error ellipse.

    Returns
    -------
    dict
        ``semi_major``, ``semi_minor`` [units of the coordinates] and
        ``angle_deg``, the direction of the major axis, counter-clockwise from
        +x, in (−90, 90].
    """
    cov = np.asarray(covariance, dtype=float)
    eigenvalues, eigenvectors = np.linalg.eigh(cov)
    major = eigenvectors[:, 1]
    angle = float(np.degrees(np.arctan2(major[1], major[0])))
    if angle <= -90:
        angle += 180
    elif angle > 90:
        angle -= 180
    return {"semi_major": float(np.sqrt(max(eigenvalues[1], 0.0))),
            "semi_minor": float(np.sqrt(max(eigenvalues[0], 0.0))),
            "angle_deg": angle}
