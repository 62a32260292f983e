"""The check of a solution against the photos' own GPS (their EXIF), beside the answer.

For a station X̂ with the covariance Σ of its stated region (:meth:`StationEstimate.region_scale
<adjust.output.estimates.StationEstimate.region_scale>`: σ0²·Q, or σ̂0²·Q scaled to the same χ²₂
quantile when the a-posteriori region is the larger) and a photo's GPS position G (in the problem's
plane) with the isotropic σ, δ = G − X̂ is tested three ways at the confidence p of the solution's
ellipses (k² = χ²₂(p)):

* inside the solution's stated region: δᵀ Σ⁻¹ δ ≤ k²;
* inside the GPS's circle: |δ|² / σ² ≤ k²;
* together: δᵀ (Σ + σ² I)⁻¹ δ ≤ k², the test of the difference of two independent estimates
  (Niemeier 2008, *Ausgleichungsrechnung*, §7.3 — the congruence test of two epochs).

When the GPS is a prior of the solution (``gps_prior_sigma_m``) the two are not independent: the
report says so.
"""

from __future__ import annotations

import numpy as np

from adjust.models.geometry import compass_bearing
from adjust.stats.ellipse import confidence_scale

__all__ = ["gps_checks"]


def gps_checks(solution):
    """``{station id: check}`` for each station one of whose photos has an EXIF GPS (the first such photo)."""
    problem = solution.problem
    checks = {}
    for photo in problem.photos:
        use = photo.exif
        if use is None or not use.info.has_gps or photo.station in checks or photo.station not in solution.stations:
            continue
        station = solution.stations[photo.station]
        base = {"photo": photo.id, "lon_deg": use.info.lon, "lat_deg": use.info.lat, "gps_sigma_m": use.gps_sigma_m,
                "gps_sigma_source": use.gps_sigma_source, "prior": use.prior, "confidence": station.confidence}
        georeference = problem.georeference
        if georeference is None:
            checks[photo.station] = {**base, "distance_m": None,
                                     "note": f"photo {photo.id} has an EXIF GPS, but the problem is in a plane "
                                             f"(no lonlat, no crs): not compared"}
            continue
        gps = georeference.from_wgs84([[use.info.lon, use.info.lat]])[0]
        k = float(georeference.scale(gps)[0])        # plane metres → metres on the ground: / k
        delta = gps - station.xy
        k2 = confidence_scale(station.confidence) ** 2
        sigma2 = (k * use.gps_sigma_m) ** 2
        covariance = station.covariance * station.region_scale[0] ** 2 / k2     # the stated region's Σ
        solution_d2 = float(delta @ np.linalg.solve(covariance, delta))
        combined_d2 = float(delta @ np.linalg.solve(covariance + sigma2 * np.eye(2), delta))
        checks[photo.station] = {
            **base, "distance_m": float(np.hypot(*delta) / k),
            "bearing_deg": compass_bearing(np.arctan2(delta[1], delta[0]), georeference.convergence_deg(station.xy)),
            "inside_solution_ellipse": solution_d2 <= k2, "inside_gps_circle": float(delta @ delta) / sigma2 <= k2,
            "consistent": combined_d2 <= k2, "mahalanobis2_combined": combined_d2, "chi2_quantile": k2}
    return checks
