"""Benchmark: solve_many against loops over scipy.optimize.least_squares and pyceres, and the design search.

Run:  python benchmarks/batch.py [--count 20000] [--loop-count 300] [--repeat 3]
                                 [--problem examples/design_candidates.toml --first 8]

The problems are perturbed copies of examples/barcelona_port.toml (five
stochastic landmarks, σ 3 m, re-drawn; image coordinates σ 2 units, re-drawn;
one projective photo; r = 0, so the closed-form start is the solution and one
Gauss-Newton step confirms it) or of ``--problem`` (``--first 8`` of the
design candidates: r = 3, several iterations): station, κ, c, u0 and the ten landmark coordinates
unknown, full covariance.  Every method solves the same whitened Gauss-Markov
problem with an analytic Jacobian and returns the station and the full
covariance (Jᵀ J)⁻¹; the loops get the batched initial values for free (not
timed), the batch computes its own.  The loops run over the first
``--loop-count`` problems, solve_many over all ``--count``; the best of
``--repeat`` runs is reported (the machine is shared).

Two kinds of loop peers.  The *plain* loops call :class:`Whitened`, a numpy
model (about 75 µs a residual call) and, for pyceres, ``pyceres.Covariance``.
The *expert* loops (``loop, expert: …``) are what someone who writes a loop for
speed would write: the same model compiled with numba (scalar loops,
preallocated outputs, about 1–2 µs a call), the covariance (JᵀJ)⁻¹ of the final
Jacobian compiled too, and scipy ``least_squares`` (lm), ``leastsq`` (MINPACK
without least_squares' wrapper) or pyceres DENSE_QR driving it, from the same
closed-form starts.  Every loop's stations and covariances are compared with
the batch's (printed above the table).

BLAS threads are set to 1 before numpy is imported: these are 15 × 15
matrices, and on a shared 2-core machine multi-threaded OpenBLAS makes each
tiny call wait for a busy core (the single path then takes 50× longer).
"""

import os

for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy.optimize import least_squares  # noqa: E402

import adjust  # noqa: E402
from adjust.batch.many import noisy_copies  # noqa: E402
from adjust.location.stack import CHUNK, kernel_engine, pack_stack, prepare_stack  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent



def unperturbed(path, first=None):
    """The (one-photo, projective) problem in ``path``, with its photo's first landmarks."""
    base = adjust.load(path)
    if first is not None:
        photo = base.photos[0]
        keep = photo.landmarks[:first]
        base = dataclasses.replace(
            base, landmarks={k: base.landmarks[k] for k in keep},
            photos=(photo.select(range(first)),))
    return base


def problems(count, path, first=None, seed=1):
    """``count`` noisy copies of the (one-photo, projective) problem in ``path``, with its first landmarks."""
    return noisy_copies(unperturbed(path, first), count, seed)


def calibrated_copies(copies, source):
    """The problems with their photo calibrated: c and u0 held at the values adjust.solve gives ``source``, the
    unperturbed problem the copies are drawn around — the simulation's truth (the first copy's, used before,
    were 3 % off on example 1: a miscalibrated camera, whose starts and iterations are another matter)."""
    camera = adjust.solve(source).cameras[source.photos[0].id].parameters
    c, u0 = camera["principal_distance"].value, camera["principal_point"].value
    return [dataclasses.replace(p, photos=(dataclasses.replace(p.photos[0], camera="calibrated", focal=c,
                                                               principal_point=u0),)) for p in copies]


