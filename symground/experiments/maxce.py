"""The experiments of thesis Ch. 3: MaxCE against expected entropy (BED), QBC, uncertainty
sampling, random choice and the MaxCE/US mixture, over sets of GP hypotheses.

Tasks
-----
illustrative
    Sec. 3.2.1 / Fig. 3.3: two squared-exponential hypotheses (length scales 1 and 0.25) on
    [0, 6], two observations that mislead the belief towards the narrow (wrong) one. Plots the
    expected neg-entropy and the expected cross entropy over x with each one's query; the runs
    then continue querying a function drawn from the true GP given those two points.
regression, classification
    Sec. 3.3.3: 3-d inputs; the ground truth is a GP whose squared-exponential kernel depends
    on one of the seven non-empty subsets of {x, y, z}; theta enumerates those seven. Labels
    (classification) are the sign of the latent function.
real
    Sec. 3.3.4 in spirit (the CT-slice set cannot be downloaded here): scikit-learn's diabetes
    regression data (442 patients, 10 features, standardised), three hypotheses
    (gamma-exponential with gamma = 0.4, exponential, squared exponential).

Every run records per query: the hypothesis-posterior entropy, the posterior probability of
the true hypothesis and whether the MAP hypothesis is the truth (synthetic tasks), and the
accuracy (classification) or mean squared error (regression) of the posterior-weighted
prediction of Eq. 3.15 on held-out points.
"""

from __future__ import annotations

import csv
import dataclasses
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from sklearn.gaussian_process.kernels import RBF, Matern

from cliargs import ConfigError, name_list, number, positive_float, positive_int, probability
from cliargs.settings import setting, to_dict
from runner import Configured, Results, Summary

from ..gp import GammaExponential, GPClassification, GPRegression
from ..hypotheses import GPHypothesisBelief
from ..information import cross_entropy, entropy
from ..results import (
    NON_NEGATIVE,
    RATE,
    Metric,
    comparison_lines,
    plot_curves,
    strategy_summary,
    write_csv,
)
from ..strategies import MIX_SCALES, make_strategy

TASKS = ("illustrative", "regression", "classification", "real")
ALL_STRATEGIES = ("maxce", "bed", "qbc", "bald", "change", "si", "us", "random", "mix")
PRIORS = ("uniform", "misleading")
SUBSETS = ((0,), (1,), (2,), (0, 1), (0, 2), (1, 2), (0, 1, 2))
INACTIVE_LENGTH_SCALE = 1e6
OPEN_UNIT = number(float, 0.0, 1.0, low_open=True, high_open=True)

DEFAULTS = {  # each task's own settings
    "illustrative": {"pool": 121, "test": 200, "noise": 0.01, "length_scales": (1.0, 0.25),
                     "observations": ((2.8, 0.5), (3.2, -0.5)), "alpha": 0.5},
    "regression": {"pool": 150, "test": 200, "noise": 0.1, "length_scale": 0.5, "alpha": 0.5},
    "classification": {"pool": 150, "test": 200, "length_scale": 0.5, "alpha": 0.5},
    "real": {"pool": 300, "test": 142, "noise": 0.5, "alpha": 0.3},
}


