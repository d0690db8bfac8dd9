"""`rrtbench marginals` against the formulas scripts/plot_distribution.py used before the learners
drew their own curves (kept here as the oracle): per coordinate, the Gaussian mixture's marginal
(wrapped on the heading, else truncated and renormalised by trapezoids) and the kernel density's
(each kernel wrapped, or truncated to [0, 1] and renormalised), on the same grid, within 1e-9.

    marginals_oracle.py RRTBENCH SOURCE_DIR TASK...
"""
import json
import math
import subprocess
import sys

try:
    import numpy as np
except ImportError:
    print("skipped: /usr/bin/python3 cannot import numpy")
    sys.exit(77)


def normal_pdf(x, mean, sd):
    return np.exp(-0.5 * ((x - mean) / sd) ** 2) / (sd * math.sqrt(2 * math.pi))


def normal_cdf(x):
    return 0.5 * (1 + np.vectorize(math.erf)(np.asarray(x, dtype=float) / math.sqrt(2)))


def marginal(r, means, sds, weights, wrapped, per_kernel):
    y = np.zeros_like(r)
    for mu, sd, w in zip(means, sds, weights):
        if wrapped:
            y += w * sum(normal_pdf(r + k, mu, sd) for k in (-2, -1, 0, 1, 2))
        elif per_kernel:
            mass = normal_cdf((1 - mu) / sd) - normal_cdf((0 - mu) / sd)
            y += w * normal_pdf(r, mu, sd) / max(mass, 1e-300)
        else:
            y += w * normal_pdf(r, mu, sd)
    if not wrapped and not per_kernel:
        y /= max(float(((y[1:] + y[:-1]) / 2 * np.diff(r)).sum()), 1e-300)
    return y


def oracle(d, section, i, r):
    wraps = d["state_names"][i].startswith("theta") and d["upper"][i] - d["lower"][i] >= 2 * math.pi - 1e-9
    if section == "gmm":
        comps = d["gmm"]["components"]
        return marginal(r, [c["mean"][i] for c in comps], [math.sqrt(c["covariance"][i][i]) for c in comps],
                        [c["weight"] for c in comps], wraps, False)
    centres = np.asarray(d["normalised"], dtype=float)[:, i]
    h = d["kde"]["bandwidth"][i]
    return marginal(r, centres, [h] * len(centres), [1.0 / len(centres)] * len(centres), wraps, True)


exe, src, tasks = sys.argv[1], sys.argv[2], sys.argv[3:]
for t in tasks:
    dist = f"{src}/results/distributions/task{t}.json"
    with open(dist, encoding="utf-8") as f:
        d = json.load(f)
    got = json.loads(subprocess.run([exe, "marginals", "--scenario", f"{src}/scenarios/task{t}.json", dist],
                                    capture_output=True, text=True, check=True).stdout)
    r = np.asarray(got["grid"], dtype=float)
    sections = [c["section"] for c in got["curves"]]
    assert sections == ["gmm", "kde"], f"task {t}: curves {sections}"
    for c in got["curves"]:
        for i, m in enumerate(c["marginals"]):
            want = oracle(d, c["section"], i, r)
            err = float(np.max(np.abs(np.asarray(m) - want) / np.maximum(1.0, np.abs(want))))
            assert err < 1e-9, f"task {t} {c['section']} coordinate {i}: differs by {err}"
    print(f"ok: task {t}: {sections} on {len(r)} points match the old formulas")
