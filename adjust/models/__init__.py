"""Functional models of `adjust` (the subpackage ``adjust.models``: it imports the engine and the errors only).

Each model predicts its observations and their Jacobian with respect to the
parameter blocks it touches; closed forms live beside the model they solve.

* :mod:`.photo1d` — a photo as a 1-D projective (or calibrated) camera,
  ``u = u0 + c·tan(κ − θ)``;
* :mod:`.cross_ratio` — cross-ratios of image coordinates and of the pencil of
  rays from the station (González, Homes & Solsona);
* :mod:`.chasles` — the article's closed form: intersection of two Chasles
  conics and its closed-form covariance;
* :mod:`.resection` — initial values: a camera given its station, and the
  three-ray resection of a calibrated photo;
* :mod:`.collinearity`, :mod:`.tilted` — frame photos (both image coordinates);
  :mod:`.rotation` — their attitude (rotation vector, omega-phi-kappa,
  heading-pitch-roll); :mod:`.space_resection` — their closed-form starts (DLT,
  Grunert's three points).
"""

from .chasles import ChaslesSolution, chasles_conic, chasles_station, closed_form_covariance
from .cross_ratio import PencilCrossRatio, cross_ratio, image_cross_ratios
from .photo1d import HorizontalPhoto
from .resection import dlt_resection, fit_camera, fit_orientation, three_ray_resection

__all__ = ["HorizontalPhoto", "PencilCrossRatio", "cross_ratio", "image_cross_ratios",
           "chasles_conic", "chasles_station", "closed_form_covariance", "ChaslesSolution",
           "fit_camera", "fit_orientation", "dlt_resection", "three_ray_resection"]
