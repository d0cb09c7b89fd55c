"""Seeded research sweeps on Ray, kept as a Parquet dataset, every episode exactly once.

    python -m cdts.sweep balance-plate --episodes 50 --magnitudes 40 80 120 160 --out runs/plate
    python -m cdts.sweep ik-basin --episodes 50 --spreads 0.3 0.6 1.0 --out runs/ik
    python -m cdts.sweep summarize runs/plate

An episode (``cdts.episodes``) is a pure function of its parameters: the same parameters give the
same row on any worker, bit for bit, its timing columns (``TIMING``) aside. Each Ray task takes
one core and runs its episodes on one thread.

Without ``--address`` Ray starts on this machine, on the loopback interface only, without its
dashboard and with its usage statistics off; ``--address`` joins a running cluster instead.

The dataset is a directory of Parquet part files. A part is written under a hidden name and
renamed when closed, so a sweep killed at any moment leaves a readable table of whole parts, and
``--resume`` runs only the episodes not in it. Only the driver writes, and it drops a row whose
key it has already written, so Ray's retry of a task whose worker died adds no second row."""

import argparse
import json
import math
import os
import signal
import sys
import time

from . import episodes

#: The columns that time an episode: not reproducible, left out of bit-for-bit comparisons.
TIMING = ("step_us_median", "step_us_max", "solve_us", "episode_s")

#: The parameters that name an episode, by kind: no two rows of a dataset share them.
KEYS = {
    "balance-plate": ("seed", "magnitude", "pushes", "plant", "algebra", "backend"),
    "ik-basin": ("seed", "spread", "task", "formulation", "algebra", "backend"),
}

#: Ray retries a task whose worker died this many times.
RETRIES = 4

#: The most episodes one sweep takes (its specs and keys are held in the driver's memory).
MAX_EPISODES = 1_000_000

_MANIFEST = "_sweep.json"


def _schema(kind):
    import pyarrow as pa

    f64, i64, text, flag = pa.float64(), pa.int64(), pa.string(), pa.bool_()
    common = [("key", text), ("seed", i64), ("algebra", text), ("backend", text)]
    if kind == "balance-plate":
        columns = common + [
            ("magnitude", f64), ("pushes", i64), ("plant", text), ("push_list", text), ("success", flag), ("failure", text),
            ("max_tilt_deg", f64), ("max_grasp_drift_m", f64), ("max_grasp_turn_deg", f64),
            ("max_height_loss_m", f64), ("recovery_s", f64), ("failed_steps", i64),
            ("step_us_median", f64), ("step_us_max", f64), ("episode_s", f64),
        ]
    else:
        columns = common + [
            ("spread", f64), ("task", text), ("formulation", text), ("converged", flag), ("status", text),
            ("iterations", i64), ("residual_norm", f64), ("constraint_norm", f64), ("task_error", f64),
            ("solve_us", f64), ("episode_s", f64),
        ]
    return pa.schema(columns)


def episode_key(kind, spec):
    """The episode's name in the dataset: its ``KEYS`` joined by ``/``."""
    return "/".join(repr(spec[k]) if isinstance(spec[k], float) else str(spec[k]) for k in KEYS[kind])


def episode_specs(kind, args):
    """Every episode of the sweep ``args`` describes, in the order they are submitted."""
    seeds = range(args.first_seed, args.first_seed + args.episodes)
    specs = []
    if kind == "balance-plate":
        for magnitude in args.magnitudes:
            for seed in seeds:
                for algebra in args.algebras:
                    for backend in args.backends:
                        spec = {"seed": seed, "magnitude": float(magnitude), "pushes": args.pushes,
                                "plant": args.plant}
                        specs.append({**spec, "algebra": algebra, "backend": backend})
    else:
        formulations = [f for f in episodes.FORMULATIONS if f[2] in args.algebras and f[0] in args.tasks]
        for spread in args.spreads:
            for seed in seeds:
                for task, formulation, algebra in formulations:
                    for backend in args.backends:
                        spec = {"seed": seed, "spread": float(spread), "task": task, "formulation": formulation}
                        specs.append({**spec, "algebra": algebra, "backend": backend})
    return specs


