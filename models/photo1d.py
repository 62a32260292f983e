"""A photograph in a (near-)vertical plane as a one-dimensional camera.

The horizontal image coordinate of a landmark is (issue 2; the 1-D form of the
collinearity equations, Casella 2013 eq. 1, for a vertical image plane)::

    u = u0 + c · tan(κ − θ),      θ = atan2(y_L − y_S, x_L − x_S)

with θ the direction from the station S to the landmark L and κ that of the
optical axis, both counter-clockwise from +x (east); c > 0 is the principal
distance and u0 the principal point, both in the units of u.  u grows to the
right as the photographer sees the scene.  Written without angles,
with a = (cos κ, sin κ) and d = L − S::

    tan(κ − θ) = (d ∧ a) / (a · d).

The *projective* camera has κ, c and u0 unknown (≥ 5 landmarks, the article's
setting); the *calibrated* camera knows c and u0 (≥ 3 landmarks).  They are the
same model with the interior block free or fixed.
"""

from __future__ import annotations

import numpy as np

from adjust.engine.model import Model

from .geometry import wedge

__all__ = ["HorizontalPhoto"]


class HorizontalPhoto(Model):
    """Image coordinates u of ``n`` landmarks in one photo.

    Parameter blocks, in order: ``station`` (x, y) [m], ``orientation`` (κ)
    [rad], ``interior`` (c, u0) [image units], then one block (x, y) [m] per
    landmark, in the order of the observations.
    """

    kind = "image coordinate"

    def __init__(self, n_landmarks):
        self.n_landmarks = int(n_landmarks)

    def _geometry(self, station, orientation, landmarks):
        kappa = orientation[0]
        axis = np.array([np.cos(kappa), np.sin(kappa)])
        d = np.vstack(landmarks) - station          # (n, 2): S → L
        along = d @ axis                            # a·d = ρ cos(κ − θ)
        across = wedge(d, axis)                     # d∧a = ρ sin(κ − θ)
        return d, along, across

    def predict(self, station, orientation, interior, *landmarks):
        c, u0 = interior
        _, along, across = self._geometry(station, orientation, landmarks)
        return u0 + c * across / along

    def evaluate(self, station, orientation, interior, *landmarks):
        c, u0 = interior
        d, along, across = self._geometry(station, orientation, landmarks)
        tangent = across / along
        secant2 = 1.0 + tangent ** 2
        rho2 = np.einsum("ij,ij->i", d, d)
        # ∂u/∂θ = −c sec²(κ−θ);  ∂θ/∂L = (−d_y, d_x)/ρ²,  ∂θ/∂S = −∂θ/∂L
        dtheta_dl = np.column_stack([-d[:, 1], d[:, 0]]) / rho2[:, None]
        du_dl = (-c * secant2)[:, None] * dtheta_dl
        n = len(landmarks)
        jacobians = [-du_dl,                                            # station
                     (c * secant2)[:, None],                            # κ
                     np.column_stack([tangent, np.ones(n)])]            # c, u0
        for i in range(n):
            block = np.zeros((n, 2))
            block[i] = du_dl[i]
            jacobians.append(block)
        return u0 + c * tangent, jacobians

