#!/usr/bin/env python3
"""tools/study's statistics against statsmodels (AnovaRM, multipletests, MixedLM) and scipy
(ttest_rel, pearsonr, linregress, the F distribution) on seeded data: repeated-measures
designs like the study's (participants x tasks, with participant effects and unequal
variances), correlations, and mixed regressions with balanced and unbalanced groups.

Usage: stats_reference_test.py PATH/TO/study_stats_probe
"""
import json
import math
import subprocess
import sys
import tempfile
import warnings

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.anova import AnovaRM
from statsmodels.stats.multitest import multipletests
import statsmodels.formula.api as smf

PROBE = sys.argv[1]
failures = []


def probe(kind, rows):
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        for r in rows:
            f.write(",".join(repr(float(v)) for v in r) + "\n")
        path = f.name
    out = subprocess.run([PROBE, kind, path], capture_output=True, text=True, check=False)
    return json.loads(out.stdout)


def close(what, ours, ref, rtol, atol=0.0):
    if not math.isclose(ours, ref, rel_tol=rtol, abs_tol=atol):
        failures.append(f"{what}: ours {ours!r}, reference {ref!r}")


def gg_epsilon(y):
    """Greenhouse-Geisser from orthonormal contrasts' covariance eigenvalues."""
    k = y.shape[1]
    # Helmert-like orthonormal contrasts: k-1 rows, orthogonal to the ones.
    c = np.linalg.qr(np.vstack([np.ones(k), np.eye(k)[:-1]]).T)[0][:, 1:].T
    s = np.cov(y, rowvar=False)
    lam = np.linalg.eigvalsh(c @ s @ c.T)
    return lam.sum() ** 2 / ((k - 1) * (lam ** 2).sum())


def check_anova(name, y):
    n, k = y.shape
    ours = probe("anova", y)
    if "error" in ours:
        failures.append(f"{name}: probe refused: {ours['error']}")
        return
    df = pd.DataFrame([(i, j, y[i, j]) for i in range(n) for j in range(k)],
                      columns=["participant", "task", "value"])
    table = AnovaRM(df, "value", "participant", within=["task"]).fit().anova_table
    close(f"{name} F", ours["f"], table["F Value"].iloc[0], 1e-9)
    close(f"{name} df1", ours["df1"], table["Num DF"].iloc[0], 0, 1e-12)
    close(f"{name} df2", ours["df2"], table["Den DF"].iloc[0], 0, 1e-12)
    close(f"{name} p", ours["p"], table["Pr > F"].iloc[0], 1e-7, 1e-300)
    eps = gg_epsilon(y)
    close(f"{name} GG epsilon", ours["gg_epsilon"], max(eps, 1 / (k - 1)), 1e-9)
    close(f"{name} p GG", ours["p_gg"],
          stats.f.sf(ours["f"], eps * (k - 1), eps * (n - 1) * (k - 1)), 1e-7, 1e-300)
    ps = []
    for pair in ours["pairs"]:
        t = stats.ttest_rel(y[:, pair["a"]], y[:, pair["b"]])
        close(f"{name} t {pair['a']}-{pair['b']}", pair["t"], t.statistic, 1e-9)
        close(f"{name} p {pair['a']}-{pair['b']}", pair["p"], t.pvalue, 1e-7, 1e-300)
        ps.append(t.pvalue)
    adj = multipletests(ps, method="holm")[1]
    for pair, ref in zip(ours["pairs"], adj):
        close(f"{name} Holm {pair['a']}-{pair['b']}", pair["p_holm"], ref, 1e-7, 1e-300)
    if len(ours["pairs"]) != k * (k - 1) // 2:
        failures.append(f"{name}: {len(ours['pairs'])} pairs for {k} conditions")


def check_corr(name, x, y):
    ours = probe("corr", np.column_stack([x, y]))
    r = stats.pearsonr(x, y)
    lr = stats.linregress(x, y)
    close(f"{name} r", ours["r"], r.statistic, 1e-9)
    close(f"{name} p", ours["p"], r.pvalue, 1e-7, 1e-300)
    close(f"{name} slope", ours["slope"], lr.slope, 1e-9)
    close(f"{name} intercept", ours["intercept"], lr.intercept, 1e-9, 1e-12)
    close(f"{name} slope se", ours["slope_se"], lr.stderr, 1e-9)
    close(f"{name} intercept se", ours["intercept_se"], lr.intercept_stderr, 1e-9)


