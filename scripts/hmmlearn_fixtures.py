#!/usr/bin/env python3
"""Generate Viterbi fixtures for lrpd-core from hmmlearn.

Each fixture is a fixed problem (start probabilities, transition matrix and a
FIXED log-emission matrix) decoded by hmmlearn's Viterbi. The emission matrix
is injected by overriding ``_compute_log_likelihood``, so hmmlearn decodes
exactly the numbers stored in the fixture. Problems are random but seeded,
with continuous emissions (no ties).

Writes ``lrpd-core/tests/fixtures/hmm/*.json``; the Rust test
``lrpd-core/tests/hmm_fixtures.rs`` reads them (CI needs no Python).

Usage: pip install hmmlearn && python3 scripts/hmmlearn_fixtures.py
"""

import json
import pathlib

import hmmlearn
import numpy as np
from hmmlearn.base import BaseHMM

OUT = pathlib.Path(__file__).resolve().parent.parent / "lrpd-core" / "tests" / "fixtures" / "hmm"


class FixedEmissionHMM(BaseHMM):
    """A BaseHMM whose log-likelihoods are a given T x K matrix."""

    def __init__(self, log_emissions, startprob, transmat):
        super().__init__(n_components=len(startprob))
        self.log_emissions = np.asarray(log_emissions, dtype=float)
        self.startprob_ = np.asarray(startprob, dtype=float)
        self.transmat_ = np.asarray(transmat, dtype=float)

    def _compute_log_likelihood(self, X):
        assert X.shape[0] == self.log_emissions.shape[0]
        return self.log_emissions

    # Not used by decode, but abstract in some hmmlearn versions.
    def _init(self, X, lengths=None):
        pass

    def _check(self):
        super()._check()

    def _generate_sample_from_state(self, state, random_state=None):
        raise NotImplementedError

    def _get_n_fit_scalars_per_param(self):
        return {}


def dense_problem(rng, k, t):
    startprob = rng.dirichlet(np.ones(k))
    transmat = rng.dirichlet(np.ones(k), size=k)
    log_emissions = rng.normal(0.0, 2.0, size=(t, k)) - 1.0
    return startprob, transmat, log_emissions


def structured_transmat(k, kind):
    if kind == "uniform":
        return np.full((k, k), 1.0 / k), None
    stay = 0.9
    m = np.full((k, k), (1.0 - stay) / (k - 1))
    np.fill_diagonal(m, stay)
    return m, stay


def decode(startprob, transmat, log_emissions):
    model = FixedEmissionHMM(log_emissions, startprob, transmat)
    dummy_x = np.zeros((log_emissions.shape[0], 1))
    log_prob, path = model.decode(dummy_x, algorithm="viterbi")
    return float(log_prob), [int(s) for s in path]


def write(name, kind, startprob, transmat, log_emissions, stay=None):
    log_prob, path = decode(startprob, transmat, log_emissions)
    t, k = log_emissions.shape
    fixture = {
        "generator": f"scripts/hmmlearn_fixtures.py (hmmlearn {hmmlearn.__version__})",
        "transitions": kind,
        "k": k,
        "t": t,
        "startprob": [float(x) for x in startprob],
        "transmat": [[float(x) for x in row] for row in transmat],
        "log_emissions": [[float(x) for x in row] for row in log_emissions],
        "expected_log_prob": log_prob,
        "expected_path": path,
    }
    if stay is not None:
        fixture["stay"] = stay
    path_out = OUT / f"{name}.json"
    path_out.write_text(json.dumps(fixture, indent=1) + "\n")
    print(f"{path_out.relative_to(OUT.parent.parent.parent.parent)}: K={k} T={t} log_prob={log_prob:.6f}")


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    seed = 20240607
    for k in (2, 3, 5, 8, 16):
        for t in (10, 200):
            rng = np.random.default_rng([seed, k, t])
            startprob, transmat, log_emissions = dense_problem(rng, k, t)
            write(f"dense_k{k}_t{t}", "dense", startprob, transmat, log_emissions)
    for kind in ("uniform", "sticky"):
        for k in (2, 5):
            t = 200
            rng = np.random.default_rng([seed, k, t, 1 if kind == "uniform" else 2])
            startprob, _, log_emissions = dense_problem(rng, k, t)
            transmat, stay = structured_transmat(k, kind)
            write(f"{kind}_k{k}_t{t}", kind, startprob, transmat, log_emissions, stay)


if __name__ == "__main__":
    main()
