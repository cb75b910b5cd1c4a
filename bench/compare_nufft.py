#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""freqmc's fast spectrum side by side with FINUFFT and ducc0 on identical inputs.

For each case (input class, dimension, N points, modes per axis) and tolerance: the
same points in [0,1)^d with real weights in [-0.3, 0.7), the type-1 sums
S(k) = sum_i w_i exp(-2 pi i k.x_i), one-shot calls (planning included) timed over
several repetitions (median) in interleaved rounds (best round), and for each library the achieved error
max_k |S - S_exact| / sum|w_i| on sampled frequencies, S_exact from freqmc's exact
evaluator. Then the ratio of freqmc's time to the faster peer's. freqmc's one-shot
time is fast_spectrum() called again and again (its plans cached, as FFTW caches its
own); "cold" makes every plan anew, FFTW's included.

Input classes: "uniform" (independent uniform points), "clustered" (90 % of the points
in 16 Gaussian clusters of standard deviation 0.005, wrapped; the cells under a cluster
hold thousands of points), "seam" (every coordinate within a few 0.01 of 0, on both
sides of the seam, so every point's kernel wraps), and "few" (few points on a large
grid, where the FFT dominates). The CPU (model, and whether it has AVX2 / AVX-512) is
printed first and stored in the JSON.

Usage (from the repository, after building bench/nufft_driver):
    python3 bench/compare_nufft.py [--driver build/bench/nufft_driver] [--threads 1 2]
        [--reps 5] [--rounds 3] [--quick] [--json out.json]
It creates its own virtual environment (bench/.venv) with finufft, ducc0 and numpy.
"""
import argparse, json, os, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from bench_venv import ensure  # noqa: E402

PACKAGES = {"numpy": "numpy", "finufft": "finufft", "ducc0": "ducc0"}


def ensure_venv():
    ensure(PACKAGES)


CASES = [  # (input class, dimension, N, modes per axis)
    ("uniform", 2, 10**6, 512),
    ("uniform", 2, 10**5, 256),
    ("uniform", 1, 10**6, 10**5),
    ("uniform", 3, 10**6, 64),
    ("clustered", 1, 10**6, 10**5),
    ("clustered", 2, 10**6, 512),
    ("clustered", 3, 10**6, 64),
    ("seam", 1, 10**6, 10**5),
    ("seam", 2, 10**6, 512),
    ("seam", 3, 10**6, 64),
    ("few", 1, 10**3, 10**6),
    ("few", 2, 10**4, 1025),
    ("few", 3, 10**4, 160),
]
TOLERANCES = [1e-3, 1e-6, 1e-9, 1e-12, 1e-13]


def wrap(x):
    """x mod 1 in [0, 1): a tiny negative x would round to 1.0 otherwise."""
    import numpy as np
    y = np.mod(x, 1.0)
    y[y >= 1.0] = 0.0
    return y


def points_of_class(rng, kind, N, d):
    """N points in [0,1)^d of one input class (see the module comment)."""
    import numpy as np
    if kind in ("uniform", "few"):
        return rng.random((N, d))
    if kind == "clustered":
        centres = rng.random((16, d))
        x = rng.random((N, d))
        inside = rng.random(N) < 0.9
        which = rng.integers(0, 16, size=N)
        x[inside] = centres[which[inside]] + 0.005 * rng.standard_normal((int(inside.sum()), d))
        return wrap(x)
    if kind == "seam":
        return wrap(0.02 * rng.standard_normal((N, d)))
    raise ValueError(kind)


def cpu_description():
    """The CPU's model name and its widest vector extension, from /proc/cpuinfo."""
    model, flags = "unknown CPU", set()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() == "model name" and model == "unknown CPU":
                    model = value.strip()
                elif key.strip() == "flags" and not flags:
                    flags = set(value.split())
    except OSError:
        pass
    vector = "AVX-512" if "avx512f" in flags else "AVX2+FMA" if {"avx2", "fma"} <= flags else "SSE"
    return {"model": model, "vector": vector, "cores": os.cpu_count()}