@dataclass(frozen=True)
class MaxceConfig:
    """``python -m symground maxce``'s settings; ``None``: the task's own (:data:`DEFAULTS`)."""

    task: str = setting("regression", choices=(*TASKS, "criteria"),
                        help="the task; 'criteria' draws Fig. 3.1-3.2 (no runs)")
    queries: int = setting(20, type=positive_int, help="queries per run (thesis: 50)")
    strategies: tuple[str, ...] = setting(
        ALL_STRATEGIES, type=name_list(ALL_STRATEGIES, "strategies"),
        help="strategies; the first is compared with the others")
    alpha: float | None = setting(None, type=probability,
                                  help="mixture weight of MaxCE (default 0.5; 0.3 for the "
                                       "real task)")
    pool: int | None = setting(None, type=positive_int,
                               help="candidate pool size (default: the task's)")
    noise: float | None = setting(None, type=positive_float,
                                  help="observation noise variance (default: the task's)")
    length_scale: float | None = setting(
        None, type=positive_float,
        help="length scale of the synthetic tasks' kernels (default 0.5)")
    mix_scale: str = setting("raw", choices=MIX_SCALES,
                             help="how mix puts MaxCE and US on one scale: raw (the thesis's "
                                  "plain sum), rank or standardise (over the candidates)")
    prior: str = setting("uniform", choices=PRIORS,
                         help="hypothesis prior: uniform, or misleading (--prior-weight on one "
                              "wrong hypothesis; synthetic tasks)")
    prior_weight: float = setting(0.9, type=OPEN_UNIT,
                                  help="the wrong hypothesis's prior probability with --prior "
                                       "misleading")
    references: int = setting(50, type=positive_int,
                              help="pool points at which si (x_SI) measures the predictive "
                                   "entropy")
    criteria_prior: float = setting(0.25, type=OPEN_UNIT, identity=False,
                                    help="the prior belief of Fig. 3.1 (with --task criteria)")

    def resolved(self) -> MaxceTask:
        """The task's settings with this configuration's own in their place."""
        given = {k: v for k, v in dataclasses.asdict(self).items()
                 if v is not None and k in MaxceTask.__dataclass_fields__}
        task = MaxceTask(**{**DEFAULTS[self.task], **given})
        if task.pool < task.queries:
            flag = (f"--pool {self.pool}" if self.pool
                    else f"the {self.task} task's pool of {task.pool}")
            raise ConfigError(f"{flag} is smaller than --queries {self.queries}: each query "
                              "takes a new point of the pool")
        return task


@dataclass(frozen=True)
class MaxceTask:
    """One task's settings as its runs use them. ``references`` are the pool points x_SI
    (``si``) measures the predictive entropy at; ``prior="misleading"`` puts ``prior_weight``
    of the hypothesis prior on one wrong hypothesis (synthetic tasks), MaxCE's stated
    motivation (Sec. 3.1)."""

    task: str
    queries: int
    strategies: tuple[str, ...]
    pool: int
    test: int
    alpha: float
    noise: float | None = None
    length_scale: float | None = None
    length_scales: tuple[float, ...] | None = None
    observations: tuple[tuple[float, float], ...] | None = None
    references: int = 50
    mix_scale: str = "raw"
    prior: str = "uniform"
    prior_weight: float = 0.9

    def __post_init__(self) -> None:
        if self.task not in TASKS:
            raise ConfigError(f"unknown task {self.task!r}; expected one of {', '.join(TASKS)}")
        if self.prior not in PRIORS:
            raise ConfigError(f"unknown prior {self.prior!r}; expected one of "
                              f"{', '.join(PRIORS)}")
        if self.prior == "misleading" and self.task == "real":
            raise ConfigError("a misleading prior needs a known true hypothesis: use a "
                              "synthetic task (illustrative, regression or classification)")


def task_settings(task: str, queries: int, strategies, **given) -> MaxceTask:
    """A task's settings with ``given`` ones in their place (``None``: the task's)."""
    return MaxceConfig(task=task, queries=queries, strategies=tuple(strategies),
                       **given).resolved()


def subset_kernel(subset: tuple[int, ...], length_scale: float, dims: int = 3) -> RBF:
    """A squared-exponential kernel that depends only on the dimensions in ``subset``."""
    scales = [length_scale if d in subset else INACTIVE_LENGTH_SCALE for d in range(dims)]
    return RBF(length_scale=scales, length_scale_bounds="fixed")


