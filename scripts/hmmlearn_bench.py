#!/usr/bin/env python3
"""Time hmmlearn's Viterbi on the matrices of lrpd-core/benches/viterbi.rs.

The problems come from the same SplitMix64 generator, drawn in the same
order (start probabilities, transition rows, then T x K log-emissions), with
the same left-to-right normalisation, so both sides decode bit-identical
inputs. Prints G state-transitions per second (T*K*K / time).

Usage: pip install hmmlearn && python3 scripts/hmmlearn_bench.py [--repeat N]
"""

import argparse
import time

import numpy as np
from hmmlearn.base import BaseHMM

MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.state = seed & MASK

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def uniform(self):
        return (self.next_u64() >> 11) * (1.0 / 9007199254740992.0)

    def distribution(self, k):
        w = [self.uniform() + 0.01 for _ in range(k)]
        s = 0.0
        for x in w:
            s += x
        return [x / s for x in w]


def problem(k, t):
    rng = SplitMix64(k)
    startprob = np.array(rng.distribution(k))
    transmat = np.array([rng.distribution(k) for _ in range(k)])
    log_emissions = np.array([-10.0 * rng.uniform() for _ in range(t * k)]).reshape(t, k)
    return startprob, transmat, log_emissions


class FixedEmissionHMM(BaseHMM):
    def __init__(self, log_emissions, startprob, transmat):
        super().__init__(n_components=len(startprob))
        self.log_emissions = log_emissions
        self.startprob_ = startprob
        self.transmat_ = transmat

    def _compute_log_likelihood(self, X):
        return self.log_emissions

    def _init(self, X, lengths=None):
        pass

    def _generate_sample_from_state(self, state, random_state=None):
        raise NotImplementedError

    def _get_n_fit_scalars_per_param(self):
        return {}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--t", type=int, default=10_000)
    args = parser.parse_args()
    t = args.t
    for k in (2, 16, 32, 64):
        startprob, transmat, log_emissions = problem(k, t)
        model = FixedEmissionHMM(log_emissions, startprob, transmat)
        x = np.zeros((t, 1))
        model.decode(x, algorithm="viterbi")  # warm-up
        times = []
        for _ in range(args.repeat):
            start = time.perf_counter()
            log_prob, _ = model.decode(x, algorithm="viterbi")
            times.append(time.perf_counter() - start)
        best = min(times)
        median = sorted(times)[len(times) // 2]
        work = t * k * k
        print(
            f"hmmlearn decode viterbi  K={k:3d} T={t}: median {median * 1e3:9.3f} ms "
            f"({work / median / 1e9:6.3f} G transitions/s), best {best * 1e3:9.3f} ms "
            f"({work / best / 1e9:6.3f} G/s), log_prob={log_prob:.6f}"
        )


if __name__ == "__main__":
    main()
