"""The stacked one-photo problems in compiled code: one problem at a time, in machine code (numba).

The arithmetic of :mod:`adjust.kernels.initial` (closed-form station, camera
fit, the start's acceptance) and :mod:`adjust.kernels.gauss_newton` (the
reduced normal equations, the line-searched Gauss-Newton iteration, the
covariances and redundancy numbers), written out for one problem and looped
over the stack.  The formulas have one home each — the photo model in
:mod:`adjust.models.photo1d`, the Chasles closed form in :mod:`adjust.models.chasles`,
the camera fit in :mod:`adjust.models.resection`, the start-acceptance rule in
:mod:`adjust.kernels.acceptance` — whose broadcasting numba cannot compile; the
scalar copies here (``_photo_terms``, ``_image_coordinate``, ``_closed_form``, ``_fit_camera``,
``_expected_error``, ``_accepts``) are each checked against it on random inputs
in ``tests/kernels/test_compiled.py``.  One difference: the start runs the single path's whole
search over five-subsets (:func:`adjust.location.initial.initial_station`), where the
numpy stack tries the first five landmarks and leaves the rest to Python.  The numpy modules vectorise over the problems, so each of
their ~300 operations per iteration walks arrays of a few thousand problems,
bound by memory traffic.  Here a
problem's ~5,000 floating-point operations run in registers and L1 cache.
Same formulas, same order of operations where it matters (the Cholesky, the
cost), and the line search's acceptance and the stopping rule are the
functions of :mod:`adjust.engine.termination` themselves, compiled, so the
two agree to rounding and stop alike;
``tests/kernels/test_compiled_stack.py`` checks them against each other and the
single path.  The kernels release the GIL (``nogil=True``).

The kernels are compiled on first use and cached on disk (``cache=True``: compiled
once per installation, then loaded; the times are in ``docs/benchmarks.md``).  Scratch arrays are allocated once per
call, not per problem: an allocation costs about as much as a problem's
arithmetic.  Division by zero gives inf/NaN (``error_model="numpy"``), which
the checks turn into a failed row, as in the numpy modules.
"""

from __future__ import annotations

from collections import namedtuple
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from adjust.engine import termination
from adjust.engine.linalg import CONDITION_LIMIT
from adjust.kernels import acceptance
from adjust.kernels.gauss_newton import BATCH_CONDITION_LIMIT, PhotoStack, StackSolution
from adjust.models.chasles import CUBIC_DIRECTIONS as _DIRECTIONS
from adjust.models.resection import NEGLIGIBLE, NULL_ITERATIONS, NULL_SHIFT, SETTLED
from adjust.kernels.search import subsets
from adjust.models.geometry import COINCIDENT

__all__ = ["initial_values", "solve_stack", "COMPILED_HOMES", "jit", "spd_inverse_into", "finite_median_of",
           "run_parts", "equilibrated_inverse"]

jit = njit(cache=True, error_model="numpy", nogil=True)

#: The line search's acceptance and the stopping rule of :mod:`adjust.engine.termination`, compiled from
#: the very functions the numpy stack and the single path call (no copy); and the start rule's linearity guard.
step_accepted = jit(termination.step_accepted)
linear_prediction_holds = jit(acceptance.linear_prediction_holds)
refit_weights = jit(acceptance.refit_weights)
termination_status = jit(termination.termination_status)
at_cost_floor = jit(termination.at_cost_floor)
relaxation = jit(termination.relaxation)


#: Every compiled function of this module and the home whose numbers it must give ("module:attribute"):
#: tests/kernels/test_compiled.py pairs each with its home (the conformance suite) and fails on a compiled function
#: missing here.  The four rules above are their homes compiled; ``_workspace`` allocates the scratch arrays
#: of ``_linearize`` (checked with it); the two kernels, the loops over problems, are checked whole.
COMPILED_HOMES = {
    "step_accepted": "adjust.engine.termination:step_accepted",
    "linear_prediction_holds": "adjust.kernels.acceptance:linear_prediction_holds",
    "refit_weights": "adjust.kernels.acceptance:refit_weights",
    "termination_status": "adjust.engine.termination:termination_status",
    "at_cost_floor": "adjust.engine.termination:at_cost_floor",
    "relaxation": "adjust.engine.termination:relaxation",
    "spd_inverse_into": "adjust.engine.linalg:spd_inverse",
    "_median": "numpy:median",
    "finite_median_of": "adjust.kernels.acceptance:finite_median",
    "_photo_terms": "adjust.models.photo1d:jacobian_terms",
    "_image_coordinate": "adjust.models.photo1d:image_coordinates",
    "_second_root": "adjust.models.chasles:second_roots",
    "_closed_form": "adjust.models.chasles:closed_form_stations",
    "_fit_camera": "adjust.models.resection:fit_cameras",
    "equilibrated_inverse": "adjust.kernels.gauss_newton:reduced_solution",
    "_candidate_variances": "adjust.kernels.acceptance:candidate_variances",
    "_expected_error": "adjust.kernels.acceptance:expected_errors",
    "_accepts": "adjust.kernels.acceptance:accepts",
    "_initial_kernel": "adjust.kernels.initial:initial_values",
    "_three_ray": "adjust.models.resection:three_ray_resection",
    "_scored": "adjust.kernels.initial:fit_cameras",
    "_cost": "adjust.kernels.gauss_newton:HorizontalModel.cost",
    "_weighted_norm": "adjust.kernels.gauss_newton:weighted_norm",
    "_linearize": "adjust.kernels.gauss_newton:HorizontalLinearization",
    "_z_matrix": "adjust.kernels.gauss_newton:HorizontalLinearization",
    "_standard_deviations": "adjust.kernels.gauss_newton:HorizontalLinearization.step",
    "_in_sigma": "adjust.kernels.gauss_newton:step_in_sigma",
    "_workspace": "adjust.kernels.gauss_newton:HorizontalLinearization",
    "_solve_kernel": "adjust.kernels.gauss_newton:solve_stack",
}


# --------------------------------------------------------------------------- small dense linear algebra

@jit
def spd_inverse_into(a, k, chol, inv, out):
    """out[:k, :k] = a[:k, :k]⁻¹ by Cholesky, as :func:`adjust.engine.linalg.spd_inverse` (NaN if not PD)."""
    for j in range(k):
        pivot = a[j, j]
        for m in range(j):
            pivot -= chol[j, m] * chol[j, m]
        chol[j, j] = np.sqrt(pivot)
        for i in range(j + 1, k):
            s = a[i, j]
            for m in range(j):
                s -= chol[i, m] * chol[j, m]
            chol[i, j] = s / chol[j, j]
    for i in range(k):
        inv[i, i] = 1.0 / chol[i, i]
        for j in range(i - 1, -1, -1):
            s = 0.0
            for m in range(j, i):
                s += chol[i, m] * inv[m, j]
            inv[i, j] = -s * inv[i, i]
    for i in range(k):
        for j in range(i + 1):
            s = 0.0
            for m in range(i, k):
                s += inv[m, i] * inv[m, j]
            out[i, j] = s
            out[j, i] = s