def _sample_gp(kernel, X: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    K = kernel(X) + 1e-8 * np.eye(len(X))
    return np.linalg.cholesky(K) @ rng.standard_normal(len(X))


def _problem(config: MaxceTask, rng: np.random.Generator):
    """(kernels, truth index or None, pool X, pool y, test X, test y, classification?)."""
    task = config.task
    if task in ("regression", "classification"):
        kernels = [subset_kernel(s, config.length_scale) for s in SUBSETS]
        truth = int(rng.integers(len(kernels)))
        X = rng.random((config.pool + config.test, 3))
        f = _sample_gp(kernels[truth], X, rng)
        if task == "classification":
            y = (f > 0).astype(int)
        else:
            y = f + np.sqrt(config.noise) * rng.standard_normal(len(f))
        n = config.pool
        return kernels, truth, X[:n], y[:n], X[n:], y[n:], task == "classification"
    if task == "illustrative":
        kernels = [RBF(ls, length_scale_bounds="fixed") for ls in config.length_scales]
        obs = np.array(config.observations, dtype=float)
        pool = np.linspace(0.0, 6.0, config.pool)[:, None]
        test = rng.uniform(0.0, 6.0, (config.test, 1))
        f = _conditional_sample(kernels[0], obs, np.vstack([pool, test]), config.noise, rng)
        y = f + np.sqrt(config.noise) * rng.standard_normal(len(f))
        n = len(pool)
        return kernels, 0, pool, y[:n], test, y[n:], False
    from sklearn.datasets import load_diabetes

    X, y = load_diabetes(return_X_y=True)
    X = (X - X.mean(0)) / X.std(0)
    y = (y - y.mean()) / y.std()
    order = rng.permutation(len(y))
    n = config.pool
    pool, test = order[:n], order[n:n + config.test]
    d = np.linalg.norm(X[pool][:, None] - X[pool][None], axis=-1)
    scale = float(np.median(d[d > 0]))
    kernels = [GammaExponential(scale, 0.4), Matern(scale, length_scale_bounds="fixed", nu=0.5),
               RBF(scale, length_scale_bounds="fixed")]
    return kernels, None, X[pool], y[pool], X[test], y[test], False


def _conditional_sample(kernel, obs: np.ndarray, X: np.ndarray, noise: float,
                        rng: np.random.Generator) -> np.ndarray:
    """A function drawn from the GP ``kernel`` given the observations (x, y) in ``obs``."""
    gp = GPRegression(kernel, noise).fit(obs[:, :1], obs[:, 1])
    mean, _ = gp.predict(X)
    Ks = kernel(obs[:, :1], X)
    cov = kernel(X) - Ks.T @ np.linalg.solve(kernel(obs[:, :1]) + noise * np.eye(len(obs)), Ks)
    L = np.linalg.cholesky(cov + 1e-8 * np.eye(len(X)))
    return mean + L @ rng.standard_normal(len(X))


def make_belief(kernels, config: MaxceTask, classification: bool,
                prior: np.ndarray | None = None) -> GPHypothesisBelief:
    if classification:
        return GPHypothesisBelief([GPClassification(k) for k in kernels], prior)
    return GPHypothesisBelief([GPRegression(k, config.noise) for k in kernels], prior)


def hypothesis_prior(config: MaxceTask, n: int, truth: int | None,
                     rng: np.random.Generator) -> np.ndarray | None:
    """Uniform (``None``), or ``prior_weight`` on one wrong hypothesis drawn at random."""
    if config.prior == "uniform" or truth is None:
        return None
    wrong = int(rng.choice([h for h in range(n) if h != truth]))
    prior = np.full(n, (1.0 - config.prior_weight) / (n - 1))
    prior[wrong] = config.prior_weight
    return prior


def _measure(belief: GPHypothesisBelief, truth: int | None, X_test, y_test,
             classification: bool) -> dict:
    w = belief.hypothesis_posterior()
    row = {"entropy": float(entropy(w))}
    if truth is not None:
        row["p_truth"] = float(w[truth])
        row["map_is_truth"] = float(np.argmax(w) == truth)
    prediction = belief.predict(X_test)
    if classification:
        row["accuracy"] = float(np.mean((prediction > 0.5) == (y_test == 1)))
    else:
        row["mse"] = float(np.mean((prediction - y_test) ** 2))
    return row


def run(config: MaxceTask, index: int, seed: np.random.SeedSequence) -> list[dict]:
    """One run: the same ground truth for every strategy, each choosing its own queries."""
    strategies = config.strategies
    data_seed, *strategy_seeds = seed.spawn(1 + len(strategies))
    data_rng = np.random.default_rng(data_seed)
    kernels, truth, X_pool, y_pool, X_test, y_test, classification = _problem(config, data_rng)
    prior = hypothesis_prior(config, len(kernels), truth, data_rng)
    reference = X_pool[data_rng.choice(len(X_pool), min(config.references,
                                                        len(X_pool)), replace=False)]
    rows = []
    for name, s_seed in zip(strategies, strategy_seeds, strict=True):
        rng = np.random.default_rng(s_seed)
        strategy = make_strategy(name, alpha=config.alpha,
                                 scale=config.mix_scale, reference=reference)
        belief = make_belief(kernels, config, classification, prior)
        if config.task == "illustrative":
            for x, y in config.observations:
                belief.update(np.array([x]), y)
        available = np.ones(len(X_pool), dtype=bool)
        rows.append(dict(strategy=name, query=0,
                         **_measure(belief, truth, X_test, y_test, classification)))
        for q in range(1, config.queries + 1):
            index_pool = np.flatnonzero(available)
            pick = index_pool[strategy.query(belief, X_pool[index_pool], rng)]
            available[pick] = False
            belief.update(X_pool[pick], y_pool[pick])
            rows.append(dict(strategy=name, query=q,
                             **_measure(belief, truth, X_test, y_test, classification)))
    return rows


def illustrative_utilities(config: MaxceTask) -> dict:
    """Fig. 3.3: the belief after the misleading observations and both criteria over x."""
    kernels = [RBF(ls, length_scale_bounds="fixed") for ls in config.length_scales]
    belief = make_belief(kernels, config, classification=False)
    for x, y in config.observations:
        belief.update(np.array([x]), y)
    grid = np.linspace(0.0, 6.0, config.pool)[:, None]
    model = belief.outcome_model(grid)
    neg_entropy = make_strategy("bed").score(model)
    cross_entropy = make_strategy("maxce").score(model)
    means = np.stack([m.predict(grid)[0] for m in belief.models], 1)
    return {
        "x": grid[:, 0], "expected_neg_entropy": neg_entropy,
        "expected_cross_entropy": cross_entropy, "means": means,
        "posterior": belief.hypothesis_posterior(),
        "bed_query": float(grid[np.argmax(neg_entropy), 0]),
        "maxce_query": float(grid[np.argmax(cross_entropy), 0]),
    }


def plot_illustrative(info: dict, config: MaxceTask, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    obs = np.array(config.observations)
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    names = [f"SE, length scale {ls:g}" + (" (true)" if i == 0 else "")
             for i, ls in enumerate(config.length_scales)]
    for i, name in enumerate(names):
        axes[0].plot(info["x"], info["means"][:, i],
                     label=f"{name}: p = {info['posterior'][i]:.2f}")
    axes[0].scatter(obs[:, 0], obs[:, 1], color="k", zorder=3, label="observations")
    axes[0].set_ylabel("posterior mean")
    axes[0].legend(fontsize=8)
    for ax, key, label, q in (
            (axes[1], "expected_neg_entropy", "expected neg. entropy (Eq. 3.3)", "bed_query"),
            (axes[2], "expected_cross_entropy", "expected cross entropy (Eq. 3.7)",
             "maxce_query")):
        ax.plot(info["x"], info[key])
        ax.axvline(info[q], color="r", ls="--", label=f"query at x = {info[q]:.2f}")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[2].set_xlabel("x")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def metrics_for(task: str) -> list[Metric]:
    """The curves to plot and summarise for a task, with their ranges."""
    quality = (Metric("accuracy", "classification accuracy", *RATE)
               if task == "classification" else
               Metric("mse", "mean squared error", *NON_NEGATIVE))
    hyp = [Metric("entropy", "hypothesis-posterior entropy (nats)", *NON_NEGATIVE)]
    if task != "real":
        hyp.append(Metric("p_truth", "posterior of the true hypothesis", *RATE))
        hyp.append(Metric("map_is_truth", "P(MAP hypothesis = truth)", *RATE))
    return hyp + [quality]


def criteria_values(prior: float = 0.25, points: int = 199) -> dict:
    """Fig. 3.1-3.2: the criteria as functions of the belief after an observation, for a
    binary hypothesis whose probability is ``prior`` before it: the cross entropy
    H[prior; posterior] (MaxCE), the neg. entropy -H[posterior] (BED) and the change of
    entropy |H[posterior] - H[prior]| (x_CH); and, for Fig. 3.2, the first two over a grid
    of priors and posteriors."""
    q = np.linspace(0.0, 1.0, points + 2)[1:-1]
    p = np.array([prior, 1.0 - prior])
    beliefs = np.stack([q, 1.0 - q], -1)  # (points, 2): as posteriors, and as priors
    return {
        "posterior": q, "prior": prior,
        "cross_entropy": cross_entropy(p, beliefs),
        "neg_entropy": -entropy(beliefs),
        "change_of_entropy": np.abs(entropy(beliefs) - entropy(p)),
        # [i, j]: prior beliefs[i], posterior beliefs[j]
        "cross_entropy_grid": cross_entropy(beliefs[:, None, :], beliefs[None, :, :]),
        "neg_entropy_grid": np.broadcast_to(-entropy(beliefs)[None, :], (points, points)),
    }


def plot_criteria(info: dict, path) -> None:
    """Fig. 3.1 (the three criteria over the posterior of a binary belief, with the prior
    marked) above Fig. 3.2 (neg. entropy and cross entropy over prior and posterior)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    q, prior = info["posterior"], info["prior"]
    fig = plt.figure(figsize=(10, 7.5))
    grid = fig.add_gridspec(2, 6)
    for k, (key, label) in enumerate((("cross_entropy", "cross entropy (MaxCE, Eq. 3.7)"),
                                      ("neg_entropy", "neg. entropy (BED, Eq. 3.1)"),
                                      ("change_of_entropy", "change of entropy (Eq. 3.5)"))):
        ax = fig.add_subplot(grid[0, 2 * k:2 * k + 2])
        ax.plot(q, info[key])
        ax.axvline(prior, color="k", ls=":", lw=1)
        ax.scatter([prior], [np.interp(prior, q, info[key])], color="k", zorder=3)
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("posterior p(theta_a)")
    for k, (key, label) in enumerate((("neg_entropy_grid", "neg. entropy"),
                                      ("cross_entropy_grid", "cross entropy"))):
        ax = fig.add_subplot(grid[1, 3 * k:3 * k + 3])
        image = ax.imshow(np.minimum(info[key], 3.0), origin="lower", extent=(0, 1, 0, 1),
                          aspect="auto", cmap="viridis")
        fig.colorbar(image, ax=ax)
        ax.set_title(f"{label} (clipped at 3 nats)", fontsize=9)
        ax.set_xlabel("posterior p(theta_a)")
        ax.set_ylabel("prior p(theta_a)")
    fig.suptitle(f"Fig. 3.1 (prior {prior:g}) and Fig. 3.2: criteria over a binary belief")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


@dataclass(frozen=True)
class MaxceExperiment(Configured):
    """Runs of one task (:func:`run`), then the curves, the summary and, for the illustrative
    task, Fig. 3.3's criteria."""

    config: MaxceTask

    @property
    def name(self) -> str:
        return f"maxce-{self.config.task}"

    def run(self, index: int, seed: np.random.SeedSequence) -> list[dict]:
        return run(self.config, index, seed)

    def finish(self, results: Results, out: Path) -> Summary:
        rows, task = results.rows, self.config.task
        write_csv(rows, out / "results.csv")
        metrics = metrics_for(task)
        plot_curves(rows, metrics, out / f"{task}.png", f"Ch. 3, {task}")
        summary = {"task": task, "config": to_dict(self.config), "runs": results.runs,
                   **strategy_summary(rows, metrics)}
        if task == "illustrative":
            summary["illustrative"] = write_illustrative(self.config, out)
        lines = ([f"wrote {out}/results.csv, summary.json and plots; {results.describe()}"]
                 + [f"  {name:7s} " + "  ".join(f"{m}={v['final']:.3f}" for m, v in st.items())
                    for name, st in summary["strategies"].items()]
                 + comparison_lines(summary["comparisons"], summary["compared_with"]))
        return Summary(summary, lines)


def write_illustrative(config: MaxceTask, out: Path) -> dict:
    """Fig. 3.3 as a picture and a table; the posterior and both criteria's queries."""
    info = illustrative_utilities(config)
    plot_illustrative(info, config, out / "illustrative_criteria.png")
    with open(out / "illustrative_criteria.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["x", "expected_neg_entropy", "expected_cross_entropy"])
        w.writerows(zip(info["x"], info["expected_neg_entropy"],
                        info["expected_cross_entropy"], strict=True))
    return {"posterior": info["posterior"].tolist(), "bed_query": info["bed_query"],
            "maxce_query": info["maxce_query"]}


def write_criteria(prior: float, out: Path) -> str:
    """Fig. 3.1-3.2 as a picture and a table (no runs); what was written."""
    out.mkdir(parents=True, exist_ok=True)
    info = criteria_values(prior)
    plot_criteria(info, out / "criteria.png")
    keys = ("posterior", "cross_entropy", "neg_entropy", "change_of_entropy")
    with open(out / "criteria.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(keys)
        w.writerows(zip(*(info[k] for k in keys), strict=True))
    return f"wrote {out}/criteria.png and criteria.csv (prior {prior:g})"
