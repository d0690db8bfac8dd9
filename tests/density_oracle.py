"""The C++ density fits (core/gaussian_mixture.h, core/kernel_density.h) against scikit-learn.

Usage: density_oracle.py TOOL SCRATCH_DIR SOURCE_DIR
TOOL is tests/density_oracle_tool. Checks, on data from a known mixture and on task 1's
committed S (normalised):
  - EM with K components: the same mean log-likelihood as sklearn.mixture.GaussianMixture
    (full covariances, reg_covar 1e-6, the best of 10 k-means initialisations; 2 for the BIC sweep) within 1e-3 nats
    per point, and (known mixture) the same means and weights;
  - BIC: the same component count as sklearn's bic() minimum over 1-8, and BIC values within
    0.1 % where both fits reach the same optimum (K up to the true count);
  - KDE: Scott's bandwidth as numpy computes the same formula (a second implementation of the
    rule, not scikit-learn's), and log densities equal to
    sklearn.neighbors.KernelDensity's (isotropic, so the data are scaled by 1 / h per coordinate
    first and the log-Jacobian taken off) within 1e-8 (its tree sums in another order).
Exit 0 when all hold, 1 with the failures listed, 77 (skipped, loudly) without scikit-learn.
"""
import json
import os
import subprocess
import sys
import warnings

try:
    import numpy as np
    from sklearn.mixture import GaussianMixture
    from sklearn.neighbors import KernelDensity
except ImportError as e:  # scripts/install-deps.sh installs python3-sklearn; say so when it is missing
    print(f"SKIPPED: scikit-learn is not installed ({e}); run scripts/install-deps.sh", file=sys.stderr)
    sys.exit(77)

warnings.filterwarnings("ignore", message="Initialization")  # sklearn's non-converged restarts: judged by the result
tool, scratch, source = sys.argv[1:4]
os.makedirs(scratch, exist_ok=True)
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def write(name, x):
    path = os.path.join(scratch, name)
    np.savetxt(path, x, delimiter=",", fmt="%.17g")
    return path


def ours(*args):
    r = subprocess.run([tool, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"{tool} {' '.join(args)}: exit {r.returncode}: {r.stderr}")
    return json.loads(r.stdout)


def sklearn_gmm(x, k, n_init=10):
    return GaussianMixture(k, covariance_type="full", reg_covar=1e-6, tol=1e-7, max_iter=1000, n_init=n_init,
                           random_state=0).fit(x)


# A known mixture in 3-D: three well-separated components.
rng = np.random.default_rng(5)
means = np.array([[0.2, 0.3, 0.5], [0.7, 0.6, 0.3], [0.4, 0.8, 0.8]])
weights = np.array([0.5, 0.3, 0.2])
covs = [np.diag([0.03, 0.05, 0.04]) ** 2, np.array([[0.05, 0.02, 0], [0.02, 0.04, 0], [0, 0, 0.03]]) ** 2,
        np.diag([0.04, 0.03, 0.05]) ** 2]
labels = rng.choice(3, size=3000, p=weights)
x = np.array([rng.multivariate_normal(means[c], covs[c]) for c in labels])
known = write("known.csv", x)

fit = ours("gmm", "3", known)
sk = sklearn_gmm(x, 3)
check(abs(fit["mean_log_likelihood"] - sk.score(x)) < 1e-3,
      f"known mixture, K=3: mean log-likelihood {fit['mean_log_likelihood']:.6f} vs sklearn {sk.score(x):.6f}")
our_means = np.array([c["mean"] for c in fit["components"]])
our_weights = np.array([c["weight"] for c in fit["components"]])
for m, w in zip(sk.means_, sk.weights_):
    j = int(np.argmin(np.linalg.norm(our_means - m, axis=1)))
    check(np.linalg.norm(our_means[j] - m) < 1e-3 and abs(our_weights[j] - w) < 1e-3,
          f"known mixture: component at {np.round(m, 3)} (weight {w:.3f}) found, ours {np.round(our_means[j], 3)} ({our_weights[j]:.3f})")
    t = int(np.argmin(np.linalg.norm(means - m, axis=1)))
    check(np.linalg.norm(means[t] - our_means[j]) < 0.01 and abs(weights[t] - our_weights[j]) < 0.03,
          f"known mixture: the fitted component recovers the true mean {means[t]} and weight {weights[t]}")

chosen = ours("gmm", "bic", known)
sk_bic = [sklearn_gmm(x, k, n_init=2).bic(x) for k in range(1, 9)]
check(len(chosen["components"]) == int(np.argmin(sk_bic)) + 1 == 3,
      f"known mixture: BIC chooses {len(chosen['components'])} components, sklearn {int(np.argmin(sk_bic)) + 1}, truth 3")
for k in (1, 2, 3):
    a, b = chosen["bic"][k - 1], sk_bic[k - 1]
    check(abs(a - b) <= 1e-3 * abs(b), f"known mixture: BIC at K={k}: {a:.2f} vs sklearn {b:.2f}")

# Task 1's committed S, normalised (eq. 10), with the count the collection's BIC chose.
with open(os.path.join(source, "results", "distributions", "task1.json")) as f:
    dist = json.load(f)
s = np.array(dist["normalised"])
task1 = write("task1.csv", s)
k = len(dist["gmm"]["components"])
fit = ours("gmm", str(k), task1)
sk = sklearn_gmm(s, k)
check(abs(fit["mean_log_likelihood"] - sk.score(s)) < 1e-3,
      f"task 1's S, K={k}: mean log-likelihood {fit['mean_log_likelihood']:.6f} vs sklearn {sk.score(s):.6f}")
stored = dist["gmm"]["fit"]["mean_log_likelihood"]
check(abs(stored - fit["mean_log_likelihood"]) < 1e-9, "task 1's distribution file stores this fit")

# KDE: Scott's rule and the density, on both data sets, at held-out and in-sample points.
for name, data in (("known mixture", x), ("task 1's S", s)):
    path = write("kde_points.csv", data)
    # In-sample points, and points a few bandwidths off them (sklearn's tree sums the kernels
    # without a log-sum-exp, so far from the data its log density underflows).
    queries = np.vstack([data[:50], data[50:100] + 2.0 * data.std(axis=0) * len(data) ** (-1.0 / (data.shape[1] + 4))
                         * rng.standard_normal((50, data.shape[1]))])
    qpath = write("kde_queries.csv", queries)
    kde = ours("kde", path, qpath)
    h = np.array(kde["bandwidth"])
    scott = data.std(axis=0, ddof=1) * len(data) ** (-1.0 / (data.shape[1] + 4))
    check(np.allclose(h, np.maximum(scott, 1e-6), rtol=1e-12, atol=0), f"{name}: Scott's bandwidth {np.round(h, 5)}")
    ref = KernelDensity(kernel="gaussian", bandwidth=1.0).fit(data / h).score_samples(queries / h) - np.log(h).sum()
    got = np.array(kde["log_density"])
    check(np.allclose(got, ref, rtol=0, atol=1e-8),
          f"{name}: KDE log densities equal sklearn's (largest difference {np.max(np.abs(got - ref)):.2e})")

if failures:
    print(f"{len(failures)} check(s) failed", file=sys.stderr)
    sys.exit(1)
print("all density checks agree with scikit-learn")
