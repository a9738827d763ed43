#!/usr/bin/env python3
"""The peers a user would pick instead of mimic, timed on the data mimic_bench_peers gives.

Usage: sklearn_peer.py DATA.csv K REPEATS
DATA.csv: one sample per row, d = 2D columns [x; xdot] (no header). Prints one JSON object:
  gmm_iteration_s   scikit-learn GaussianMixture, one EM iteration (full covariances), median
                    of REPEATS of (fit with 21 iterations - fit with 1) / 20, k-means init
  gmm_converged_s   the same estimator fitted to its default convergence (tol = 1e-3)
  gmm_converged_iterations
  gmr_query_s       one GMR query xdot(x) (Eq. 1) in numpy on that fitted mixture, median
Exits with 3 (and a message on stderr) when scikit-learn or numpy is absent.
"""
import json
import statistics
import sys
import time

try:
    import numpy as np
    from sklearn.mixture import GaussianMixture
except ImportError as e:  # a peer that is absent is skipped by the caller
    print(f"peer absent: {e}", file=sys.stderr)
    sys.exit(3)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def fit(data, K, iterations, tol):
    g = GaussianMixture(n_components=K, covariance_type="full", max_iter=iterations, tol=tol,
                        reg_covar=1e-6, init_params="kmeans", random_state=1)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "did not converge" at max_iter = 1 or 21
        g.fit(data)
    return g


def gmr_query(g, x, D):
    """Eq. (1): xdot = sum_k h_k (mu_o + S_oi S_ii^-1 (x - mu_i)), h_k from N(x; mu_i, S_ii)."""
    K = g.weights_.shape[0]
    logp = np.empty(K)
    cond = np.empty((K, D))
    for k in range(K):
        mu, S = g.means_[k], g.covariances_[k]
        Sii, Soi = S[:D, :D], S[D:, :D]
        diff = x - mu[:D]
        L = np.linalg.cholesky(Sii)
        z = np.linalg.solve(L, diff)
        logp[k] = np.log(g.weights_[k]) - 0.5 * z @ z - np.log(np.diag(L)).sum() \
            - 0.5 * D * np.log(2 * np.pi)
        cond[k] = mu[D:] + Soi @ np.linalg.solve(Sii, diff)
    h = np.exp(logp - logp.max())
    h /= h.sum()
    return h @ cond


def main():
    path, K, repeats = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    data = np.loadtxt(path, delimiter=",")
    D = data.shape[1] // 2
    per_iteration = []
    for _ in range(repeats):
        t1, _ = timed(lambda: fit(data, K, 1, 0.0))
        t21, _ = timed(lambda: fit(data, K, 21, 0.0))
        per_iteration.append(max(t21 - t1, 0.0) / 20)
    converged = []
    g = None
    for _ in range(repeats):
        t, g = timed(lambda: fit(data, K, 200, 1e-3))
        converged.append(t)
    queries = []
    points = data[:, :D]
    for _ in range(repeats):
        t0 = time.perf_counter()
        for n in range(points.shape[0]):
            gmr_query(g, points[n], D)
        queries.append((time.perf_counter() - t0) / points.shape[0])
    print(json.dumps({
        "gmm_iteration_s": statistics.median(per_iteration),
        "gmm_converged_s": statistics.median(converged),
        "gmm_converged_iterations": int(g.n_iter_),
        "gmr_query_s": statistics.median(queries),
        "versions": {"numpy": np.__version__,
                     "sklearn": __import__("sklearn").__version__},
    }))


if __name__ == "__main__":
    main()