def run_episode(kind, spec):
    """One episode's row: its key, parameters, outcome and wall time (``episode_s``)."""
    start = time.perf_counter()
    if kind == "balance-plate":
        pushes = episodes.random_pushes(spec["seed"], spec["magnitude"], spec["pushes"])
        row = episodes.balance_plate(spec["seed"], pushes, spec["algebra"], spec["backend"], spec["plant"])
        row.update(magnitude=spec["magnitude"], pushes=spec["pushes"], push_list=json.dumps(pushes))
    else:
        row = episodes.ik_basin(spec["seed"], spec["task"], spec["formulation"], spec["algebra"], spec["backend"],
                                spec["spread"])
    row["episode_s"] = time.perf_counter() - start
    row["key"] = episode_key(kind, spec)
    return row


def run_chunk(kind, specs):
    """The rows of ``specs``, one after the other on this worker's one core."""
    return [run_episode(kind, spec) for spec in specs]


def passed(kind, row):
    """Whether an episode succeeded (balance-plate) or converged (ik-basin)."""
    return bool(row["success"] if kind == "balance-plate" else row["converged"])


class Dataset:
    """The sweep's directory: its manifest and its part files, written by one driver."""

    def __init__(self, out, kind, parameters, resume):
        self.out, self.kind, self.schema = out, kind, _schema(kind)
        os.makedirs(out, exist_ok=True)
        manifest = os.path.join(out, _MANIFEST)
        if os.path.exists(manifest):
            with open(manifest) as f:
                found = json.load(f)["kind"]
            if found != kind:
                raise SystemExit(f"{out} holds a {found} sweep, not {kind}")
        self.keys = set(read_table(out).column("key").to_pylist()) if os.path.exists(manifest) else set()
        if self.keys and not resume:
            raise SystemExit(f"{out} already holds {len(self.keys)} episodes: pass --resume to go on with it, "
                             "or choose another --out")
        with open(manifest + ".tmp", "w") as f:
            json.dump({"kind": kind, "parameters": parameters}, f, indent=1, sort_keys=True)
        os.replace(manifest + ".tmp", manifest)
        self.buffer, self.dropped, self.flushed_at = [], 0, time.monotonic()

    def add(self, rows):
        """Keeps the rows whose key is new; returns them."""
        kept = []
        for row in rows:
            if row["key"] in self.keys:
                self.dropped += 1
                continue
            self.keys.add(row["key"])
            kept.append(row)
        self.buffer.extend(kept)
        return kept

    def flush(self):
        """Writes the buffered rows as one part: a hidden file, renamed once closed."""
        if not self.buffer:
            return
        import pyarrow as pa
        import pyarrow.parquet as pq

        table = pa.Table.from_pylist([{k: r.get(k) for k in self.schema.names} for r in self.buffer], self.schema)
        name = f"part-{time.time_ns():020d}-{os.getpid()}.parquet"
        hidden = os.path.join(self.out, "." + name)
        pq.write_table(table, hidden)
        os.replace(hidden, os.path.join(self.out, name))
        self.buffer, self.flushed_at = [], time.monotonic()


def part_files(out):
    """The closed part files of the sweep in ``out``, oldest first."""
    return sorted(os.path.join(out, n) for n in os.listdir(out) if n.startswith("part-") and n.endswith(".parquet"))


def read_table(out):
    """The sweep's rows as a pyarrow Table: its closed parts (a part being written is hidden)."""
    import pyarrow.dataset as ds

    with open(os.path.join(out, _MANIFEST)) as f:
        kind = json.load(f)["kind"]
    return ds.dataset(part_files(out), format="parquet", schema=_schema(kind)).to_table()


