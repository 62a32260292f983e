"""Tests of an adjustment: the global test, Baarda's data snooping, reliability.

Separate from the estimates (as statsmodels keeps influence statistics in their
own object).  For an observation i of group g, with Σ the a-priori covariance
of the group, v its residuals, Σ_vv = Σ − A Σ_xx Aᵀ and (for correlated
observations, the general forms) M = Σ⁻¹ Σ_vv Σ⁻¹:

=========================  =====================================================
``sigma_residual``         σ_v,i = √(Σ_vv)_ii
``redundancy_number``      r_i = (Σ_vv Σ⁻¹)_ii = (Q_vv P)_ii
``w``                      w_i = (Σ⁻¹ v)_i / √M_ii   (Baarda, σ0 known; = v_i/σ_v,i
                           for uncorrelated observations), ~ N(0, 1) under H0
``studentized``            τ_i = w_i σ0 / σ̂0   (Pope, σ0 unknown), τ-distributed, r dof
``estimated_error``        ∇̂_i = −(Σ⁻¹ v)_i / M_ii   (= −v_i / r_i), the gross error
                           that would explain the residual (v = adjusted − observed)
``mdb``                    ∇₀,i = δ₀ / √M_ii   (= δ₀ σ_i / √r_i), δ₀ = z(1−α₀/2) + z(β₀)
``external_reliability``   Δx = Σ_xx Aᵀ Σ⁻¹ e_i ∇₀,i, the shift of the parameters a
                           bias of one MDB would cause
=========================  =====================================================

Data snooping flags at most one observation: the one with the largest |w|
beyond the critical value z(1 − α₀/2); it is removed or down-weighted and the
adjustment repeated by the user (one at a time, never several at once).  The
observations whose test statistics are perfectly correlated with the flagged
one (|ρ| ≥ 0.99: hypotheses the data cannot separate, such as the image
coordinate and the map position of a landmark seen in one photo only) are
reported with it.
Observations whose controllability c_i = M_ii/(Σ⁻¹)_ii is below
:data:`UNCONTROLLED` are reported as uncontrolled and not tested: their errors
do not show in the residuals.  (c_i equals r_i for uncorrelated observations;
with correlations r_i may be negative or exceed 1 and says nothing about
control, while c_i stays in [0, 1], as Σ_vv ≤ Σ.)

References: W. Baarda, *A testing procedure for use in geodetic networks*,
Netherlands Geodetic Commission, 1968; A. J. Pope, *The statistics of residuals
and the detection of outliers*, NOAA TR NOS 65, 1976; Niemeier 2008, ch. 13;
Teunissen, *Testing theory*, Delft 2000.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from adjust.errors import ProblemError
from adjust.stats.quantiles import chi2, norm, t   # the quantiles without importing scipy.stats (~1 s)

__all__ = ["Diagnostics", "GlobalTest", "ObservationTest", "UNCONTROLLED", "tau_critical"]

#: Controllability M_ii/(Σ⁻¹)_ii (the redundancy number for uncorrelated observations) below which
#: an observation counts as uncontrolled (its MDB exceeds δ₀/√0.01 = 10 δ₀ ≈ 41 σ at the defaults).
UNCONTROLLED = 0.01
#: Relative difference of two |w| below which they count as equal (hypotheses the data cannot tell apart).
TIE = 1e-9


def tau_critical(alpha, redundancy):
    """Critical value of Pope's τ with r degrees of freedom, two-sided α.

    τ = √r · t / √(r − 1 + t²) with t Student's on r − 1 degrees of freedom.
    """
    if redundancy < 2:
        return None
    q = t.isf(alpha / 2, redundancy - 1)     # isf: 1 − α/2 would round to 1 for a tiny α
    return float(np.sqrt(redundancy) * q / np.sqrt(redundancy - 1 + q * q))


@dataclass(frozen=True)
class GlobalTest:
    """Two-sided χ² test of the variance factor: r·σ̂0²/σ0² ~ χ²_r under H0."""

    statistic: float      # σ̂0² / σ0²
    lower: float          # χ²_r(α/2) / r
    upper: float          # χ²_r(1 − α/2) / r
    alpha: float
    dof: int

    @property
    def passed(self) -> bool:
        return self.lower <= self.statistic <= self.upper

    def to_dict(self):
        return {"statistic": self.statistic, "lower": self.lower, "upper": self.upper,
                "passed": self.passed, "alpha": self.alpha, "dof": self.dof}


@dataclass(frozen=True)
class ObservationTest:
    """Local test and reliability of one observation."""

    group: str
    index: int
    label: str
    residual: float
    sigma_residual: float
    redundancy_number: float
    w: float | None
    studentized: float | None
    estimated_error: float | None
    mdb: float | None
    external_reliability: dict | None   # {block name: shift vector}
    uncontrolled: bool
    flagged: bool = False

    def to_dict(self, shift_blocks=None):
        shift = None
        if self.external_reliability is not None:
            shift = {name: [float(v) for v in value] for name, value in self.external_reliability.items()
                     if shift_blocks is None or name in shift_blocks}
        return {"sigma_residual": self.sigma_residual, "w": self.w, "studentized": self.studentized,
                "estimated_error": self.estimated_error, "mdb": self.mdb, "flagged": self.flagged,
                "uncontrolled": self.uncontrolled, "mdb_shift": shift}


class Diagnostics:
    """Global and local tests of an :class:`~adjust.engine.result.AdjustmentResult`.

    Parameters
    ----------
    result : AdjustmentResult
    alpha : float
        Significance level of the global test (two-sided), default 0.05.
    alpha0, beta0 : float
        Significance level and power of the local tests (defaults 0.001, 0.80).
    reliability_blocks : sequence of str, optional
        Blocks whose shift under an MDB is reported (default: all estimated).
    reliability_scope : {"all", "concerned"}
        Report each observation's shift of every reliability block, or only of
        those it concerns: the blocks its group touches and, for the
        pseudo-observation of a stochastic block (a map coordinate), the blocks
        of the observations that use that block (the stations that see the
        landmark).  With many stations "all" is a u_R × n table that no one
        reads; the shift of a station its observation does not concern is
        second order.
    excluded : int
        Observations a robust adjustment has removed (weight 0); the global
        test uses r − excluded degrees of freedom.
    """

    def __init__(self, result, alpha=0.05, alpha0=0.001, beta0=0.80, reliability_blocks=None, excluded=0,
                 reliability_scope="all"):
        if reliability_scope not in ("all", "concerned"):
            raise ProblemError(f"reliability_scope must be 'all' or 'concerned', got {reliability_scope!r}")
        self.reliability_scope = reliability_scope
        for name, value in (("alpha", alpha), ("alpha0", alpha0), ("beta0", beta0)):
            if not 0 < value < 1:
                raise ProblemError(f"{name} must be in (0, 1), got {value}")
        self.result = result
        self.alpha, self.alpha0, self.beta0 = float(alpha), float(alpha0), float(beta0)
        #: observations effectively removed (robust weight 0): they carry no weight in vᵀPv and
        #: leave the global test's degrees of freedom
        self.excluded = int(excluded)
        adjustment = result.adjustment
        self.reliability_blocks = [b for b in (reliability_blocks or adjustment.columns) if b in adjustment.columns]

    @property
    def critical_value(self):
        """k = z(1 − α₀/2), the critical value of |w|."""
        return float(norm.isf(self.alpha0 / 2))     # isf: 1 − α0/2 would round to 1 for a tiny α0

    @property
    def tau_critical_value(self):
        """Critical value of |τ| at α₀ (None when r < 2)."""
        return tau_critical(self.alpha0, self.result.redundancy)

    @property
    def noncentrality(self):
        """δ₀ = z(1 − α₀/2) + z(β₀), the bias (in σ of w) detected with power β₀."""
        return self.critical_value + float(norm.ppf(self.beta0))

    @cached_property
    def global_test(self):
        """The global test, or None when r = 0."""
        r = self.result.redundancy - self.excluded
        if r <= 0:
            return None
        statistic = self.result.weighted_sum_of_squares / r / self.result.sigma0_prior ** 2
        return GlobalTest(float(statistic), float(chi2.ppf(self.alpha / 2, r) / r),
                          float(chi2.isf(self.alpha / 2, r) / r), self.alpha, r)

    @cached_property
    def observations(self):
        """An :class:`ObservationTest` for every observation, groups in order, pseudo-observations last."""
        result = self.result
        adjustment = result.adjustment
        delta0 = self.noncentrality
        # τ needs σ̂0 > 0 (exact data give σ̂0 = 0 up to rounding, and τ is then undefined)
        exact = not result.variance_factor or result.weighted_sum_of_squares <= result.rounding_floor
        ratio = None if exact else result.sigma0_prior / np.sqrt(result.variance_factor)
        reliability = {name: np.arange(adjustment.columns[name].start, adjustment.columns[name].stop)
                       for name in self.reliability_blocks}
        priors = {g.name for g in adjustment.prior_groups}
        users = {}
        for g in adjustment.groups:            # {block: the reliability blocks of the groups that use it}
            used = [b for b in dict.fromkeys(g.blocks) if b in reliability]
            for b in g.blocks:
                users.setdefault(b, set()).update(used)
        concerned = {}                  # {group: the reliability blocks whose shift it reports}
        for group in adjustment.all_groups:
            concerned[group.name] = list(reliability)
            if self.reliability_scope == "concerned":
                touched = set(group.blocks)
                if group.name in priors:
                    touched |= {b for block in group.blocks for b in users.get(block, ())}
                concerned[group.name] = [name for name in reliability if name in touched]
        # Σ_xx[R, g] Aᵀ_g Σ⁻¹: the shift of each reliability block per unit error of each observation,
        # for all the groups a block concerns in a few calls (thousands of landmarks, one photo)
        influences = {group.name: {} for group in adjustment.all_groups}
        for name, cols in reliability.items():
            batch = [g.name for g in adjustment.all_groups if name in concerned[g.name]]
            for g, effect in zip(batch, result.influences(batch, cols) if batch else ()):
                influences[g][name] = effect
        tests = []
        for group in adjustment.all_groups:
            v = result.residuals(group.name)
            weighted_v = result.weighted_residuals(group.name)              # Σ⁻¹ v
            m = result.test_weights(group.name)                             # (Σ⁻¹ Σ_vv Σ⁻¹)_ii
            numbers = result.redundancy_numbers(group.name)                 # (Σ_vv Σ⁻¹)_ii
            control = result.controllability(group.name)                    # M_ii/(Σ⁻¹)_ii, = r_i if uncorrelated
            variances = result.sigma0_prior ** 2 * result.residual_cofactor_diagonal(group.name)   # (Σ_vv)_ii
            influence = {name: influences[group.name][name] for name in concerned[group.name]}
            for i, label in enumerate(group.labels):
                uncontrolled = bool(control[i] < UNCONTROLLED or m[i] <= 0)
                if uncontrolled:
                    w = tau = error = mdb = None
                    shift = None
                else:
                    root = float(np.sqrt(m[i]))
                    w = float(weighted_v[i] / root)
                    tau = None if ratio is None else float(w * ratio)
                    error = float(-weighted_v[i] / m[i])
                    mdb = float(delta0 / root)
                    shift = {name: effect[:, i] * mdb for name, effect in influence.items()}  # Σ_xx Aᵀ Σ⁻¹ e_i ∇₀
                tests.append(ObservationTest(group.name, i, label, float(v[i]),
                                             float(np.sqrt(max(variances[i], 0.0))), float(numbers[i]),
                                             w, tau, error, mdb, shift, uncontrolled))
        flagged = self._snoop(tests)
        if flagged is not None:
            test = tests[flagged]
            tests[flagged] = ObservationTest(**{**test.__dict__, "flagged": True})
        return tests

    def _snoop(self, tests):
        """Index of the largest |w| beyond the critical value, or None.

        Equal |w| (to :data:`TIE`) means hypotheses that the data cannot tell apart (see
        :meth:`alternatives`); the first in order wins — observations before the
        pseudo-observations of stochastic blocks, so a measurement is suspected
        before the prior information.
        """
        scores = [abs(tst.w) if tst.w is not None else -1.0 for tst in tests]
        largest = max(scores, default=-1.0)
        if largest <= self.critical_value:
            return None
        return next(i for i, score in enumerate(scores) if score >= largest * (1 - TIE))

    def correlations(self, test):
        """Correlation of every observation's w with the w of ``test``: ρ_ij = M_ij / √(M_ii M_jj).

        M = Σ⁻¹ Σ_vv Σ⁻¹ over the whole problem (its off-diagonal blocks −Σ⁻¹ A Σ_xx Aᵀ Σ⁻¹
        included); |ρ| ≈ 1 means two alternative hypotheses that no test can separate
        (Baarda's separability) — e.g. a wrong image coordinate and a wrong map position of a
        landmark that only one photo sees.
        """
        result = self.result
        adjustment = result.adjustment
        rows = adjustment.rows[test.group]
        z = np.zeros(adjustment.n_observations)
        unit = np.zeros(rows.stop - rows.start)
        unit[test.index] = 1.0
        z[rows] = adjustment.whiten(test.group, unit)                                # L⁻¹ e_i
        design = result.design
        reduced = z - design @ result.normal_equations.apply_inverse(design.T @ z)
        column, diagonal = {}, {}
        for tst in self.observations:
            if tst.w is None:
                continue
            if tst.group not in column:                                            # L⁻ᵀ (I − H̃) L⁻¹ e_i
                g, factor = adjustment.rows[tst.group], adjustment.diagonal_factor(tst.group)
                column[tst.group] = (reduced[g] / factor if factor is not None else
                                     adjustment.inverse_cholesky(tst.group).T @ reduced[g])
            diagonal[(tst.group, tst.index)] = (self.noncentrality / tst.mdb) ** 2  # M_jj, as mdb = δ0/√M_jj
        m_ii = diagonal[(test.group, test.index)]
        return {(tst.group, tst.index): float(column[tst.group][tst.index] / np.sqrt(m_ii * diagonal[(tst.group,
                                                                                                     tst.index)]))
                for tst in self.observations if tst.w is not None}

    def alternatives(self, test, threshold=0.99):
        """Other observations whose test is correlated with ``test``'s by |ρ| ≥ ``threshold``."""
        rho = self.correlations(test)
        return [tst for tst in self.observations
                if (tst.group, tst.index) != (test.group, test.index) and abs(rho.get((tst.group, tst.index), 0))
                >= threshold]

    @property
    def flagged(self):
        """The observation data snooping flags, or None."""
        return next((tst for tst in self.observations if tst.flagged), None)

    def to_dict(self):
        """Summary figures of the testing (the per-observation figures go with each observation)."""
        flagged = self.flagged
        summary = None
        if flagged is not None:
            summary = {"group": flagged.group, "label": flagged.label, "w": flagged.w,
                       "estimated_error": flagged.estimated_error,
                       "indistinguishable_from": [{"group": t.group, "label": t.label}
                                                  for t in self.alternatives(flagged)]}
        return {"alpha0": self.alpha0, "beta0": self.beta0, "critical_value": self.critical_value,
                "tau_critical_value": self.tau_critical_value, "noncentrality": self.noncentrality,
                "flagged": summary}
