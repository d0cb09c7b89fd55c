"""Episodes per second of a balance-plate sweep: in this process (no engine), and on a local Ray
with 1 and with 2 workers, in interleaved rounds, the best of each. Prints a Markdown table and
the engine's overhead per episode (Ray with 1 worker against the plain loop), and the same for
millisecond-long ik-basin episodes one per Ray task (`--chunk 1`), where the overhead shows.

    python python/examples/sweep_scaling.py [--episodes 24] [--rounds 3]"""

import argparse
import json
import subprocess
import sys
import tempfile
import time

from cdts import sweep


def sweep_seconds(kind, argv, workers):
    with tempfile.TemporaryDirectory() as out:
        done = subprocess.run([sys.executable, "-m", "cdts.sweep", kind, *argv, "--workers", str(workers),
                               "--out", out, "--no-progress"], capture_output=True, text=True, check=True)
        return json.loads(done.stdout.strip().splitlines()[-1])["seconds"]


def in_process_seconds(kind, specs):
    start = time.perf_counter()
    for spec in specs:
        sweep.run_episode(kind, spec)
    return time.perf_counter() - start


def measure(kind, argv, rounds):
    """`{way: best seconds}` and the number of episodes."""
    specs = sweep.episode_specs(kind, sweep.parser().parse_args([kind, *argv, "--out", "x"]))
    best = {"in process": float("inf"), "Ray, 1 worker": float("inf"), "Ray, 2 workers": float("inf")}
    for _ in range(rounds):
        best["in process"] = min(best["in process"], in_process_seconds(kind, specs))
        best["Ray, 1 worker"] = min(best["Ray, 1 worker"], sweep_seconds(kind, argv, 1))
        best["Ray, 2 workers"] = min(best["Ray, 2 workers"], sweep_seconds(kind, argv, 2))
    return best, len(specs)


def table(title, best, n):
    print(f"| {title} | seconds | episodes/s | vs 1 worker |")
    print("|---|---|---|---|")
    for name, seconds in best.items():
        print(f"| {name} | {seconds:.3f} | {n / seconds:.2f} | {best['Ray, 1 worker'] / seconds:.2f}x |")
    overhead = (best["Ray, 1 worker"] - best["in process"]) / n * 1e3
    print(f"\nRay's overhead per episode (1 worker against the plain loop): {overhead:.2f} ms\n")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--episodes", type=int, default=24, help="episodes per run (seeds of dq and cga, native)")
    p.add_argument("--rounds", type=int, default=3)
    a = p.parse_args()
    plate = ["--episodes", str(a.episodes // 2), "--magnitudes", "60", "--algebras", "dq", "cga", "--backends",
             "native"]
    best, n = measure("balance-plate", plate, a.rounds)
    table(f"{n} balance-plate episodes, best of {a.rounds} interleaved rounds", best, n)
    ik = ["--episodes", "100", "--spreads", "0.3", "--tasks", "align-axes", "--algebras", "dq", "--backends", "native",
          "--chunk", "1"]
    best, n = measure("ik-basin", ik, a.rounds)
    table(f"{n} ik-basin episodes (align-axes, DQ), one per Ray task, best of {a.rounds}", best, n)


if __name__ == "__main__":
    main()
