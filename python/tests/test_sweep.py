"""`python -m cdts.sweep` on a local Ray: every episode once, rows equal to the episodes run here,
a worker killed mid-sweep and a driver killed mid-sweep losing and duplicating nothing, Ray on the
loopback interface only, the summary's intervals, and bad arguments refused."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

# Ray and pyarrow are optional for a user's run of the suite; CI sets CDTS_REQUIRE_RAY so that a
# missing package fails instead of skipping.
if os.environ.get("CDTS_REQUIRE_RAY"):
    import pyarrow  # noqa: F401
    import ray  # noqa: F401
else:
    pytest.importorskip("ray")
    pytest.importorskip("pyarrow")

from cdts import sweep  # noqa: E402
from cdts.sweep_summary import _separations, summarize, wilson  # noqa: E402

ENV = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}


def command(*args):
    return [sys.executable, "-m", "cdts.sweep", *args, "--no-progress"]


def run(*args, timeout=300):
    return subprocess.run(command(*args), capture_output=True, text=True, timeout=timeout, env=ENV)


def rows(out):
    return sweep.read_table(str(out)).to_pylist()


def without_timing(row):
    return {k: v for k, v in row.items() if k not in sweep.TIMING}


def assert_each_once(out, kind, expected):
    keys = [r["key"] for r in rows(out)]
    assert len(keys) == len(set(keys)), [k for k in set(keys) if keys.count(k) > 1]
    assert sorted(keys) == sorted(sweep.episode_key(kind, s) for s in expected)


def specs(kind, argv):
    return sweep.episode_specs(kind, sweep.parser().parse_args([kind, *argv]))


def test_a_sweep_of_each_kind_holds_every_episode_once_and_as_run_here(tmp_path):
    plate = ["--episodes", "2", "--magnitudes", "60", "--algebras", "dq", "cga", "--backends", "native"]
    ik = ["--episodes", "2", "--spreads", "0.4", "--tasks", "align-axes", "reach-plane", "--algebras", "dq", "pga"]
    for kind, argv in (("balance-plate", plate), ("ik-basin", ik)):
        out = tmp_path / kind
        done = run(kind, *argv, "--workers", "2", "--out", str(out))
        assert done.returncode == 0, done.stderr
        report = json.loads(done.stdout.strip().splitlines()[-1])
        expected = specs(kind, argv + ["--out", str(out)])
        assert report["episodes"] == len(expected) and report["lost"] == 0, report
        assert_each_once(out, kind, expected)
        # The same parameters give the same row in this process, bit for bit, timing aside.
        here = {sweep.episode_key(kind, s): without_timing(sweep.run_episode(kind, s)) for s in expected}
        assert all(without_timing(r) == here[r["key"]] for r in rows(out))
        markdown = summarize(str(out))
        assert markdown.startswith(f"# {kind}: {len(expected)} episodes"), markdown
        assert all((out / f"summary.{ext}").stat().st_size > 5000 for ext in ("png", "svg"))
        assert (out / "summary.md").read_text() == markdown
        again = run(kind, *argv, "--out", str(out))
        assert again.returncode != 0 and "--resume" in again.stderr


def ray_workers_running(name="ray::run_chunk"):
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if f.read().split(b"\0")[0].decode(errors="replace").startswith(name):
                    found.append(int(pid))
        except OSError:
            pass
    return found


def wait_for(predicate, timeout, what):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def test_a_worker_killed_mid_sweep_loses_nothing_and_duplicates_nothing(tmp_path):
    argv = ["--episodes", "8", "--magnitudes", "60", "--algebras", "dq", "--backends", "native", "--workers", "2",
            "--flush-rows", "1", "--out", str(tmp_path)]
    driver = subprocess.Popen(command("balance-plate", *argv), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=ENV, start_new_session=True)
    try:
        # Once a part is written, kill a worker in the middle of its episode.
        wait_for(lambda: sweep.part_files(str(tmp_path)) if tmp_path.joinpath("_sweep.json").exists() else [], 120,
                 "the first part file")
        victim = wait_for(ray_workers_running, 60, "a running episode")[0]
        os.kill(victim, signal.SIGKILL)
        out, err = driver.communicate(timeout=240)
    finally:
        if driver.poll() is None:
            os.killpg(driver.pid, signal.SIGKILL)
    assert driver.returncode == 0, err
    report = json.loads(out.strip().splitlines()[-1])
    assert report["lost"] == 0 and report["episodes"] == 8, report
    assert_each_once(tmp_path, "balance-plate", specs("balance-plate", argv))


def test_a_driver_killed_mid_sweep_leaves_a_table_that_resumes_to_each_episode_once(tmp_path):
    argv = ["--episodes", "3", "--spreads", "0.3", "0.8", "--tasks", "reach-point", "align-axes", "--algebras",
            "cga", "dq", "--chunk", "1", "--workers", "2", "--flush-rows", "1", "--out", str(tmp_path)]
    expected = specs("ik-basin", argv)
    driver = subprocess.Popen(command("ik-basin", *argv), stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV,
                              start_new_session=True)
    try:
        wait_for(lambda: len(sweep.part_files(str(tmp_path))) >= 3 if tmp_path.joinpath("_sweep.json").exists()
                 else False, 120, "three part files")
    finally:
        os.killpg(driver.pid, signal.SIGKILL)
        driver.communicate(timeout=60)
    before = rows(tmp_path)
    assert 3 <= len(before) < len(expected), len(before)
    resumed = run("ik-basin", *argv, "--resume")
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads(resumed.stdout.strip().splitlines()[-1])["episodes"] == len(expected) - len(before)
    assert_each_once(tmp_path, "ik-basin", expected)


LOOPBACK = {"0100007F", "00000000000000000000000001000000", "0000000000000000FFFF00000100007F"}


def listening():
    """The TCP sockets listening on this machine: `(address hex, port hex)`."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        with open(table) as f:
            for line in f.readlines()[1:]:
                fields = line.split()
                if fields[3] == "0A":
                    found.add(tuple(fields[1].split(":")))
    return found


