#!/usr/bin/env python3
"""Time hmmlearn's Viterbi on the matrices of lrpd-core/benches/viterbi.rs,
or side by side with this crate's dense Viterbi on identical log-matrices.

`--kind uniform` (the default): the problems come from the same SplitMix64
generator as lrpd-core/benches/viterbi.rs, drawn in the same order (start
probabilities, transition rows, then T x K log-emissions), with the same
left-to-right normalisation. `--kind sticky`: random sticky transition
matrices (Dirichlet rows mixed with 0.1 x identity) and Gaussian
log-emissions (numpy, seeded by K).

Without `--side` it times `model.decode` and prints G state-transitions per
second (T*K*K / time). With `--side` it times hmmlearn's C++
`_hmmc.viterbi` and, in the same run, lrpd-core's `viterbi_dense` (the bench
binary `lrpd-core/benches/viterbi_side.rs`, built with `cargo bench
--no-run`) on the very same log-matrices, checks that the paths are
identical and prints the ratio of the best times.

Usage: pip install hmmlearn==0.3.3 numpy
       python3 scripts/hmmlearn_bench.py [--repeat N]
       python3 scripts/hmmlearn_bench.py --side --kind sticky --t 100000 --repeat 5
"""

import argparse
import json
import pathlib
import subprocess
import tempfile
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


def sticky_problem(k, t):
    rng = np.random.default_rng(k)
    startprob = rng.dirichlet(np.ones(k))
    transmat = 0.9 * rng.dirichlet(np.ones(k), size=k) + 0.1 * np.eye(k)
    log_emissions = rng.normal(-1.0, 2.0, size=(t, k))
    return startprob, transmat, log_emissions


ROOT = pathlib.Path(__file__).resolve().parent.parent


def side_binary():
    """Builds lrpd-core's `viterbi_side` bench binary and returns its path."""
    out = subprocess.run(
        ["cargo", "bench", "-p", "lrpd-core", "--bench", "viterbi_side", "--no-run",
         "--message-format=json"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") \
                and msg["target"]["name"] == "viterbi_side":
            return msg["executable"]
    raise SystemExit("viterbi_side was not built")


def side(args, ks, make):
    from hmmlearn import _hmmc

    binary = side_binary()
    t = args.t
    print(f"kind={args.kind} T={t}, best of {args.repeat} each (seconds); ratio = hmmlearn / lrpd")
    print("|   K | lrpd-core best | hmmlearn _hmmc.viterbi best | ratio | same path |")
    print("|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        problem_file = pathlib.Path(tmp) / "problem.bin"
        path_file = pathlib.Path(tmp) / "path.bin"
        for k in ks:
            startprob, transmat, log_emissions = make(k, t)
            # `_hmmc.viterbi` takes linear start and transition
            # probabilities and takes their logs itself (std::log); the bench
            # binary takes the same logs (f64::ln: the same libm).
            pi = np.ascontiguousarray(startprob, dtype=np.float64)
            a = np.ascontiguousarray(transmat, dtype=np.float64)
            log_b = np.ascontiguousarray(log_emissions, dtype=np.float64)
            with open(problem_file, "wb") as f:
                f.write(np.array([k, t], dtype="<u8").tobytes())
                f.write(pi.astype("<f8").tobytes())
                f.write(a.astype("<f8").tobytes())
                f.write(log_b.astype("<f8").tobytes())
            _hmmc.viterbi(pi, a, log_b)  # warm-up
            times = []
            for _ in range(args.repeat):
                start = time.perf_counter()
                log_prob, path = _hmmc.viterbi(pi, a, log_b)
                times.append(time.perf_counter() - start)
            ref_best = min(times)
            out = subprocess.run(
                [binary, str(problem_file), str(path_file), str(args.repeat)],
                check=True, capture_output=True, text=True,
            ).stdout
            fields = dict(kv.split("=") for kv in out.split())
            ours = float(fields["best_s"])
            ours_path = np.fromfile(path_file, dtype="<u4")
            same = bool(np.array_equal(ours_path, np.asarray(path)))
            print(f"| {k:3d} | {ours * 1e3:9.3f} ms | {ref_best * 1e3:9.3f} ms | "
                  f"{ref_best / ours:5.2f}x | {'yes' if same else 'NO'} |", flush=True)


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
    parser.add_argument("--kind", choices=("uniform", "sticky"), default="uniform")
    parser.add_argument("--ks", default=None,
                        help="comma-separated K (default: 2,16,32,64; with --side 2..8,12,16,24,31,32,33,48,64)")
    parser.add_argument("--side", action="store_true",
                        help="time lrpd-core's viterbi_dense side by side, on the same log-matrices")
    args = parser.parse_args()
    t = args.t
    make = problem if args.kind == "uniform" else sticky_problem
    default_ks = "2,3,4,5,6,7,8,12,16,24,31,32,33,48,64" if args.side else "2,16,32,64"
    ks = [int(k) for k in (args.ks or default_ks).split(",")]
    if args.side:
        side(args, ks, make)
        return
    for k in ks:
        startprob, transmat, log_emissions = make(k, t)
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