@jit
def _median(values, n, work):
    """Median of values[:n] (NaN if any is NaN, as numpy's), by insertion sort into ``work``."""
    for i in range(n):
        v = values[i]
        if np.isnan(v):
            return np.nan
        j = i
        while j > 0 and work[j - 1] > v:
            work[j] = work[j - 1]
            j -= 1
        work[j] = v
    return work[n // 2] if n % 2 else 0.5 * (work[n // 2 - 1] + work[n // 2])


@jit
def finite_median_of(values, n, work):
    """Median of the finite values among values[:n] (NaN if there are none), as the single path's scores take it."""
    m = 0
    for i in range(n):
        if np.isfinite(values[i]):
            work[m] = values[i]
            m += 1
    return _median(work, m, values) if m else np.nan


# --------------------------------------------------------------------------- the photo model

@jit
def _photo_terms(lx, ly, x, y, cos, sin, c):
    """a·d, tan(κ − θ), ∂u/∂κ = c sec²(κ − θ) and g = ∂u/∂ℓ of one landmark (x, y: the station).

    The scalar copy of :func:`adjust.models.photo1d.tangents` and :func:`~adjust.models.photo1d.jacobian_terms`
    (numba compiles neither their broadcasting nor their ``...`` indexing); tests/kernels/test_compiled.py checks it
    against them.
    """
    dx, dy = lx - x, ly - y
    along = dx * cos + dy * sin
    tangent = (dx * sin - dy * cos) / along
    c_secant2 = c * (1.0 + tangent * tangent)
    factor = c_secant2 / (dx * dx + dy * dy)
    return along, tangent, c_secant2, factor * dy, -factor * dx


@jit
def _image_coordinate(lx, ly, x, y, cos, sin, c, u0):
    """u = u0 + c (d ∧ a)/(a·d) of one landmark: the scalar copy of :func:`adjust.models.photo1d.image_coordinates`."""
    dx, dy = lx - x, ly - y
    return u0 + c * (dx * sin - dy * cos) / (dx * cos + dy * sin)


# --------------------------------------------------------------------------- initial values

@jit
def _second_root(a, b, c, k, p, q, dx, dy):
    """N, D of the conic through A, B, C, K with cross-ratio p/q on the direction d (:mod:`adjust.models.chasles`)."""
    acx, acy = c[0] - a[0], c[1] - a[1]
    akx, aky = k[0] - a[0], k[1] - a[1]
    abx, aby = b[0] - a[0], b[1] - a[1]
    bkx, bky = k[0] - b[0], k[1] - b[1]
    bcx, bcy = c[0] - b[0], c[1] - b[1]
    w_ac = dx * acy - dy * acx
    w_ak = dx * aky - dy * akx
    numerator = q * w_ac * (abx * aky - aby * akx) - p * w_ak * (abx * acy - aby * acx)
    denominator = q * w_ac * (dx * bky - dy * bkx) - p * w_ak * (dx * bcy - dy * bcx)
    return numerator, denominator


@jit
def _closed_form(landmarks, u, directions):
    """Station from the first five landmarks, as :func:`adjust.models.chasles.closed_form_stations`; NaN if degenerate.

    The scalar copy for the compiled search (tests/kernels/test_compiled.py checks it against the original).
    """
    a, b, c, d, e = landmarks[0], landmarks[1], landmarks[2], landmarks[3], landmarks[4]
    ua, ub, uc, ud, ue = u[0], u[1], u[2], u[3], u[4]
    r_p, r_q = (uc - ua) * (ud - ub), (uc - ub) * (ud - ua)
    s_p, s_q = (uc - ua) * (ue - ub), (uc - ub) * (ue - ua)
    n00 = n01 = n11 = h0 = h1 = 0.0
    for j in range(directions.shape[0]):
        ex, ey = directions[j, 0], directions[j, 1]
        n1, d1 = _second_root(a, b, c, d, r_p, r_q, ex, ey)
        n2, d2 = _second_root(a, b, c, e, s_p, s_q, ex, ey)
        cubic = n1 * d2 - n2 * d1
        known = ((b[0] - a[0]) * ey - (b[1] - a[1]) * ex) * ((c[0] - a[0]) * ey - (c[1] - a[1]) * ex)
        s0, s1 = known * ey, -known * ex
        n00 += s0 * s0
        n01 += s0 * s1
        n11 += s1 * s1
        h0 += s0 * cubic
        h1 += s1 * cubic
    det = n00 * n11 - n01 * n01
    gx, gy = (n11 * h0 - n01 * h1) / det, (n00 * h1 - n01 * h0) / det
    norm = np.sqrt(gx * gx + gy * gy)
    gx, gy = gx / norm, gy / norm
    n1, d1 = _second_root(a, b, c, d, r_p, r_q, gx, gy)
    n2, d2 = _second_root(a, b, c, e, s_p, s_q, gx, gy)
    t = n1 / d1 if abs(d1) >= abs(d2) else n2 / d2
    x, y = a[0] + t * gx, a[1] + t * gy
    lo, hi, nearest = np.inf, -np.inf, np.inf
    for i in range(5):
        for m in range(2):
            lo, hi = min(lo, landmarks[i, m]), max(hi, landmarks[i, m])
        nearest = min(nearest, np.hypot(landmarks[i, 0] - x, landmarks[i, 1] - y))
    if (ua == ub or ub == uc or ua == uc or ud == ue or not (np.isfinite(x) and np.isfinite(y))
            or nearest < COINCIDENT * (hi - lo)):
        return np.nan, np.nan
    return x, y


@jit
def _fit_camera(landmarks, u, x, y, calibrated, focal, principal_point, scratch, vectors, m3, m4, chol, inv,
                out):
    """κ, c, u0 at (x, y), the landmarks behind the camera, and the median |error| of the finite errors.

    The scalar copies of :func:`adjust.models.resection.fit_cameras` (or ``fit_orientations``) and of the
    score of :func:`adjust.kernels.acceptance.reprojection_scores`; tests/kernels/test_compiled.py checks them.
    """
    n = u.shape[0]
    rx, ry, uu = scratch[0], scratch[1], scratch[2]
    for i in range(n):
        dx, dy = landmarks[i, 0] - x, landmarks[i, 1] - y
        rho = np.sqrt(dx * dx + dy * dy)
        rx[i], ry[i] = dx / rho, dy / rho
    if calibrated:
        c, u0 = focal, principal_point
        sin_sum = cos_sum = 0.0
        for i in range(n):
            theta = np.arctan2(landmarks[i, 1] - y, landmarks[i, 0] - x) + np.arctan((u[i] - u0) / c)
            sin_sum += np.sin(theta)
            cos_sum += np.cos(theta)
        kappa = np.arctan2(sin_sum / n, cos_sum / n)
    else:
        shift = 0.0
        lo, hi = np.inf, -np.inf
        for i in range(n):
            shift += u[i]
            lo, hi = min(lo, u[i]), max(hi, u[i])
        shift /= n
        scale = max(hi - lo, 1.0)
        m0 = m1 = 0.0
        for i in range(n):
            uu[i] = (u[i] - shift) / scale
            m0 += rx[i]
            m1 += ry[i]
        m0, m1 = m0 / n, m1 / n
        norm = np.sqrt(m0 * m0 + m1 * m1)
        m0, m1 = m0 / norm, m1 / norm
        # the linear fit with q = a0 + μ a0⊥, then inverse iterations with the 4 × 4 Gram matrix until settled
        m3[:, :] = 0.0
        g4, shifted = m4[0], m4[1]
        g4[:, :] = 0.0
        rhs, solution, null, previous, nxt = vectors[0, :3], vectors[1, :3], vectors[2], vectors[3], vectors[4]
        rhs[:] = 0.0
        for i in range(n):
            on_axis = rx[i] * m0 + ry[i] * m1
            off_axis = ry[i] * m0 - rx[i] * m1
            row = (uu[i] * off_axis, -rx[i], -ry[i])
            target = -uu[i] * on_axis
            for p in range(3):
                rhs[p] += row[p] * target
                for q in range(3):
                    m3[p, q] += row[p] * row[q]
            row4 = (uu[i] * rx[i], uu[i] * ry[i], -rx[i], -ry[i])
            for p in range(4):
                for q in range(4):
                    g4[p, q] += row4[p] * row4[q]
        spd_inverse_into(m3, 3, chol, inv, out)
        solution[:] = 0.0
        for p in range(3):
            for q in range(3):
                solution[p] += out[p, q] * rhs[q]
        null[0], null[1] = m0 - solution[0] * m1, m1 + solution[0] * m0
        null[2], null[3] = solution[1], solution[2]
        trace = g4[0, 0] + g4[1, 1] + g4[2, 2] + g4[3, 3]
        shifted[:, :] = g4                       # G + δI, δ a tiny shift (exactly consistent data: λ₁ = 0)
        for p in range(4):
            shifted[p, p] += NULL_SHIFT * trace
        spd_inverse_into(shifted, 4, chol, inv, out)
        settled = False
        for _ in range(NULL_ITERATIONS):
            norm = dot = 0.0
            for p in range(4):
                previous[p] = null[p]
                s = 0.0
                for q in range(4):
                    s += out[p, q] * null[q]
                nxt[p] = s
                norm += s * s
                dot += s * null[p]
            norm = np.sqrt(norm)
            sign = np.sign(dot / norm)
            moved = 0.0
            for p in range(4):
                null[p] = nxt[p] / norm * sign
                moved += (null[p] - previous[p]) ** 2
            if np.sqrt(moved) < SETTLED:
                settled = True
                break
        finite_gram = True
        for p in range(4):
            for q in range(4):
                finite_gram = finite_gram and np.isfinite(g4[p, q])
        if not settled:     # not settled (λ₁/λ₂ not small): LAPACK's eigh
            null[:] = np.linalg.eigh(g4 if finite_gram else np.where(np.isfinite(g4), g4, 0.0))[1][:, 0]
        finite = finite_gram
        for p in range(4):
            finite = finite and np.isfinite(null[p])
        front = 0
        for i in range(n):
            front += rx[i] * null[0] + ry[i] * null[1] > 0
        if front < n / 2:
            for p in range(4):
                null[p] = -null[p]
        lam = np.sqrt(null[0] * null[0] + null[1] * null[1])
        ax, ay = null[0] / lam, null[1] / lam
        kappa = np.arctan2(ay, ax)
        c = (null[2] * ay - null[3] * ax) / lam * scale
        u0 = (null[2] * ax + null[3] * ay) / lam * scale + shift
        if not finite:
            kappa = c = u0 = np.nan
    cos, sin = np.cos(kappa), np.sin(kappa)
    behind = 0
    error = scratch[3, :n]
    for i in range(n):
        along, _, _, _, _ = _photo_terms(landmarks[i, 0], landmarks[i, 1], x, y, cos, sin, c)
        behind += not (along > 0)
        error[i] = abs(u[i] - _image_coordinate(landmarks[i, 0], landmarks[i, 1], x, y, cos, sin, c, u0))
    return kappa, c, u0, behind, finite_median_of(error, n, scratch[0])


@jit
def equilibrated_inverse(normal, k, out, scaled, inverse, chol, inv, scale):
    """N⁻¹ (k × k) into ``out``, solved column-equilibrated (D = √diag N), and the 1-norm condition of the
    equilibrated N (:func:`adjust.kernels.gauss_newton.reduced_solution`)."""
    for p in range(k):
        scale[p] = np.sqrt(normal[p, p])
    for p in range(k):
        for q in range(k):
            scaled[p, q] = normal[p, q] / (scale[p] * scale[q])
    spd_inverse_into(scaled, k, chol, inv, inverse)
    norm_n = norm_i = 0.0
    finite = True            # a NaN column makes the condition NaN, as numpy's max does (Python's max drops it)
    for q in range(k):
        col_n = col_i = 0.0
        for p in range(k):
            col_n += abs(scaled[p, q])
            col_i += abs(inverse[p, q])
        finite = finite and not (np.isnan(col_n) or np.isnan(col_i))
        norm_n, norm_i = max(norm_n, col_n), max(norm_i, col_i)
    for p in range(k):
        for q in range(k):
            out[p, q] = inverse[p, q] / (scale[p] * scale[q])
    return norm_n * norm_i if finite else np.nan


@jit
def _candidate_variances(landmarks, x, y, kappa, c, subset, size, calibrated, subset_calibrated, u_covariance,
                         landmark_covariance, own, design, m5, s5, v, kn):
    """σ_i² of u_i − û_i into ``own`` for a candidate from the landmarks ``subset[:size]`` (solved with c, u0
    unknown unless ``subset_calibrated``; the camera refitted with them unless ``calibrated``), C_ii where the
    candidate is not regular or too uncertain for the propagation: :func:`adjust.kernels.acceptance.candidate_variances`
    for one candidate (``design`` (n, 5), ``m5`` (7, 5, 5), ``s5`` (5,), ``v`` (n, n), ``kn`` (9, n) scratch)."""
    n = landmarks.shape[0]
    k_subset = 3 if subset_calibrated else 5
    k_camera = 1 if calibrated else 3
    cos, sin = np.cos(kappa), np.sin(kappa)
    reach = np.inf
    spread = kn[7]
    for i in range(n):
        _, tangent, c_secant2, gx, gy = _photo_terms(landmarks[i, 0], landmarks[i, 1], x, y, cos, sin, c)
        design[i, 0], design[i, 1], design[i, 2], design[i, 3], design[i, 4] = -gx, -gy, c_secant2, tangent, 1.0
        r = abs(np.hypot(landmarks[i, 0] - x, landmarks[i, 1] - y)) / (0.5 + abs(tangent))   # acceptance.linear_reach
        if np.isfinite(r) and r < reach:
            reach = r
        s = landmark_covariance[i]
        spread[i] = gx * (s[0, 0] * gx + s[0, 1] * gy) + gy * (s[1, 0] * gx + s[1, 1] * gy)    # g_iᵀ Σ_i g_i
    diagonal = True
    for i in range(n):                                               # C = Σ_u + diag(g_iᵀ Σ_i g_i)
        for j in range(n):
            v[i, j] = u_covariance[i, j]
            diagonal = diagonal and (i == j or u_covariance[i, j] == 0)
        v[i, i] += spread[i]
        own[i] = v[i, i]
    c_matrix, weight, normal, q = m5[0], m5[1], m5[2], m5[3]
    for a in range(size):
        for b in range(size):
            c_matrix[a, b] = v[subset[a], subset[b]]
    spd_inverse_into(c_matrix, size, m5[4], m5[5], weight)
    weighted = m5[6]                                             # W_S A_S (size × k_S)
    for a in range(size):
        for p in range(k_subset):
            t = 0.0
            for b in range(size):
                t += weight[a, b] * design[subset[b], p]
            weighted[a, p] = t
    for p in range(k_subset):
        for r in range(p + 1):
            t = 0.0
            for a in range(size):
                t += design[subset[a], p] * weighted[a, r]
            normal[p, r] = normal[r, p] = t
    h = weight                                                   # H = (Q A_Sᵀ W_S)[:2] (2 × size), W_S no longer needed
    condition = equilibrated_inverse(normal, k_subset, q, c_matrix, m5[1], m5[4], m5[5], s5)
    if not ((1.0 / condition) * CONDITION_LIMIT > 1.0          # adjust.engine.linalg.well_conditioned
            and linear_prediction_holds(q[0, 0], q[0, 1], q[1, 1], reach)):
        return                                                  # own = C_ii
    for a in range(size):
        for m in range(2):
            t = 0.0
            for p in range(k_subset):
                t += q[m, p] * weighted[a, p]
            h[m, a] = t
    kx, ky = kn[0], kn[1]                                        # Kᵀ = (H C[S, :])ᵀ (n × 2)
    for j in range(n):
        tx = ty = 0.0
        if diagonal:
            for a in range(size):
                if subset[a] == j:
                    tx, ty = h[0, a] * v[j, j], h[1, a] * v[j, j]
        else:
            for a in range(size):
                cs = v[subset[a], j]
                tx += h[0, a] * cs
                ty += h[1, a] * cs
        kx[j], ky[j] = tx, ty
    weights = kn[8]                                              # the refit's weights (acceptance.refit_weights)
    for i in range(n):
        weights[i] = refit_weights(design[i, 3], not calibrated)
    gram = m5[5]                                                 # G = (AᵀWA)⁻¹ AᵀW, A = the columns 2…
    for p in range(k_camera):
        for r in range(k_camera):
            t = 0.0
            for i in range(n):
                t += design[i, 2 + p] * weights[i] * design[i, 2 + r]
            normal[p, r] = t
    spd_inverse_into(normal, k_camera, m5[4], m5[6], gram)
    fit = kn[2:2 + k_camera]
    for p in range(k_camera):
        for i in range(n):
            t = 0.0
            for r in range(k_camera):
                t += gram[p, r] * design[i, 2 + r]
            fit[p, i] = t * weights[i]
    # diag P V Pᵀ, V = C − B K − Kᵀ Bᵀ + B Q_xy Bᵀ, P = I − A G, without forming V (the home forms it):
    # diag P C Pᵀ − 2 Σ_m (PB)_im (PKᵀ)_im + (PB)_i Q_xy (PB)_iᵀ
    gc, gcg, gb = kn[5:5 + k_camera], m5[6], m5[4]               # G C (k_c × n), G C Gᵀ, [G B | G Kᵀ] (k_c × 4)
    for p in range(k_camera):
        for i in range(n):
            if diagonal:
                gc[p, i] = fit[p, i] * v[i, i]
            else:
                t = 0.0
                for j in range(n):
                    t += fit[p, j] * v[j, i]
                gc[p, i] = t
        for r in range(k_camera):
            t = 0.0
            for j in range(n):
                t += gc[p, j] * fit[r, j]
            gcg[p, r] = t
        t0 = t1 = t2 = t3 = 0.0
        for j in range(n):
            t0 += fit[p, j] * design[j, 0]
            t1 += fit[p, j] * design[j, 1]
            t2 += fit[p, j] * kx[j]
            t3 += fit[p, j] * ky[j]
        gb[p, 0], gb[p, 1], gb[p, 2], gb[p, 3] = t0, t1, t2, t3
    for i in range(n):
        t = v[i, i]
        pbx, pby, pkx, pky = design[i, 0], design[i, 1], kx[i], ky[i]
        for p in range(k_camera):
            a_ip = design[i, 2 + p]
            t -= 2.0 * a_ip * gc[p, i]
            for r in range(k_camera):
                t += a_ip * gcg[p, r] * design[i, 2 + r]
            pbx -= a_ip * gb[p, 0]
            pby -= a_ip * gb[p, 1]
            pkx -= a_ip * gb[p, 2]
            pky -= a_ip * gb[p, 3]
        t -= 2.0 * (pbx * pkx + pby * pky)
        t += pbx * (q[0, 0] * pbx + q[0, 1] * pby) + pby * (q[1, 0] * pbx + q[1, 1] * pby)
        own[i] = t


@jit
def _expected_error(u_covariance, own, variance, work):
    """max(√median σ_i², √median Σ_u,ii) over the finite ones, σ_i² in ``own``; 0 where none is finite: the
    expected size of :func:`adjust.kernels.acceptance.expected_errors`."""
    n = own.shape[0]
    for i in range(n):
        variance[i] = own[i]
    candidate = finite_median_of(variance, n, work)
    for i in range(n):
        variance[i] = u_covariance[i, i]
    image = finite_median_of(variance, n, work)
    median = image if np.isnan(candidate) else (candidate if np.isnan(image) else max(candidate, image))
    return np.sqrt(median) if np.isfinite(median) else 0.0


@jit
def _accepts(behind, error, expected):
    """:func:`adjust.kernels.acceptance.accepts` for one start."""
    return behind == 0 and error <= expected


@jit
def _scored(landmarks, u, x, y, calibrated, focal, principal_point, scratch, vectors, m3, m4, chol, inv, out,
            image_floor, u_covariance, landmark_covariance, subset, size, own, design, m5, s5, v, kn):
    """(κ, c, u0, behind, error, accepted) of a candidate station from the landmarks ``subset[:size]`` (five: the
    Chasles closed form, c and u0 among its unknowns; three: a calibrated photo's three-ray resection): the camera
    fitted there, its score and the start rule's verdict (:func:`adjust.kernels.initial.fit_cameras`,
    :func:`_candidate_variances`, :func:`_expected_error`, :func:`_accepts`).

    ``image_floor`` = √min Σ_u,ii: the expected size is at least √median Σ_u,ii ≥ that, so an error below it is
    accepted without the candidate's variances.
    """
    k, c, u0, behind, error = _fit_camera(landmarks, u, x, y, calibrated, focal, principal_point, scratch, vectors, m3,
                                          m4, chol, inv, out)
    ok = False
    if not np.isnan(error):
        if behind == 0 and error > image_floor:
            _candidate_variances(landmarks, x, y, k, c, subset, size, calibrated, size == 3, u_covariance,
                                 landmark_covariance, own, design, m5, s5, v, kn)
            ok = _accepts(behind, error, _expected_error(u_covariance, own, scratch[0], scratch[4]))
        else:
            ok = _accepts(behind, error, image_floor)
    return k, c, u0, behind, error, ok


@jit
def _three_ray(landmarks, i, j, k, t_i, t_j, t_k):
    """(x, y) of the station that sees landmarks i, j, k along rays t (counter-clockwise, any common frame), or
    NaN: the scalar copy of :func:`adjust.models.resection.three_ray_resection` (Cassini's construction)."""
    l1x, l1y, l2x, l2y, l3x, l3y = (landmarks[i, 0], landmarks[i, 1], landmarks[j, 0], landmarks[j, 1],
                                    landmarks[k, 0], landmarks[k, 1])
    s12, s13 = np.sin(t_j - t_i), np.sin(t_k - t_i)
    if abs(s12) < NEGLIGIBLE or abs(s13) < NEGLIGIBLE:
        return np.nan, np.nan
    h12, h13 = 0.5 * np.cos(t_j - t_i) / s12, 0.5 * np.cos(t_k - t_i) / s13
    # the circle centres m + ½ cot γ · perp(b − a), perp(u) = (−u_y, u_x)
    o12x, o12y = (l1x + l2x) / 2 - h12 * (l2y - l1y), (l1y + l2y) / 2 + h12 * (l2x - l1x)
    o13x, o13y = (l1x + l3x) / 2 - h13 * (l3y - l1y), (l1y + l3y) / 2 + h13 * (l3x - l1x)
    ax, ay = o13x - o12x, o13y - o12y
    length2 = ax * ax + ay * ay
    if length2 < 1e-18 * max((l2x - l1x) ** 2 + (l2y - l1y) ** 2, (l3x - l1x) ** 2 + (l3y - l1y) ** 2):
        return np.nan, np.nan
    f = ((l1x - o12x) * ax + (l1y - o12y) * ay) / length2
    x, y = 2 * (o12x + f * ax) - l1x, 2 * (o12y + f * ay) - l1y
    if np.sqrt((x - l1x) ** 2 + (y - l1y) ** 2) < COINCIDENT * np.sqrt((l2x - l1x) ** 2 + (l2y - l1y) ** 2):
        return np.nan, np.nan
    return x, y


@jit
def _initial_kernel(calibrated, directions, subsets, triples, u, u_covariance, landmarks, landmark_covariance, xy0,
                    focal, principal_point, station, kappa, interior, accepted, three_ray):
    """The single path's start (:func:`adjust.location.initial.initial_station`) for each problem.

    ``xy0`` where finite; else the closed form on each five-subset in turn, scored by (landmarks behind,
    median |error|) with the camera fitted at it, stopping at the first with none behind and the median
    at its expected size (that one the start), keeping the best otherwise; a calibrated photo goes on, as the single path does,
    to the three-ray resection of each three-subset (``triples``; ``three_ray`` says the start is one).
    Accepted: a given xy0, that stop, or the best candidate.  Not accepted (the Python search takes the
    row): a subset whose first labelling is degenerate (two landmarks on one ray: equal u), for which
    :func:`adjust.models.chasles_station` tries the other labellings.
    """
    count, n = u.shape
    scratch, vectors = np.empty((5, n)), np.zeros((5, 4))
    m3, m4 = np.empty((3, 3)), np.empty((2, 4, 4))
    chol, inv, out = np.zeros((4, 4)), np.zeros((4, 4)), np.zeros((4, 4))
    five, five_u, rays = np.empty((5, 2)), np.empty(5), np.empty(n)
    own, design, m5, s5 = np.empty(n), np.empty((n, 5)), np.empty((7, 5, 5)), np.empty(5)
    v, kn = np.empty((n, n)), np.empty((9, n))
    for b in range(count):
        f = focal[b] if calibrated else 0.0
        p = principal_point[b] if calibrated else 0.0
        lb, ub = landmarks[b], u[b]
        if np.isfinite(xy0[b, 0]) and np.isfinite(xy0[b, 1]):
            x, y = xy0[b, 0], xy0[b, 1]
            k, c, u0, _, _ = _fit_camera(lb, ub, x, y, calibrated, f, p, scratch, vectors, m3, m4, chol, inv, out)
            station[b, 0], station[b, 1], kappa[b], interior[b, 0], interior[b, 1] = x, y, k, c, u0
            accepted[b] = True
            continue
        best = (np.nan, np.nan, np.nan, f if calibrated else np.nan, p if calibrated else np.nan)
        image_floor = np.inf
        for i in range(n):
            image_floor = min(image_floor, np.sqrt(u_covariance[b, i, i]))
        best_behind, best_error, found, stop, deferred = n + 1, np.inf, False, False, False
        for candidate in range(subsets.shape[0]):
            for j in range(5):
                five[j, 0], five[j, 1] = lb[subsets[candidate, j], 0], lb[subsets[candidate, j], 1]
                five_u[j] = ub[subsets[candidate, j]]
            x, y = _closed_form(five, five_u, directions)
            if np.isnan(x):        # a degenerate first labelling: the single path tries the other nine
                deferred = True    # (chasles_station); the Python search takes the row
                break
            k, c, u0, behind, error, ok = _scored(lb, ub, x, y, calibrated, f, p, scratch, vectors, m3, m4, chol, inv,
                                                  out, image_floor, u_covariance[b], landmark_covariance[b],
                                                  subsets[candidate], 5, own, design, m5, s5, v, kn)
            if np.isnan(error):
                continue
            if ok or not found or behind < best_behind or (behind == best_behind and error < best_error):
                best, best_behind, best_error, found = (x, y, k, c, u0), behind, error, True
            if ok:                 # the accepted candidate itself (its expected size is its own)
                stop = True
                break
        three_ray[b] = False
        if calibrated and not stop and not deferred:        # the single path's three-ray resections
            for i in range(n):
                rays[i] = -np.arctan((ub[i] - p) / f)
            for candidate in range(triples.shape[0]):
                i, j, m = triples[candidate, 0], triples[candidate, 1], triples[candidate, 2]
                x, y = _three_ray(lb, i, j, m, rays[i], rays[j], rays[m])
                if np.isnan(x):
                    continue
                k, c, u0, behind, error, ok = _scored(lb, ub, x, y, calibrated, f, p, scratch, vectors, m3, m4, chol,
                                                      inv, out, image_floor, u_covariance[b], landmark_covariance[b],
                                                      triples[candidate], 3, own, design, m5, s5, v, kn)
                if np.isnan(error):
                    continue
                if ok or not found or behind < best_behind or (behind == best_behind and error < best_error):
                    best, best_behind, best_error, found, three_ray[b] = (x, y, k, c, u0), behind, error, True, True
                if ok:
                    stop = True
                    break
        station[b, 0], station[b, 1], kappa[b], interior[b, 0], interior[b, 1] = best
        accepted[b] = not deferred and (stop or found)


def run_parts(kernel, shared, rows, threads=1):
    """kernel(*shared, *rows) with the rows (arrays of one row per problem) cut into ``threads`` parts.

    The parts run in as many threads at once (the kernels release the GIL); every problem's result
    is the same whatever the number of threads.
    """
    count = len(rows[0])
    threads = max(1, min(int(threads), count))
    if threads == 1:
        kernel(*shared, *rows)
        return
    bounds = np.linspace(0, count, threads + 1).astype(int)
    with ThreadPoolExecutor(threads) as pool:
        for future in [pool.submit(kernel, *shared, *(a[lo:hi] for a in rows))
                       for lo, hi in zip(bounds[:-1], bounds[1:])]:
            future.result()


def _floats(*arrays):
    return [np.ascontiguousarray(a, dtype=float) for a in arrays]


def initial_values(u, u_covariance, landmarks, landmark_covariance, xy0=None, focal=None, principal_point=None,
                   threads=1):
    """(station, κ, interior (c, u0), accepted, three_ray) of :func:`adjust.batch.many.prepare_stack`, compiled.

    Unlike :func:`adjust.kernels.initial.initial_values`, which tries the first five landmarks only,
    this runs the single path's whole search over five-subsets and, for a calibrated photo, three-subsets
    (:func:`adjust.kernels.search.subsets`, the same lists and order), so a redundant noisy problem needs no
    Python fallback; ``three_ray`` marks a start from a three-ray resection.  ``threads``: see
    :func:`solve_stack`.
    """
    count, n = u.shape
    candidates = np.array(subsets(n, 5) if n >= 5 else np.empty((0, 5)), dtype=np.int64).reshape(-1, 5)
    triples = np.array(subsets(n, 3) if n >= 3 else np.empty((0, 3)), dtype=np.int64).reshape(-1, 3)
    calibrated = focal is not None
    station, kappa = np.empty((count, 2)), np.empty(count)
    interior, accepted = np.empty((count, 2)), np.empty(count, dtype=np.bool_)
    three_ray = np.zeros(count, dtype=np.bool_)
    xy0 = np.full((count, 2), np.nan) if xy0 is None else xy0
    if not calibrated:
        focal = principal_point = np.zeros(count)
    rows = _floats(u, u_covariance, landmarks, landmark_covariance, xy0, focal, principal_point)
    run_parts(_initial_kernel, (calibrated, _DIRECTIONS, candidates, triples),
              rows + [station, kappa, interior, accepted, three_ray], threads)
    return station, kappa, interior, accepted, three_ray


# --------------------------------------------------------------------------- Gauss-Newton

@jit
def _cost(u, u_weight, prior, landmark_weight, x, y, kappa, c, u0, landmarks, e_u, e_l, diagonal):
    """χ² = e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i (``e_u``, ``e_l`` are scratch)."""
    n = u.shape[0]
    cos, sin = np.cos(kappa), np.sin(kappa)
    for i in range(n):
        e_u[i] = u[i] - _image_coordinate(landmarks[i, 0], landmarks[i, 1], x, y, cos, sin, c, u0)
        e_l[i, 0], e_l[i, 1] = prior[i, 0] - landmarks[i, 0], prior[i, 1] - landmarks[i, 1]
    return _weighted_norm(e_u, e_l, u_weight, landmark_weight, diagonal)


@jit
def _weighted_norm(e_u, e_l, u_weight, landmark_weight, diagonal):
    """e_uᵀ Σ_u⁻¹ e_u + Σ e_iᵀ Σ_i⁻¹ e_i, as :func:`adjust.kernels.gauss_newton.weighted_norm`."""
    n = e_u.shape[0]
    total = 0.0
    for i in range(n):
        ex, ey = e_l[i, 0], e_l[i, 1]
        w = landmark_weight[i]
        total += w[0, 0] * ex * ex + (w[0, 1] + w[1, 0]) * ex * ey + w[1, 1] * ey * ey
    quadratic = 0.0
    for i in range(n):
        if diagonal:
            quadratic += u_weight[i, i] * e_u[i] * e_u[i]
            continue
        s = 0.0
        for j in range(n):
            s += u_weight[i, j] * e_u[j]
        quadratic += s * e_u[i]
    return quadratic + total


@jit
def _linearize(u, u_covariance, prior, landmark_covariance, x, y, kappa, c, u0, landmarks, k, w, diagonal):
    """Reduced normal equations at (x, y, κ, c, u0, ℓ) into the workspace ``w``; returns the condition.

    As :class:`adjust.kernels.gauss_newton.HorizontalLinearization`: A = ∂u/∂p, C = Σ_u + diag(g_iᵀ Σ_i g_i), K = C⁻¹,
    N = Aᵀ K A solved equilibrated, Q = N⁻¹, and diag Z, Z = K − K A Q Aᵀ K (Z itself: :func:`_z_matrix`).
    """
    n = u.shape[0]
    design, g, sigma_g, e_u, e_l = w.design, w.g, w.sigma_g, w.e_u, w.e_l
    reduced, c_matrix, k_reduced, gradient, scale = w.reduced, w.c_matrix, w.k_reduced, w.gradient, w.scale
    q_core, chol_k, inv_k, chol_n, inv_n = w.q_core, w.chol_k, w.inv_k, w.chol_n, w.inv_n
    z_diag, k_design_q = w.z_diag, w.k_design_q
    cos, sin = np.cos(kappa), np.sin(kappa)
    for i in range(n):
        _, tangent, c_secant2, gx, gy = _photo_terms(landmarks[i, 0], landmarks[i, 1], x, y, cos, sin, c)
        design[i, 0], design[i, 1], design[i, 2] = -gx, -gy, c_secant2
        if k == 5:
            design[i, 3], design[i, 4] = tangent, 1.0
        e_u[i] = u[i] - (u0 + c * tangent)
        e_l[i, 0], e_l[i, 1] = prior[i, 0] - landmarks[i, 0], prior[i, 1] - landmarks[i, 1]
        s = landmark_covariance[i]
        sgx, sgy = s[0, 0] * gx + s[0, 1] * gy, s[1, 0] * gx + s[1, 1] * gy
        g[i, 0], g[i, 1], sigma_g[i, 0], sigma_g[i, 1] = gx, gy, sgx, sgy
        reduced[i] = e_u[i] - (gx * e_l[i, 0] + gy * e_l[i, 1])
        if diagonal:
            c_matrix[i, i] = u_covariance[i, i] + gx * sgx + gy * sgy
        else:
            for j in range(n):
                c_matrix[i, j] = u_covariance[i, j]
            c_matrix[i, i] += gx * sgx + gy * sgy
    km, kd, normal = w.k_matrix, w.k_design, w.normal
    if diagonal:            # Σ_u diagonal, so is C: K = diag(1/C_ii), and every product is O(n k²)
        for i in range(n):
            km[i, i] = 1.0 / c_matrix[i, i]
            k_reduced[i] = reduced[i] * km[i, i]
            for p in range(k):
                kd[i, p] = design[i, p] * km[i, i]
    else:
        spd_inverse_into(c_matrix, n, chol_n, inv_n, km)
        for i in range(n):
            s = 0.0
            for j in range(n):
                s += km[i, j] * reduced[j]
            k_reduced[i] = s
            for p in range(k):
                s = 0.0
                for j in range(n):
                    s += km[i, j] * design[j, p]
                kd[i, p] = s
    for p in range(k):
        s = 0.0
        for i in range(n):
            s += design[i, p] * k_reduced[i]
        gradient[p] = s
        for q in range(p + 1):
            s = 0.0
            for i in range(n):
                s += design[i, p] * kd[i, q]
            normal[p, q] = normal[q, p] = s
    for p in range(k):
        scale[p] = 1.0 / np.sqrt(normal[p, p])          # D⁻¹
    for p in range(k):
        for q in range(k):
            normal[p, q] *= scale[p] * scale[q]
    spd_inverse_into(normal, k, chol_k, inv_k, q_core)
    norm_n = norm_i = 0.0
    for q in range(k):
        col_n = col_i = 0.0
        for p in range(k):
            col_n += abs(normal[p, q])
            col_i += abs(q_core[p, q])
        norm_n, norm_i = max(norm_n, col_n), max(norm_i, col_i)
    for p in range(k):
        for q in range(k):
            q_core[p, q] *= scale[p] * scale[q]
    kdq = k_design_q
    for i in range(n):
        for q in range(k):
            s = 0.0
            for p in range(k):
                s += kd[i, p] * q_core[p, q]
            kdq[i, q] = s
        s = 0.0
        for q in range(k):
            s += kdq[i, q] * kd[i, q]
        z_diag[i] = km[i, i] - s
    return norm_n * norm_i


@jit
def _z_matrix(w, n, k):
    """Z = K − K A Q Aᵀ K (symmetric) from the last linearisation, into ``w.z``."""
    k_design, k_design_q, k_matrix, z = w.k_design, w.k_design_q, w.k_matrix, w.z
    for i in range(n):
        for j in range(i + 1):
            s = 0.0
            for q in range(k):
                s += k_design_q[i, q] * k_design[j, q]
            z[i, j] = z[j, i] = k_matrix[i, j] - s


#: The scratch arrays of one problem (a namedtuple: numba compiles a field's access to a load).
Workspace = namedtuple("Workspace", [
    "design", "g", "sigma_g", "e_l", "c_matrix", "chol_n", "inv_n", "k_matrix", "k_design", "normal", "chol_k",
    "inv_k", "q_core", "k_design_q", "z", "d_landmarks", "trial_landmarks", "landmark_sd",
    "e_u", "reduced", "k_reduced", "gradient", "scale", "z_diag", "step", "misfit", "core_sd", "core_values"])


@jit
def _workspace(n, k):
    """A :data:`Workspace` for n landmarks and k core unknowns (the fields' shapes in their order)."""
    return Workspace(np.zeros((n, k)), np.zeros((n, 2)), np.zeros((n, 2)), np.zeros((n, 2)),
                     np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, k)),
                     np.zeros((k, k)), np.zeros((k, k)), np.zeros((k, k)), np.zeros((k, k)), np.zeros((n, k)),
                     np.zeros((n, n)), np.zeros((n, 2)), np.zeros((n, 2)), np.zeros((n, 2)),
                     np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(k), np.zeros(k), np.zeros(n), np.zeros(k),
                     np.zeros(n), np.zeros(k), np.zeros(k))