def start_ray(address, workers):
    """Joins the cluster at ``address``, or starts Ray here with ``workers`` cores (default: all),
    on the loopback interface only, without dashboard or usage statistics."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")
    if address is None:
        # Ray's switch for a single-machine Ray: the node's address becomes 127.0.0.1, and every
        # Ray server binds to it alone (not to all interfaces). Read when Ray is imported.
        os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
    import ray

    quiet = {"log_to_driver": False, "logging_level": "ERROR"}
    if address is None:
        ray.init(num_cpus=workers or os.cpu_count(), include_dashboard=False, **quiet)
    else:
        ray.init(address=address, **quiet)
    return ray


def _chunks(specs, size):
    return (specs[i:i + size] for i in range(0, len(specs), size))


def _open(kind, args):
    """The dataset in ``--out``, the episodes it lacks, and Ray started or joined."""
    parameters = {k: v for k, v in vars(args).items() if k not in ("command", "out", "address", "resume", "progress")}
    try:
        data = Dataset(args.out, kind, parameters, args.resume)
    except (OSError, ValueError, KeyError) as e:  # pyarrow's errors are ValueErrors or OSErrors
        raise SystemExit(f"--out {args.out}: {e}") from None
    todo = [s for s in episode_specs(kind, args) if episode_key(kind, s) not in data.keys]
    try:
        ray = start_ray(args.address, args.workers)
    except (ConnectionError, RuntimeError, ValueError) as e:
        raise SystemExit(f"Ray did not start{f' at --address {args.address}' if args.address else ''}: {e}") from None
    return data, todo, ray


def _run(ray, kind, todo, data, args, bar):
    """Submits ``todo`` in chunks (a bounded window of them in flight), keeps each result's new
    rows and writes parts as they fill; returns ``(failed, lost)`` episodes."""
    remote = ray.remote(num_cpus=1, max_retries=RETRIES)(run_chunk)
    chunks = _chunks(todo, args.chunk or (1 if kind == "balance-plate" else 24))
    window = 4 * max(1, int(ray.cluster_resources().get("CPU", 1)))
    failed, lost, pending = 0, 0, {}
    while True:
        while len(pending) < window and (chunk := next(chunks, None)) is not None:
            pending[remote.remote(kind, chunk)] = chunk
        if not pending:
            return failed, lost
        done, _ = ray.wait(list(pending), num_returns=1)
        chunk = pending.pop(done[0])
        try:
            rows = ray.get(done[0])
        except (ray.exceptions.RayError, ValueError) as e:
            lost += len(chunk)
            print(f"{len(chunk)} episodes lost ({type(e).__name__}): {e}", file=sys.stderr)
            continue
        kept = data.add(rows)
        failed += sum(not passed(kind, r) for r in kept)
        bar.update(len(rows))
        bar.set_postfix(failed=failed, refresh=False)
        if len(data.buffer) >= args.flush_rows or time.monotonic() - data.flushed_at >= args.flush_seconds:
            data.flush()


def sweep(kind, args):
    """Runs the sweep; returns the process's exit status (0: every episode is in the dataset)."""
    from tqdm import tqdm

    data, todo, ray = _open(kind, args)
    bar = tqdm(total=len(todo), unit="episode", disable=not args.progress, file=sys.stderr)
    start = time.perf_counter()
    try:
        failed, lost = _run(ray, kind, todo, data, args, bar)
    finally:
        data.flush()
        bar.close()
    elapsed, ran = time.perf_counter() - start, len(todo) - lost
    print(json.dumps({"episodes": ran, "failed": failed, "lost": lost, "duplicates_dropped": data.dropped,
                      "seconds": round(elapsed, 3), "episodes_per_second": round(ran / elapsed, 3) if elapsed > 0 else None}))
    ray.shutdown()
    return 1 if lost else 0


