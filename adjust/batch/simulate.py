"""Monte Carlo check of a problem's predicted precision: :func:`simulate`.

The truth is the adjusted problem: the file is solved once and its
observations are replaced by their adjusted values (image coordinates
u + v, landmark positions ℓ̂), so that the truth problem fits exactly and its
station X̃ and a-priori covariance Σ_XX = σ0² Q_XX are the predictions.  N
observation sets are drawn from the stated covariances around the truth
(:func:`perturbed_copies`: u ~ N(ũ, Σ_u) per photo, ℓ ~ N(ℓ̃, Σ_ℓ) per
stochastic landmark, jointly for the landmarks of a ``[[landmark_covariance]]``
block) and all N are solved, each from the adjusted station as its start, by :func:`adjust.batch.many.solve_many`.  Then, at
significance α split evenly over the tests (Bonferroni):

* **covariance** — the likelihood-ratio test of H0: Σ = Σ_XX on the empirical
  covariance S (ν = N − 1 degrees of freedom), with Bartlett's correction
  (Rencher & Christensen, *Methods of Multivariate Analysis*, 3rd ed., §7.2.2)::

      u = ν [ln|Σ_XX| − ln|S| + tr(S Σ_XX⁻¹) − p],
      u′ = [1 − (2p + 1 − 2/(p + 1)) / (6ν − 1)] u  ~  χ²_{p(p+1)/2};

* **covariance elements** — each element S_ij inside its band
  Σ_ij ± z · √((Σ_ij² + Σ_ii Σ_jj)/ν), the sampling standard deviation of an
  empirical covariance element of a normal sample (Anderson, *An
  Introduction to Multivariate Statistical Analysis*, 3rd ed., §3.4), z the
  normal quantile Bonferroni-split over the p(p+1)/2 elements;
* **σ̂0² mean** — the mean of σ̂0²/σ0² is 1 ± z √(2/r) / √N (χ²_r / r has
  variance 2/r);
* **σ̂0² distribution** — r σ̂0²/σ0² ~ χ²_r, Kolmogorov–Smirnov test.

The mean station is reported against X̃ with N (x̄ − X̃)ᵀ Σ_XX⁻¹ (x̄ − X̃) ~ χ²_p
as information only: the estimator's bias is of second order in σ/distance
and not part of the predicted precision.  Problems with r = 0 have no σ̂0²
tests.  Supported: photos with one image coordinate per landmark (projective
or calibrated cameras), no survey observations.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy import stats

import adjust.about as about
from adjust.batch.many import noisy_copies, solve_many
from adjust.location.stack import stacked_solver
from adjust.errors import ProblemError, SolveError

__all__ = ["simulate", "perturbed_copies", "solve_runs", "covariance_tests", "variance_factor_tests",
           "MonteCarlo", "RUNS_PER_TASK"]

#: Runs per task when the runs go to a cluster (a few stacks of :func:`solve_many` each).
RUNS_PER_TASK = 2000


def _check(problem):
    if problem.survey or not problem.photos or any(p.camera not in ("projective", "calibrated")
                                                   for p in problem.photos):
        raise ProblemError(f"{problem.source}: the Monte Carlo takes photos of projective or calibrated cameras "
                           f"and no survey observations")


def perturbed_copies(problem, count, seed=0):
    """:func:`adjust.batch.many.noisy_copies` of a problem :func:`simulate` takes (see there for the draws)."""
    _check(problem)
    return noisy_copies(problem, count, seed)


def _truth(problem):
    """The problem with its observations replaced by their adjusted values, and its solution."""
    fitted = solve_many([problem])[0]
    # the residuals are in the photos' order: ``u + v`` are the adjusted image coordinates of each photo
    residuals = np.split(fitted.residuals, np.cumsum([len(p.u) for p in problem.photos])[:-1])
    photos = tuple(replace(p, u=p.u + v) for p, v in zip(problem.photos, residuals))
    landmarks = {k: replace(lm, xy=fitted.landmark_estimates[k].xy.copy()) for k, lm in problem.landmarks.items()}
    # The runs start from the adjusted stations: the start is not under test, and the batch's closed-form
    # start is rejected for most noisy problems with r > 0 (then a Python search over subsets, ~70 ms each).
    stations = {k: replace(st, xy0=fitted.stations[k].xy.copy()) if k in fitted.stations else st
                for k, st in problem.stations.items()}
    truth = replace(problem, photos=photos, landmarks=landmarks, stations=stations)
    return truth, solve_many([truth])[0]


def solve_runs(problems):
    """Station (N, 2) and σ̂0²/σ0² (N,) of each problem, NaN where it cannot be solved (a task's work)."""
    xy = np.full((len(problems), 2), np.nan)
    ratio = np.full(len(problems), np.nan)
    for i, result in enumerate(solve_many(problems, errors="return")):
        if isinstance(result, SolveError):
            continue
        xy[i] = result.xy
        if result.variance_factor is not None:
            ratio[i] = result.variance_factor / result.problem.sigma0 ** 2
    return xy, ratio


def simulate(problem, runs, seed=0, alpha=0.01, mapper=None, progress=None):
    """Monte Carlo of ``runs`` perturbed copies of ``problem``: the :class:`MonteCarlo` comparison.

    Parameters
    ----------
    problem : Problem
    runs : int
        N, the number of simulated observation sets (≥ 10).
    seed : int
        Seed of the draws (the result depends on it and on nothing else).
    alpha : float
        Family-wise significance level of the tests (split evenly over them).
    mapper : callable, optional
        ``mapper(function, chunks)`` → the results in order; by default in this process.
        :func:`adjust.batch.distributed.cluster_map` sends the chunks of runs to a Dask cluster.
    progress : callable, optional
        ``progress(done, runs)`` as the chunks of runs come back (in this process after each chunk
        of ``RUNS_PER_TASK``; a mapper that returns a list reports them all at its end).
    """
    _check(problem)
    if runs < 10:
        raise ProblemError(f"runs: at least 10 runs are needed, got {runs}")
    if not 0 < alpha < 1:
        raise ProblemError(f"alpha must be between 0 and 1, got {alpha}")
    truth, predicted = _truth(problem)
    copies = perturbed_copies(truth, runs, seed)
    chunks = [copies[i:i + RUNS_PER_TASK] for i in range(0, runs, RUNS_PER_TASK)]
    parts = []
    for part in (mapper or map)(solve_runs, chunks):
        parts.append(part)
        if progress is not None:
            progress(min(len(parts) * RUNS_PER_TASK, runs), runs)
    xy = np.concatenate([p[0] for p in parts])
    ratio = np.concatenate([p[1] for p in parts])
    return MonteCarlo(problem.source, runs, seed, alpha, predicted.station_id, predicted.xy.copy(),
                      predicted.covariance.copy(), predicted.redundancy, xy, ratio, problem.source_sha256,
                      about.made_by(stacked_solver()))


def covariance_tests(samples, truth, predicted, alpha):
    """The covariance tests of the module docstring, each at level ``alpha``: a dict of dicts."""
    count, p = samples.shape
    nu = count - 1
    empirical = np.cov(samples, rowvar=False).reshape(p, p)
    inverse = np.linalg.inv(predicted)
    u = nu * (np.linalg.slogdet(predicted)[1] - np.linalg.slogdet(empirical)[1]
              + np.trace(empirical @ inverse) - p)
    corrected = (1 - (2 * p + 1 - 2 / (p + 1)) / (6 * nu - 1)) * u
    dof = p * (p + 1) // 2
    p_value = float(stats.chi2.sf(corrected, dof))
    rows, cols = np.triu_indices(p)
    sd = np.sqrt((predicted[rows, cols] ** 2 + predicted[rows, rows] * predicted[cols, cols]) / nu)
    z = stats.norm.isf(alpha / (2 * rows.size))
    deviation = (empirical[rows, cols] - predicted[rows, cols]) / sd
    mean = samples.mean(axis=0)
    offset = mean - truth
    bias = float(count * offset @ inverse @ offset)
    return {
        "empirical": empirical,
        "likelihood_ratio": {"statistic": float(corrected), "dof": dof, "p_value": p_value,
                             "passed": bool(p_value >= alpha)},
        "elements": {"indices": [[int(i), int(j)] for i, j in zip(rows, cols)],
                     "empirical": empirical[rows, cols].tolist(), "predicted": predicted[rows, cols].tolist(),
                     "band_halfwidth": (z * sd).tolist(), "z": deviation.tolist(),
                     "passed": bool(np.all(np.abs(deviation) <= z))},
        "mean": {"mean": mean.tolist(), "offset": offset.tolist(), "statistic": bias, "dof": p,
                 "p_value": float(stats.chi2.sf(bias, p))},
    }


def variance_factor_tests(ratios, redundancy, alpha):
    """σ̂0² tests of the module docstring (``ratios`` = σ̂0²/σ0² of the runs), each at level ``alpha``."""
    count = ratios.size
    mean = float(ratios.mean())
    band = float(stats.norm.isf(alpha / 2) * np.sqrt(2 / redundancy / count))
    ks = stats.kstest(redundancy * ratios, stats.chi2(redundancy).cdf)
    return {"mean": {"mean": mean, "expected": 1.0, "band_halfwidth": band, "sd": float(np.std(ratios, ddof=1)),
                     "sd_expected": float(np.sqrt(2 / redundancy)),
                     "passed": bool(abs(mean - 1) <= band)},
            "ks": {"statistic": float(ks.statistic), "p_value": float(ks.pvalue), "dof": redundancy,
                   "passed": bool(ks.pvalue >= alpha)}}


@dataclass(frozen=True)
class MonteCarlo:
    """The runs of :func:`simulate` and their comparison with the predictions."""

    source: str
    runs: int
    seed: int
    alpha: float
    station_id: str
    truth: np.ndarray             #: X̃, the truth problem's station [m]
    predicted: np.ndarray         #: Σ_XX, its a-priori covariance [m²]
    redundancy: int
    stations: np.ndarray          #: (N, 2) the runs' stations, NaN where a run failed
    variance_ratios: np.ndarray   #: (N,) σ̂0²/σ0², NaN where a run failed or r = 0
    source_sha256: str = ""       #: of the input's bytes (empty: not read from a file)
    made_by: dict | None = None   #: program, version, date, solver (:func:`adjust.about.made_by`)

    @property
    def solved(self):
        """Mask of the runs that were solved."""
        return np.all(np.isfinite(self.stations), axis=1)

    @property
    def n_tests(self):
        """Tests the level α is split over: 2 (covariance) + 2 (σ̂0²) when r > 0."""
        return 2 + (2 if self.redundancy > 0 else 0)

    def tests(self):
        """{"covariance": …, "variance_factor": … or None}, each test at α / :attr:`n_tests`."""
        level = self.alpha / self.n_tests
        good = self.solved
        if good.sum() < 10:
            raise SolveError(f"{self.source}: only {int(good.sum())} of {self.runs} runs could be solved")
        out = {"covariance": covariance_tests(self.stations[good], self.truth, self.predicted, level),
               "variance_factor": None}
        if self.redundancy > 0:
            out["variance_factor"] = variance_factor_tests(self.variance_ratios[good], self.redundancy, level)
        return out

    def passed(self, tests=None):
        """Whether every test passes."""
        tests = tests or self.tests()
        checks = [tests["covariance"]["likelihood_ratio"]["passed"], tests["covariance"]["elements"]["passed"]]
        if tests["variance_factor"] is not None:
            checks += [tests["variance_factor"]["mean"]["passed"], tests["variance_factor"]["ks"]["passed"]]
        return all(checks)

    def to_dict(self):
        """The JSON of ``adjust simulate --json``."""
        tests = self.tests()
        covariance = dict(tests["covariance"])
        covariance["empirical"] = covariance["empirical"].tolist()
        return {"source": self.source, "source_sha256": self.source_sha256 or None, "made_by": self.made_by,
                "runs": self.runs, "solved": int(self.solved.sum()), "seed": self.seed,
                "alpha": self.alpha, "alpha_per_test": self.alpha / self.n_tests, "station": self.station_id,
                "truth": self.truth.tolist(), "predicted_covariance": self.predicted.tolist(),
                "redundancy": self.redundancy, "covariance": covariance,
                "variance_factor": tests["variance_factor"], "passed": self.passed(tests)}

    def summary(self):
        """A plain-text report."""
        tests = self.tests()
        cov = tests["covariance"]
        verdict = lambda ok: "pass" if ok else "FAIL"   # noqa: E731
        x, y = self.truth
        lines = [f"Monte Carlo of {self.source}: {int(self.solved.sum())} of {self.runs} runs solved "
                 f"(seed {self.seed}); station {self.station_id} = ({x:.3f}, {y:.3f}) m, r = {self.redundancy}",
                 f"tests at α = {self.alpha:g} (family-wise; {self.alpha / self.n_tests:g} each)",
                 f"{'':4}{'element':10}{'predicted':>14}{'empirical':>14}{'band ±':>12}{'z':>8}"]
        names = {(0, 0): "σx²", (0, 1): "σxy", (1, 1): "σy²"}
        el = cov["elements"]
        for (i, j), pred, emp, band, z in zip(el["indices"], el["predicted"], el["empirical"], el["band_halfwidth"],
                                              el["z"]):
            lines.append(f"{'':4}{names.get((i, j), f'Σ{i}{j}'):10}{pred:14.6g}{emp:14.6g}{band:12.4g}{z:8.2f}")
        lr = cov["likelihood_ratio"]
        lines.append(f"covariance, elements in their bands: {verdict(el['passed'])}")
        lines.append(f"covariance, likelihood ratio Σ = Σ_XX: u′ = {lr['statistic']:.3f} ~ χ²_{lr['dof']}, "
                     f"p = {lr['p_value']:.4f}: {verdict(lr['passed'])}")
        mean = cov["mean"]
        lines.append(f"mean station − truth = ({mean['offset'][0]:.4f}, {mean['offset'][1]:.4f}) m, "
                     f"N·dᵀΣ⁻¹d = {mean['statistic']:.3f} ~ χ²_{mean['dof']}, p = {mean['p_value']:.4f} "
                     f"(information: second-order bias)")
        vf = tests["variance_factor"]
        if vf is None:
            lines.append("σ̂0²: r = 0, no test")
        else:
            lines.append(f"σ̂0²/σ0² mean {vf['mean']['mean']:.4f}, expected 1 ± {vf['mean']['band_halfwidth']:.4f}: "
                         f"{verdict(vf['mean']['passed'])}")
            lines.append(f"r·σ̂0²/σ0² ~ χ²_{vf['ks']['dof']}: KS D = {vf['ks']['statistic']:.4f}, "
                         f"p = {vf['ks']['p_value']:.4f}: {verdict(vf['ks']['passed'])}")
        lines.append(f"result: {'PASS' if self.passed(tests) else 'FAIL'}")
        if self.made_by is not None:
            lines.append(f"made by {about.made_by_text(self.made_by, self.source_sha256)}")
        return "\n".join(lines) + "\n"