@jit
def _standard_deviations(w, landmark_covariance, stochastic, k, n):
    """σ of the core unknowns, √diag Q, and of the stochastic landmarks' coordinates, √diag Q_ℓℓ, into the workspace."""
    for p in range(k):
        w.core_sd[p] = np.sqrt(w.q_core[p, p])
    for i in range(n):
        if stochastic[i]:
            for m in range(2):
                w.landmark_sd[i, m] = np.sqrt(landmark_covariance[i, m, m] - w.z_diag[i] * w.sigma_g[i, m] ** 2)


@jit
def _in_sigma(core, landmarks, w, stochastic, k, n):
    """max |v_i|/σ_i over the core unknowns and the stochastic landmarks' coordinates (NaN propagates)."""
    core_sd, landmark_sd = w.core_sd, w.landmark_sd
    out = 0.0
    for p in range(k):
        r = abs(core[p]) / core_sd[p]
        if r > out or np.isnan(r):
            out = r
    for i in range(n):
        if stochastic[i]:
            for m in range(2):
                r = abs(landmarks[i, m]) / landmark_sd[i, m]
                if r > out or np.isnan(r):
                    out = r
        if np.isnan(out):
            break
    return out


@jit
def _solve_kernel(k, max_iterations, xtol, ftol, limit, u, u_covariance, prior, landmark_covariance, station, kappa,
                  interior, landmarks, core_covariance, landmark_cov_out, chi2, u_residuals, landmark_residuals,
                  u_redundancy, landmark_redundancy, iterations, status, failed, condition):
    count, n = u.shape
    w = _workspace(n, k)
    d_landmarks, e_l, e_u, g, gradient, k_design = w.d_landmarks, w.e_l, w.e_u, w.g, w.gradient, w.k_design
    k_reduced, misfit, q_core, sigma_g, step = w.k_reduced, w.misfit, w.q_core, w.sigma_g, w.step
    trial_landmarks, z, z_diag, design = w.trial_landmarks, w.z, w.z_diag, w.design
    core_values = w.core_values
    u_weight, chol, inv = np.empty((n, n)), np.zeros((n, n)), np.zeros((n, n))
    linear_change, trial_e_l = np.empty(n), np.empty((n, 2))
    landmark_weight = np.zeros((n, 2, 2))
    stochastic = np.zeros(n, dtype=np.bool_)
    taken_core, taken_landmarks = np.zeros(k), np.zeros((n, 2))     # the step taken last
    for b in range(count):
        taken_core[:] = 0.0
        taken_landmarks[:, :] = 0.0
        relax = 1.0
        diagonal = True
        for i in range(n):
            for j in range(n):
                diagonal = diagonal and (i == j or u_covariance[b, i, j] == 0)
        if diagonal:
            for i in range(n):
                u_weight[i, i] = 1.0 / u_covariance[b, i, i]
        else:
            spd_inverse_into(u_covariance[b], n, chol, inv, u_weight)
        for i in range(n):
            s = landmark_covariance[b, i]
            stochastic[i] = s[0, 0] != 0 or s[0, 1] != 0 or s[1, 0] != 0 or s[1, 1] != 0
            det = s[0, 0] * s[1, 1] - s[0, 1] * s[1, 0]
            if stochastic[i]:
                landmark_weight[i, 0, 0], landmark_weight[i, 1, 1] = s[1, 1] / det, s[0, 0] / det
                landmark_weight[i, 0, 1], landmark_weight[i, 1, 0] = -s[0, 1] / det, -s[1, 0] / det
            else:
                landmark_weight[i] = 0.0
        ub, sb, pb, lb = u[b], u_covariance[b], prior[b], landmark_covariance[b]
        x, y, kap, c, u0 = station[b, 0], station[b, 1], kappa[b], interior[b, 0], interior[b, 1]
        lm = landmarks[b]
        lm[:, :] = pb
        cost = _cost(ub, u_weight, pb, landmark_weight, x, y, kap, c, u0, lm, misfit, trial_e_l, diagonal)
        cond = _linearize(ub, sb, pb, lb, x, y, kap, c, u0, lm, k, w, diagonal)
        state, broke = 0, False
        for iteration in range(1, max_iterations + 1):
            iterations[b] = iteration
            for p in range(k):
                s = 0.0
                for q in range(k):
                    s += q_core[p, q] * gradient[q]
                step[p] = s
            for i in range(n):
                s, r = k_reduced[i], 0.0
                for p in range(k):
                    s -= k_design[i, p] * step[p]
                    r += design[i, p] * step[p]
                for m in range(2):
                    d_landmarks[i, m] = e_l[i, m] + sigma_g[i, m] * s
                linear_change[i] = r + g[i, 0] * d_landmarks[i, 0] + g[i, 1] * d_landmarks[i, 1]
            # the relaxation of a two-cycle (termination.relaxation), on the whole step (core and landmarks)
            dot, now, before = 0.0, 0.0, 0.0
            for p in range(k):
                dot += step[p] * taken_core[p]
                now += step[p] * step[p]
                before += taken_core[p] * taken_core[p]
            for i in range(n):
                for m in range(2):
                    dot += d_landmarks[i, m] * taken_landmarks[i, m]
                    now += d_landmarks[i, m] * d_landmarks[i, m]
                    before += taken_landmarks[i, m] * taken_landmarks[i, m]
            relax = relaxation(dot, np.sqrt(now) * np.sqrt(before), relax)
            for p in range(k):
                step[p] *= relax
            for i in range(n):
                linear_change[i] *= relax
                for m in range(2):
                    d_landmarks[i, m] *= relax
            # ‖Ã δ‖², the decrease the linear model predicts: the whitened linear change A δp + g·δℓ, δℓ
            predicted = _weighted_norm(linear_change, d_landmarks, u_weight, landmark_weight, diagonal)
            _standard_deviations(w, lb, stochastic, k, n)
            ratio = _in_sigma(step, d_landmarks, w, stochastic, k, n) / relax   # max |δ|/σ of the full step
            bad = not np.isfinite(ratio) or not (cond / limit < 1)
            accepted, factor, new_cost = False, 1.0, np.nan
            if not bad:
                for halving in range(termination.HALVINGS + 1):
                    f = 0.5 ** halving
                    for i in range(n):
                        for m in range(2):
                            trial_landmarks[i, m] = lm[i, m] + f * d_landmarks[i, m]
                    trial = _cost(ub, u_weight, pb, landmark_weight, x + f * step[0], y + f * step[1],
                                  kap + f * step[2], c + f * step[3] if k == 5 else c,
                                  u0 + f * step[4] if k == 5 else u0, trial_landmarks, misfit, trial_e_l,
                                  diagonal)
                    if step_accepted(trial, cost, predicted, halving):
                        accepted, factor, new_cost = True, f, trial
                        break
            if not accepted:
                if not bad and at_cost_floor(ratio):
                    state = termination.COST_AT_FLOOR
                else:
                    failed[b] = True
                broke = True
                break
            x, y, kap = x + factor * step[0], y + factor * step[1], kap + factor * step[2]
            if k == 5:
                c, u0 = c + factor * step[3], u0 + factor * step[4]
            for i in range(n):
                for m in range(2):
                    lm[i, m] += factor * d_landmarks[i, m]
                    taken_landmarks[i, m] = factor * d_landmarks[i, m]
            for p in range(k):
                taken_core[p] = factor * step[p]
            previous, cost = cost, new_cost
            # the float spacing of the parameters, in σ: a step below it is rounding
            core_values[0], core_values[1], core_values[2] = x, y, kap
            if k == 5:
                core_values[3], core_values[4] = c, u0
            resolution = termination.SPACING * _in_sigma(core_values, lm, w, stochastic, k, n)
            state = termination_status(ratio, resolution, previous, cost, xtol, ftol)
            if state:
                broke = True
                break
            cond = _linearize(ub, sb, pb, lb, x, y, kap, c, u0, lm, k, w, diagonal)
        if not broke:
            failed[b] = True                           # no convergence in max_iterations
        status[b] = state
        station[b, 0], station[b, 1], kappa[b], interior[b, 0], interior[b, 1] = x, y, kap, c, u0
        # Statistics at the final estimates.  After a last (accepted) step below FLAT_STEP·σ the
        # linearisation before it serves: the Jacobian moved by a relative 1e-8·σ/ρ (σ ≪ ρ, the distances),
        # far below the 1e-7 the covariances are compared to; χ² and e_u are those of the accepted trial at
        # the final point.
        converged_by_step = state == termination.STEP_BELOW_XTOL or state == termination.COST_BELOW_FTOL
        if converged_by_step and ratio < termination.FLAT_STEP:
            chi2[b] = cost
            for i in range(n):
                e_u[i] = misfit[i]
                e_l[i, 0], e_l[i, 1] = pb[i, 0] - lm[i, 0], pb[i, 1] - lm[i, 1]
        else:
            cond = _linearize(ub, sb, pb, lb, x, y, kap, c, u0, lm, k, w, diagonal)
            chi2[b] = _cost(ub, u_weight, pb, landmark_weight, x, y, kap, c, u0, lm, misfit, trial_e_l, diagonal)
        condition[b] = cond
        finite = np.isfinite(chi2[b]) and cond < limit
        for p in range(k):
            for q in range(k):
                core_covariance[b, p, q] = q_core[p, q]
                finite = finite and np.isfinite(q_core[p, q])
        failed[b] = failed[b] or not finite
        if not diagonal:
            _z_matrix(w, n, k)
        for i in range(n):
            u_residuals[b, i] = -e_u[i]
            if diagonal:                                # r_u = diag(Σ_u Z)
                u_redundancy[b, i] = sb[i, i] * z_diag[i]
            else:
                s = 0.0
                for j in range(n):
                    s += sb[i, j] * z[j, i]
                u_redundancy[b, i] = s
            for m in range(2):
                landmark_residuals[b, i, m] = -e_l[i, m]
                landmark_redundancy[b, i, m] = z_diag[i] * sigma_g[i, m] * g[i, m]
                for q in range(2):
                    landmark_cov_out[b, i, m, q] = lb[i, m, q] - z_diag[i] * sigma_g[i, m] * sigma_g[i, q]