class Whitened:
    """One problem's whitened residuals r(x) = L⁻¹(f(x) − l) and Jacobian, x = (X, κ, c, u0, ℓ₁ … ℓ₅)."""

    def __init__(self, u, u_covariance, landmarks, landmark_covariance):
        self.u, self.prior = u, landmarks.ravel()
        self.n = len(u)
        self.u_root = np.linalg.inv(np.linalg.cholesky(u_covariance))
        self.prior_root = np.zeros((2 * self.n, 2 * self.n))
        for i, cov in enumerate(landmark_covariance):
            self.prior_root[2 * i:2 * i + 2, 2 * i:2 * i + 2] = np.linalg.inv(np.linalg.cholesky(cov))

    def residuals(self, x):
        d = x[5:].reshape(-1, 2) - x[:2]
        a = np.array([np.cos(x[2]), np.sin(x[2])])
        predicted = x[4] + x[3] * (d[:, 0] * a[1] - d[:, 1] * a[0]) / (d @ a)
        return np.concatenate([self.u_root @ (predicted - self.u), self.prior_root @ (x[5:] - self.prior)])

    def jacobian(self, x):
        n = self.n
        d = x[5:].reshape(-1, 2) - x[:2]
        a = np.array([np.cos(x[2]), np.sin(x[2])])
        tangent = (d[:, 0] * a[1] - d[:, 1] * a[0]) / (d @ a)
        c_secant2 = x[3] * (1 + tangent ** 2)
        g = (c_secant2 / np.einsum("ij,ij->i", d, d))[:, None] * np.column_stack([d[:, 1], -d[:, 0]])
        jac_u = np.zeros((n, 5 + 2 * n))
        jac_u[:, 0:2], jac_u[:, 2], jac_u[:, 3], jac_u[:, 4] = -g, c_secant2, tangent, 1.0
        jac_u[np.arange(n), 5 + 2 * np.arange(n)] = g[:, 0]
        jac_u[np.arange(n), 6 + 2 * np.arange(n)] = g[:, 1]
        jac_p = np.hstack([np.zeros((2 * n, 5)), self.prior_root])
        return np.vstack([self.u_root @ jac_u, jac_p])


def whitened(problem):
    photo = problem.photos[0]
    landmarks = np.array([problem.landmarks[k].xy for k in photo.landmarks])
    covariance = np.array([problem.landmarks[k].covariance for k in photo.landmarks])
    return Whitened(photo.u, photo.covariance, landmarks, covariance)


def start_vector(stack, i):
    return np.concatenate([stack.station[i], [stack.kappa[i]], stack.interior[i], stack.landmarks[i].ravel()])


def scipy_loop(models, starts):
    out = []
    for model, x0 in zip(models, starts):
        fit = least_squares(model.residuals, x0, jac=model.jacobian, method="lm", xtol=1e-12, ftol=1e-12)
        out.append((fit.x[:2], np.linalg.inv(fit.jac.T @ fit.jac)[:2, :2]))
    return out


def pyceres_loop(models, starts):
    import pyceres

    class Cost(pyceres.CostFunction):
        def __init__(self, model):
            pyceres.CostFunction.__init__(self)
            self.model = model
            self.set_num_residuals(3 * model.n)
            self.set_parameter_block_sizes([5 + 2 * model.n])

        def Evaluate(self, parameters, residuals, jacobians):   # noqa: N802 (Ceres's name)
            x = parameters[0]
            residuals[:] = self.model.residuals(x)
            if jacobians is not None and jacobians[0] is not None:
                jacobians[0][:] = self.model.jacobian(x).ravel()
            return True

    options = pyceres.SolverOptions()
    options.linear_solver_type = pyceres.LinearSolverType.DENSE_QR
    options.function_tolerance = options.parameter_tolerance = 1e-12
    options.logging_type = pyceres.LoggingType.SILENT
    covariance_options = pyceres.CovarianceOptions()
    out = []
    for model, x0 in zip(models, starts):
        x = x0.copy()
        problem = pyceres.Problem()
        problem.add_residual_block(Cost(model), None, [x])
        summary = pyceres.SolverSummary()
        pyceres.solve(options, problem, summary)
        covariance = pyceres.Covariance(covariance_options)
        covariance.compute([(x, x)], problem)
        out.append((x[:2].copy(), np.asarray(covariance.get_covariance_block(x, x))[:2, :2]))
    return out