def _sweep_parser(sub, kind, help_):
    p = sub.add_parser(kind, help=help_)
    p.add_argument("--episodes", type=int, default=10, help="seeds per level (default 10)")
    p.add_argument("--first-seed", type=int, default=0, help="the first seed (default 0)")
    p.add_argument("--algebras", nargs="+", choices=["cga", "dq", "pga"], default=["cga", "dq", "pga"])
    p.add_argument("--backends", nargs="+", choices=["native", "canonical"], default=["native", "canonical"])
    p.add_argument("--out", required=True, help="the dataset's directory")
    p.add_argument("--address", help="a running Ray cluster to join (default: start Ray on this machine)")
    p.add_argument("--workers", type=int, help="cores of the local Ray (default: all)")
    p.add_argument("--resume", action="store_true", help="go on with the dataset in --out")
    p.add_argument("--chunk", type=int, help="episodes per Ray task (default 1 for balance-plate, 24 for ik-basin)")
    p.add_argument("--flush-rows", type=int, default=64, help="rows per part file, at most")
    p.add_argument("--flush-seconds", type=float, default=10.0, help="seconds between part files, at most")
    p.add_argument("--no-progress", dest="progress", action="store_false", help="no progress bar")
    return p


def parser():
    """The command line of ``python -m cdts.sweep``."""
    top = argparse.ArgumentParser(prog="python -m cdts.sweep", description=__doc__.split("\n\n")[0])
    sub = top.add_subparsers(dest="command", required=True)
    p = _sweep_parser(sub, "balance-plate", "random pushes on the welded plate: the Rust plant (or MuJoCo's) and MPC")
    p.add_argument("--magnitudes", nargs="+", type=float, default=[40.0, 80.0, 120.0, 160.0],
                   help="push magnitudes (N), one level each")
    p.add_argument("--pushes", type=int, default=1, help="pushes per episode (default 1)")
    p.add_argument("--plant", choices=episodes.PLANTS, default="rust",
                   help="the Rust closed chain (default) or MuJoCo's welded plate (mujoco installed)")
    p = _sweep_parser(sub, "ik-basin", "the paper's IK tasks from random starts, every formulation")
    p.add_argument("--spreads", nargs="+", type=float, default=[0.3, 0.6, 1.0],
                   help="start spreads around the ready configuration (rad), one level each")
    p.add_argument("--tasks", nargs="+", choices=episodes.TASKS, default=episodes.TASKS)
    s = sub.add_parser("summarize", help="rates with 95%% intervals: a Markdown table and figures (PNG, SVG)")
    s.add_argument("dir")
    return top


def _check(args):
    if args.episodes < 1 or (args.chunk is not None and args.chunk < 1) or args.flush_rows < 1:
        raise SystemExit("--episodes, --chunk and --flush-rows must be at least 1")
    if args.first_seed < 0:
        raise SystemExit("--first-seed must be at least 0")
    if args.workers is not None and args.workers < 1:
        raise SystemExit("--workers must be at least 1")
    levels = len(getattr(args, "magnitudes", getattr(args, "spreads", [])))
    per_level = len(args.algebras) * len(args.backends) * (len(episodes.FORMULATIONS) if hasattr(args, "spreads") else 1)
    if args.episodes * levels * per_level > MAX_EPISODES:
        raise SystemExit(f"--episodes: {args.episodes} seeds make more than the {MAX_EPISODES:,} episodes a sweep takes")
    for name, top in (("magnitudes", 1e4), ("spreads", 2 * math.pi)):
        for v in getattr(args, name, []):
            if not (math.isfinite(v) and 0 <= v <= top):
                raise SystemExit(f"--{name}: {v} is not in [0, {top:g}]")
    if not 1 <= getattr(args, "pushes", 1) <= 100:
        raise SystemExit("--pushes: from 1 to 100")


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def main(argv=None):
    args = parser().parse_args(argv)
    if args.command == "summarize":
        from .sweep_summary import summarize

        print(summarize(args.dir))
        return 0
    _check(args)
    # A SIGTERM ends the sweep as Ctrl-C does: the buffered rows are written first.
    signal.signal(signal.SIGTERM, _interrupt)
    try:
        return sweep(args.command, args)
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    from cdts.sweep import main as _main

    sys.exit(_main())