def solve_stack(s: PhotoStack, *, max_iterations=termination.MAX_ITERATIONS, xtol=termination.XTOL,
                ftol=termination.FTOL, threads=1) -> StackSolution:
    """:func:`adjust.kernels.gauss_newton.solve_stack`, compiled: the same iteration, estimates and statistics.

    ``threads`` > 1 solves that many parts of the stack at once, each in its own thread.
    """
    count, n = s.u.shape
    k = s.n_core
    station, kappa, interior = (np.array(a, dtype=float) for a in (s.station, s.kappa, s.interior))
    out = dict(landmarks=np.empty((count, n, 2)), core_covariance=np.empty((count, k, k)),
               landmark_covariance=np.empty((count, n, 2, 2)), chi2=np.empty(count),
               u_residuals=np.empty((count, n)), landmark_residuals=np.empty((count, n, 2)),
               u_redundancy=np.empty((count, n)), landmark_redundancy=np.empty((count, n, 2)),
               iterations=np.zeros(count, dtype=np.int64), status=np.zeros(count, dtype=np.int64),
               failed=np.zeros(count, dtype=np.bool_), condition=np.empty(count))
    shared = (k, int(max_iterations), float(xtol), float(ftol), BATCH_CONDITION_LIMIT)
    rows = _floats(s.u, s.u_covariance, s.landmarks, s.landmark_covariance) + [station, kappa, interior]
    run_parts(_solve_kernel, shared, rows + list(out.values()), threads)
    return StackSolution(station=station, kappa=kappa, interior=interior, **out)