def _compiled_model():
    """The whitened residuals and Jacobian of :class:`Whitened` compiled with numba (the expert peers' model).

    Scalar loops, no temporaries beyond the outputs: what someone who writes a loop over scipy or pyceres
    for speed would write.  Compiled on first call (the warm-up is not timed).
    """
    import numba

    @numba.njit(cache=True)
    def residuals(x, u, u_root, prior, prior_root, out):
        n = u.size
        ca, sa = np.cos(x[2]), np.sin(x[2])
        predicted = np.empty(n)
        for i in range(n):
            dx, dy = x[5 + 2 * i] - x[0], x[6 + 2 * i] - x[1]
            predicted[i] = x[4] + x[3] * (dx * sa - dy * ca) / (dx * ca + dy * sa) - u[i]
        for i in range(n):
            acc = 0.0
            for j in range(i + 1):                      # u_root is lower-triangular (L⁻¹)
                acc += u_root[i, j] * predicted[j]
            out[i] = acc
        for i in range(2 * n):
            acc = 0.0
            for j in range(2 * n):
                acc += prior_root[i, j] * (x[5 + j] - prior[j])
            out[n + i] = acc
        return out

    @numba.njit(cache=True)
    def jacobian(x, u, u_root, prior, prior_root, out):
        n = u.size
        ca, sa = np.cos(x[2]), np.sin(x[2])
        raw = np.zeros((n, 5 + 2 * n))
        for i in range(n):
            dx, dy = x[5 + 2 * i] - x[0], x[6 + 2 * i] - x[1]
            tangent = (dx * sa - dy * ca) / (dx * ca + dy * sa)
            c_secant2 = x[3] * (1.0 + tangent * tangent)
            k = c_secant2 / (dx * dx + dy * dy)
            gx, gy = k * dy, -k * dx
            raw[i, 0], raw[i, 1], raw[i, 2], raw[i, 3], raw[i, 4] = -gx, -gy, c_secant2, tangent, 1.0
            raw[i, 5 + 2 * i], raw[i, 6 + 2 * i] = gx, gy
        out[:] = 0.0
        for i in range(n):
            for j in range(i + 1):
                w = u_root[i, j]
                for c in range(5 + 2 * n):
                    out[i, c] += w * raw[j, c]
        for i in range(2 * n):
            for j in range(2 * n):
                out[n + i, 5 + j] = prior_root[i, j]
        return out

    @numba.njit(cache=True)
    def station_covariance(j):
        """The station's 2 × 2 block of (JᵀJ)⁻¹."""
        return np.linalg.inv(j.T @ j)[:2, :2].copy()

    return residuals, jacobian, station_covariance


def expert_scipy_loop(models, starts, function="least_squares"):
    """scipy least_squares (lm) or leastsq (MINPACK) on the compiled model; (JᵀJ)⁻¹ of the final J, compiled."""
    from scipy.optimize import leastsq

    residuals, jacobian, station_covariance = _compiled_model()
    out = []
    for model, x0 in zip(models, starts):
        data = (model.u, model.u_root, model.prior, model.prior_root)
        r_out, j_out = np.empty(3 * model.n), np.empty((3 * model.n, 5 + 2 * model.n))

        def fun(x):
            return residuals(x, *data, r_out)

        def jac(x):
            return jacobian(x, *data, j_out)

        if function == "least_squares":
            x = least_squares(fun, x0, jac=jac, method="lm", xtol=1e-12, ftol=1e-12).x
        else:
            x = leastsq(fun, x0, Dfun=jac, xtol=1e-12, ftol=1e-12)[0]
        out.append((x[:2].copy(), station_covariance(jac(x))))
    return out


def expert_pyceres_loop(models, starts):
    """pyceres (DENSE_QR) with the compiled model in its cost function; (JᵀJ)⁻¹ of the final J, compiled."""
    import pyceres

    residuals, jacobian, station_covariance = _compiled_model()

    class Cost(pyceres.CostFunction):
        def __init__(self, model):
            pyceres.CostFunction.__init__(self)
            self.data = (model.u, model.u_root, model.prior, model.prior_root)
            self.j = np.empty((3 * model.n, 5 + 2 * model.n))
            self.set_num_residuals(3 * model.n)
            self.set_parameter_block_sizes([5 + 2 * model.n])

        def Evaluate(self, parameters, r, jacobians):   # noqa: N802 (Ceres's name)
            x = parameters[0]
            residuals(x, *self.data, r)
            if jacobians is not None and jacobians[0] is not None:
                jacobians[0][:] = jacobian(x, *self.data, self.j).ravel()
            return True

    options = pyceres.SolverOptions()
    options.linear_solver_type = pyceres.LinearSolverType.DENSE_QR
    options.function_tolerance = options.parameter_tolerance = 1e-12
    options.logging_type = pyceres.LoggingType.SILENT
    out = []
    for model, x0 in zip(models, starts):
        x = x0.copy()
        problem = pyceres.Problem()
        cost = Cost(model)
        problem.add_residual_block(cost, None, [x])
        summary = pyceres.SolverSummary()
        pyceres.solve(options, problem, summary)
        out.append((x[:2].copy(), station_covariance(jacobian(x, *cost.data, cost.j))))
    return out


