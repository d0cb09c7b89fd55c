"""Episodes per second of a balance-plate sweep: in this process (no engine), and on a local Ray
with 1 and with 2 workers, in interleaved rounds, the best of each. Prints a Markdown table and
the engine's overhead per episode (Ray with 1 worker against the plain loop).

    python python/examples/sweep_scaling.py [--episodes 24] [--rounds 3]"""

import argparse
import json
import subprocess
import sys
import tempfile
import time

from cdts import sweep


def sweep_seconds(argv, workers):
    with tempfile.TemporaryDirectory() as out:
        done = subprocess.run([sys.executable, "-m", "cdts.sweep", "balance-plate", *argv, "--workers", str(workers),
                               "--out", out, "--no-progress"], capture_output=True, text=True, check=True)
        return json.loads(done.stdout.strip().splitlines()[-1])["seconds"]


def in_process_seconds(specs):
    start = time.perf_counter()
    for spec in specs:
        sweep.run_episode("balance-plate", spec)
    return time.perf_counter() - start


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--episodes", type=int, default=24, help="episodes per run (seeds of dq and cga, native)")
    p.add_argument("--rounds", type=int, default=3)
    a = p.parse_args()
    argv = ["--episodes", str(a.episodes // 2), "--magnitudes", "60", "--algebras", "dq", "cga", "--backends",
            "native"]
    specs = sweep.episode_specs("balance-plate", sweep.parser().parse_args(["balance-plate", *argv, "--out", "x"]))
    best = {"in process": float("inf"), "Ray, 1 worker": float("inf"), "Ray, 2 workers": float("inf")}
    for _ in range(a.rounds):
        best["in process"] = min(best["in process"], in_process_seconds(specs))
        best["Ray, 1 worker"] = min(best["Ray, 1 worker"], sweep_seconds(argv, 1))
        best["Ray, 2 workers"] = min(best["Ray, 2 workers"], sweep_seconds(argv, 2))
    n = len(specs)
    print(f"| {n} balance-plate episodes, best of {a.rounds} interleaved rounds | seconds | episodes/s | vs 1 worker |")
    print("|---|---|---|---|")
    for name, seconds in best.items():
        print(f"| {name} | {seconds:.2f} | {n / seconds:.2f} | {best['Ray, 1 worker'] / seconds:.2f}x |")
    overhead = (best["Ray, 1 worker"] - best["in process"]) / n * 1e3
    print(f"\nThe engine's overhead per episode (Ray, 1 worker, against the plain loop): {overhead:.1f} ms")


if __name__ == "__main__":
    main()