def check_mixed(name, g, y, xs):
    ours = probe("mixed", np.column_stack([g, y] + xs))
    if "error" in ours:
        failures.append(f"{name}: probe refused: {ours['error']}")
        return
    data = {"g": g.astype(int), "y": y}
    names = []
    for i, x in enumerate(xs):
        data[f"x{i}"] = x
        names.append(f"x{i}")
    df = pd.DataFrame(data)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = smf.mixedlm("y ~ " + " + ".join(names), df, groups=df["g"]).fit(reml=True)
    # statsmodels stops its optimiser at about 1e-5 relative: the comparison allows that.
    # Standard errors: ours are the GLS ones, scale (X' V^-1 X)^-1, as lme4 and SAS report
    # them; statsmodels' bse_fe invert the observed information with the variance
    # parameters in it, which differs on unbalanced groups (about 1 % here). So the referee
    # is the GLS formula at statsmodels' own estimates, and bse_fe must agree within 3 %.
    x = np.column_stack([np.ones(len(y))] + xs)
    groups = np.unique(g)
    info = np.zeros((x.shape[1], x.shape[1]))
    for k in groups:
        xi = x[g == k]
        vi = fit.scale * np.eye(len(xi)) + float(fit.cov_re.iloc[0, 0])
        info += xi.T @ np.linalg.solve(vi, xi)
    gls_se = np.sqrt(np.diag(np.linalg.inv(info)))
    for i, key in enumerate(["Intercept"] + names):
        close(f"{name} beta {key}", ours["beta"][i], fit.fe_params[key], 1e-5, 1e-8)
        close(f"{name} se {key}", ours["se"][i], gls_se[i], 1e-4)
        close(f"{name} se {key} (statsmodels' own)", ours["se"][i], fit.bse_fe[key], 3e-2)
        z = fit.fe_params[key] / gls_se[i]
        close(f"{name} p {key}", ours["p"][i], 2 * stats.norm.sf(abs(z)), 1e-3, 1e-12)
    close(f"{name} scale", ours["scale"], fit.scale, 1e-4)
    close(f"{name} group var", ours["group_var"], float(fit.cov_re.iloc[0, 0]), 1e-3, 1e-6)
    close(f"{name} REML log-likelihood", ours["llf"], fit.llf, 1e-6)


rng = np.random.default_rng(20261224)
# Repeated measures as the study has them: participants x four tasks, a participant effect,
# a task effect and task-dependent noise (not spherical), then other shapes.
for n, k, effect, case in [(20, 4, 0.8, "study-like"), (12, 3, 0.0, "null"),
                           (30, 5, 0.3, "five tasks"), (8, 2, 1.5, "two tasks")]:
    person = rng.normal(0, 2.0, size=(n, 1))
    task = effect * np.arange(k)
    noise = rng.normal(0, 1.0, size=(n, k)) * (1 + 0.5 * np.arange(k))
    check_anova(case, 50 + person + task + noise)

for n, rho, case in [(20, 0.6, "correlated"), (40, -0.2, "weak negative"), (5, 0.9, "tiny")]:
    x = rng.normal(10, 3, size=n)
    y = rho * (x - 10) / 3 + math.sqrt(1 - rho ** 2) * rng.normal(size=n)
    check_corr(case, x, 4 + 2 * y)

# Mixed: 20 participants x 4 tasks (balanced), then unbalanced groups with two predictors.
g = np.repeat(np.arange(20), 4)
x = rng.normal(0.3, 0.1, size=g.size)
u = rng.normal(0, 5, size=20)[g]
check_mixed("balanced", g, 100 - 40 * x + u + rng.normal(0, 3, size=g.size), [x])
sizes = rng.integers(2, 7, size=15)
g = np.repeat(np.arange(15), sizes) + 100
x1 = rng.normal(size=g.size)
x2 = rng.uniform(0, 4, size=g.size)
u = rng.normal(0, 1.0, size=15)[g - 100]
check_mixed("unbalanced, two predictors", g, 2 + 0.5 * x1 - 0.3 * x2 + u +
            rng.normal(0, 0.7, size=g.size), [x1, x2])

p = rng.uniform(0, 0.2, size=9)
p[3] = p[5]  # a tie
ours = probe("holm", p.reshape(-1, 1))
for i, ref in enumerate(multipletests(p, method="holm")[1]):
    close(f"holm {i}", ours["p_holm"][i], ref, 1e-12)

if failures:
    print("\n".join(failures))
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
print("tools/study statistics: all match statsmodels and scipy")