def best_of(repeat, function, *args):
    """(best wall time, best CPU time of this process, result) of ``repeat`` runs."""
    walls, cpus, result = [], [], None
    for _ in range(repeat):
        wall, cpu = time.perf_counter(), time.process_time()
        result = function(*args)
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return min(walls), min(cpus), result


def arrays_path(stack, engine="compiled", threads=1, chunk=CHUNK):
    """prepare_stack + solve_stack of ``engine`` on the packed arrays, in chunks as solve_many does."""
    arrays = (stack.u, stack.u_covariance, stack.landmarks, stack.landmark_covariance)
    solve_stack = kernel_engine(engine, threads)[1]
    return [solve_stack(prepare_stack(*(a[i:i + chunk] for a in arrays), engine=engine, threads=threads)[0])
            for i in range(0, len(stack.u), chunk)]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=20000, help="problems for solve_many (20000)")
    parser.add_argument("--loop-count", type=int, default=300, help="problems for each loop (300)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each, best kept (3)")
    parser.add_argument("--problem", default=str(ROOT / "examples" / "barcelona_port.toml"),
                        help="one-photo projective problem to copy (examples/barcelona_port.toml)")
    parser.add_argument("--first", type=int, help="keep only the photo's first N landmarks")
    args = parser.parse_args(argv)
    batch_problems = problems(args.count, args.problem, args.first)
    print(f"{os.path.relpath(args.problem, ROOT)}{'' if args.first is None else f' (first {args.first} landmarks)'}: "
          f"{len(batch_problems[0].photos[0].landmarks)} landmarks")
    loop_problems = batch_problems[:args.loop_count]
    models = [whitened(p) for p in loop_problems]
    loop_stack, _ = pack_stack(loop_problems, "projective")
    starts = [start_vector(loop_stack, i) for i in range(len(loop_problems))]

    rows = []
    stack = pack_stack(batch_problems, "projective")[0]
    first = best_of(1, arrays_path, stack)          # the kernels' compilation, or their load from the disk cache
    t_arrays = best_of(args.repeat, arrays_path, stack)
    rows.append(("arrays, compiled: initial values + Gauss-Newton + covariance + statistics", args.count)
                + t_arrays[:2])
    solved = t_arrays[2][0]
    t_threads = best_of(args.repeat, arrays_path, stack, "compiled", 2)
    rows.append(("arrays, compiled, threads=2 (both cores; wall is what counts)", args.count) + t_threads[:2])
    t_numpy = best_of(args.repeat, arrays_path, stack, "numpy")
    rows.append(("arrays, numpy (engine='numpy'): the same, vectorised over the problems", args.count)
                + t_numpy[:2])
    t_many = best_of(args.repeat, adjust.solve_many, batch_problems)
    results = t_many[2]
    rows.append(("solve_many (Problem objects → BatchResult)", args.count) + t_many[:2])
    calibrated = calibrated_copies(batch_problems, unperturbed(args.problem, args.first))
    t_calibrated = best_of(args.repeat, adjust.solve_many, calibrated)
    rows.append(("solve_many, the same calibrated (c, u0 held at the unperturbed problem's)", args.count)
                + t_calibrated[:2])
    t_pack = best_of(args.repeat, lambda: [pack_stack(batch_problems[i:i + CHUNK], "projective")
                                           for i in range(0, args.count, CHUNK)])
    rows.append(("  of which packing + initial values", args.count) + t_pack[:2])
    t_scipy = best_of(args.repeat, scipy_loop, models, starts)
    scipy_results = t_scipy[2]
    rows.append(("loop: scipy least_squares (lm, analytic J) + (JᵀJ)⁻¹", args.loop_count) + t_scipy[:2])
    t_ceres = best_of(args.repeat, pyceres_loop, models, starts)
    ceres_results = t_ceres[2]
    rows.append(("loop: pyceres (DENSE_QR, analytic J) + Covariance", args.loop_count) + t_ceres[:2])
    expert_scipy_loop(models[:2], starts[:2])       # numba's compilation (or its cache load): not timed
    t_expert_ls = best_of(args.repeat, expert_scipy_loop, models, starts)
    rows.append(("loop, expert: scipy least_squares (lm) on a numba model and (JᵀJ)⁻¹", args.loop_count)
                + t_expert_ls[:2])
    t_expert_lsq = best_of(args.repeat, expert_scipy_loop, models, starts, "leastsq")
    rows.append(("loop, expert: scipy leastsq (MINPACK) on a numba model and (JᵀJ)⁻¹", args.loop_count)
                + t_expert_lsq[:2])
    t_expert_ceres = best_of(args.repeat, expert_pyceres_loop, models, starts)
    rows.append(("loop, expert: pyceres (DENSE_QR) on a numba model and (JᵀJ)⁻¹", args.loop_count)
                + t_expert_ceres[:2])
    single = min(args.loop_count, 30)
    t_single = best_of(1, lambda: [adjust.solve(p) for p in loop_problems[:single]])
    rows.append(("loop: adjust.solve (single path, with tests)", single) + t_single[:2])

    loops = min(args.loop_count, len(solved.station))
    reference = solved.station[:loops]
    for name, out in (("scipy", scipy_results), ("pyceres", ceres_results), ("scipy*", t_expert_ls[2]),
                      ("leastsq*", t_expert_lsq[2]), ("pyceres*", t_expert_ceres[2])):
        station = np.array([s for s, _ in out])[:loops]
        cov = np.array([c for _, c in out])[:loops]
        ref_cov = solved.core_covariance[:loops, :2, :2]
        print(f"{name:8s} vs batch: max |Δstation| {np.max(np.abs(station - reference)):.2e} m, "
              f"max relative Δcov {np.max(np.abs(cov - ref_cov) / np.abs(ref_cov).max(axis=(1, 2))[:, None, None]):.2e}")
    calibrated_results = t_calibrated[2]
    print(f"solve_many, calibrated: {sum(r.solved_by == 'batch' for r in calibrated_results)} of "
          f"{len(calibrated_results)} in the batch")
    print(f"solve_many: {sum(r.solved_by == 'batch' for r in results)} of {len(results)} in the batch, "
          f"iterations {np.bincount(solved.iterations).tolist()} (count per number, first chunk)")
    arrays = rows[0]
    print(f"first call of the compiled kernels (compilation or cache load included): {first[0]:.2f} s")
    print(f"\n{'method':76s} {'problems':>8s} {'wall µs':>9s} {'CPU µs':>8s} {'÷ compiled (wall, CPU)':>23s}")
    for name, n, wall, cpu in rows:
        print(f"{name:76s} {n:8d} {wall / n * 1e6:9.2f} {cpu / n * 1e6:8.2f} "
              f"{wall / n / (arrays[2] / arrays[1]):11.1f} {cpu / n / (arrays[3] / arrays[1]):11.1f}")

    candidates = adjust.load(ROOT / "examples" / "design_candidates.toml")
    t_design = best_of(args.repeat, adjust.rank_subsets, candidates, 5)
    ranking = t_design[2]
    t_ranking = best_of(args.repeat, lambda: adjust.rank_subsets(candidates, 5, station=ranking.station))
    print(f"\ndesign: {len(ranking.values):,} five-subsets of {len(ranking.landmarks)} candidates: "
          f"{t_design[0]:.2f} s wall ({t_design[1]:.2f} s CPU) with the approximate station from the adjustment, "
          f"{t_ranking[0]:.2f} s ({t_ranking[1]:.2f} s CPU) given it; best {' '.join(ranking.ids(0))}, "
          f"trace {ranking.values[0]:.2f} m²")

if __name__ == "__main__":
    main()