def test_the_local_ray_listens_on_the_loopback_interface_only():
    before = listening()
    script = ("import json, cdts.sweep as s; ray = s.start_ray(None, 1); "
              "print(json.dumps([n['NodeManagerAddress'] for n in ray.nodes()])); "
              "import sys; sys.stdout.flush(); sys.stdin.read(); ray.shutdown()")
    child = subprocess.Popen([sys.executable, "-c", script], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                             env=ENV)
    try:
        nodes = json.loads(child.stdout.readline())
        opened = listening() - before
    finally:
        child.communicate("", timeout=60)
    assert nodes == ["127.0.0.1"]
    assert len(opened) >= 3 and all(address in LOOPBACK for address, _ in opened), opened


def test_the_wilson_interval_matches_its_formula_at_known_points():
    low, high = wilson(5, 10)
    assert abs(low - 0.236593) < 1e-6 and abs(high - 0.763407) < 1e-6
    assert wilson(0, 10)[0] == 0.0 and abs(wilson(0, 10)[1] - 0.277533) < 1e-6
    assert wilson(0, 0) == (0.0, 1.0)


@settings(max_examples=200, deadline=None)
@given(st.integers(1, 10_000), st.data())
def test_the_wilson_interval_holds_the_rate_and_narrows_with_more_episodes(n, data):
    k = data.draw(st.integers(0, n))
    low, high = wilson(k, n)
    assert 0.0 <= low <= k / n <= high <= 1.0
    wider = wilson(k, n)
    narrower = wilson(4 * k, 4 * n)
    assert narrower[1] - narrower[0] < wider[1] - wider[0]


def test_only_intervals_that_do_not_overlap_are_reported_as_separate():
    stats = {(("cga", "native"), 60.0): (10, 10, *wilson(10, 10)), (("dq", "native"), 60.0): (10, 0, *wilson(0, 10)),
             (("pga", "native"), 60.0): (10, 5, *wilson(5, 10))}
    found = _separations(stats, "push (N)")
    assert len(found) == 1 and "cga native 10/10 vs dq native 0/10" in found[0], found


@pytest.mark.parametrize("argv, message", [
    (["balance-plate", "--episodes", "0", "--out", "x"], "at least 1"),
    (["balance-plate", "--magnitudes", "nan", "--out", "x"], "magnitudes"),
    (["ik-basin", "--spreads", "-1", "--out", "x"], "spreads"),
    (["balance-plate", "--pushes", "1000", "--out", "x"], "pushes"),
    (["ik-basin", "--episodes", "1000000000", "--out", "x"], "more than"),
    (["balance-plate", "--workers", "0", "--out", "x"], "workers"),
    (["ik-basin", "--first-seed", "-1", "--out", "x"], "first-seed"),
])
def test_bad_arguments_are_refused_before_ray_starts(argv, message):
    with pytest.raises(SystemExit, match=message):
        sweep.main(argv)


def test_a_directory_that_is_not_a_sweep_is_refused(tmp_path):
    with pytest.raises(SystemExit, match="not a sweep"):
        summarize(str(tmp_path))
    # --out a file, and a dataset with a part that is not Parquet: messages, not tracebacks.
    (tmp_path / "file").write_text("x")
    with pytest.raises(SystemExit, match="--out"):
        sweep.main(["balance-plate", "--out", str(tmp_path / "file")])
    broken = tmp_path / "broken"
    sweep.Dataset(str(broken), "ik-basin", {}, resume=False)
    (broken / "part-0.parquet").write_text("not parquet")
    with pytest.raises(SystemExit, match="not a readable sweep"):
        summarize(str(broken))
    with pytest.raises(SystemExit, match="--out"):
        sweep.main(["ik-basin", "--resume", "--out", str(broken)])
    other = tmp_path / "plate"
    sweep.Dataset(str(other), "balance-plate", {}, resume=False)
    with pytest.raises(SystemExit, match="balance-plate sweep, not ik-basin"):
        sweep.Dataset(str(other), "ik-basin", {}, resume=True)