def main():
    ensure_venv()
    import numpy as np
    import finufft
    import ducc0

    parser = argparse.ArgumentParser()
    parser.add_argument("--driver", default=os.path.join(HERE, "..", "build", "bench", "nufft_driver"))
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--reps", type=int, default=5, help="calls per round (median)")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds (best of)")
    parser.add_argument("--quick", action="store_true", help="N/10 points, for a smoke test")
    parser.add_argument("--json", default=None)
    parser.add_argument("--dims", type=int, nargs="+", default=[1, 2, 3], help="only these dimensions")
    parser.add_argument("--classes", nargs="+", default=["uniform", "clustered", "seam", "few"],
                        help="only these input classes")
    parser.add_argument("--tols", type=float, nargs="+", default=TOLERANCES, help="only these tolerances")
    args = parser.parse_args()
    cpu = cpu_description()
    print(f"CPU: {cpu['model']} ({cpu['vector']}, {cpu['cores']} cores); finufft {finufft.__version__}, "
          f"ducc0 {ducc0.__version__}", flush=True)

    rng = np.random.default_rng(2026)
    rows = []
    work = tempfile.mkdtemp(prefix="freqmc_nufft_")
    for kind, d, N, M in CASES:
        if d not in args.dims or kind not in args.classes:
            continue
        if args.quick:
            N //= 10
        K = M // 2
        x = points_of_class(rng, kind, N, d)
        w = rng.random(N) - 0.3
        points = os.path.join(work, "points.bin")
        np.concatenate([x.ravel(), w]).astype(np.float64).tofile(points)
        # Sampled frequencies: the corners, the axes' ends, and random ones, inside the
        # peers' mode range [-M/2, M/2 - 1] (freqmc's grid is [-M/2, M/2]).
        ks = [np.full(d, -K), np.full(d, K - 1), np.zeros(d, dtype=np.int64)]
        ks += [rng.integers(-K, K, size=d) for _ in range(61)]
        ks = np.array(ks, dtype=np.int64)
        freqs = os.path.join(work, "freqs.bin")
        ks.tofile(freqs)
        ref_out = os.path.join(work, "reference.bin")
        subprocess.check_call([args.driver, "reference", str(d), points, freqs, ref_out])
        ref = np.fromfile(ref_out, dtype=np.float64)
        mass = ref[-1]
        exact = ref[:-1].view(np.complex128)

        coords = [2 * np.pi * x[:, j] for j in range(d)]
        cw = w.astype(np.complex128)
        shape = (M,) * d

        def sampled_peer(out):  # peers: out[k0 + M/2, k1 + M/2, ...]
            return np.array([out[tuple(k + K)] for k in ks])

        def sampled_freqmc(values):  # freqmc: axis 0 fastest over [-K, K]
            side = 2 * K + 1
            idx = [sum((k[j] + K) * side**j for j in range(d)) for k in ks]
            return values[idx]

        for tol in args.tols:
            for threads in args.threads:
                row = {"class": kind, "cpu": cpu, "dim": d, "N": N, "modes": M, "tol": tol, "threads": threads}
                env = dict(os.environ, OMP_NUM_THREADS=str(threads))
                out = os.path.join(work, "freqmc.bin")

                def timed(f):
                    times, result = [], None
                    for _ in range(args.reps):
                        t = time.perf_counter()
                        result = f()
                        times.append(time.perf_counter() - t)
                    return 1e3 * float(np.median(times)), result

                fin = {1: finufft.nufft1d1, 2: finufft.nufft2d1, 3: finufft.nufft3d1}[d]
                coord = np.ascontiguousarray(np.stack(coords, axis=1))
                # Rounds of (freqmc, FINUFFT, ducc0), each a median of --reps calls; each
                # library keeps its best round. Interleaving spreads the machine's noise
                # over the three instead of letting one burst land on one library.
                best = {"freqmc": [], "freqmc_cold": [], "freqmc_reused": [], "finufft": [], "ducc0": []}
                for _ in range(args.rounds):
                    line = subprocess.check_output([args.driver, "time", str(d), points, str(K), str(tol),
                                                    str(args.reps), out], env=env, text=True)
                    info = json.loads(line)
                    best["freqmc"].append(info["one_shot_ms"])
                    best["freqmc_cold"].append(info["cold_ms"])
                    best["freqmc_reused"].append(info["reused_ms"])
                    try:
                        ms, r_fin = timed(lambda: fin(*coords, cw, shape if d > 1 else M, eps=tol, isign=-1,
                                                      nthreads=threads))
                        best["finufft"].append(ms)
                    except RuntimeError as refusal:  # FINUFFT ≥ 2.6 refuses tolerances it deems out of reach
                        r_fin, finufft_refusal = None, str(refusal)
                    ms, r_ducc = timed(lambda: ducc0.nufft.nu2u(points=cw, coord=coord, forward=True, epsilon=tol,
                                                                nthreads=threads, out=np.empty(shape, np.complex128)))
                    best["ducc0"].append(ms)
                values = np.fromfile(out, dtype=np.complex128)
                row["freqmc_ms"] = min(best["freqmc"])
                row["freqmc_cold_ms"] = min(best["freqmc_cold"])
                row["freqmc_reused_ms"] = min(best["freqmc_reused"])
                row["freqmc_width"] = info["width"]
                row["freqmc_error"] = float(np.max(np.abs(sampled_freqmc(values) - exact)) / mass)
                if r_fin is not None:
                    row["finufft_ms"] = min(best["finufft"])
                    row["finufft_error"] = float(np.max(np.abs(sampled_peer(r_fin) - exact)) / mass)
                else:  # compared with ducc0 alone
                    row["finufft_ms"], row["finufft_error"], row["finufft_refused"] = None, None, finufft_refusal
                row["ducc0_ms"] = min(best["ducc0"])
                row["ducc0_error"] = float(np.max(np.abs(sampled_peer(r_ducc) - exact)) / mass)
                peers = [t for t in (row["finufft_ms"], row["ducc0_ms"]) if t is not None]
                row["ratio"] = row["freqmc_ms"] / min(peers)
                finufft_text = (f"finufft {row['finufft_ms']:7.1f} ms (err {row['finufft_error']:.1e})"
                                if r_fin is not None else "finufft refused the tolerance")
                rows.append(row)
                print(f"{kind:>9} {d}-D N={N:>7} modes={M:>6}^{d} tol={tol:.0e} threads={threads}: "
                      f"freqmc {row['freqmc_ms']:7.1f} ms (cold {row['freqmc_cold_ms']:6.1f}, W={info['width']}, "
                      f"err {row['freqmc_error']:.1e})  {finufft_text}"
                      f"  ducc0 {row['ducc0_ms']:7.1f} ms (err {row['ducc0_error']:.1e})  ratio {row['ratio']:.2f}",
                      flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
