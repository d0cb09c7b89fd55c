#!/usr/bin/env bash
# Peak memory of `cdts eval` against batch size: a request of N two-arm configurations on
# stdin, the response to /dev/null; prints N, request bytes, response bytes, peak RSS (MB) and
# the peak minus the request's size. A benchmark, not a test: run it by hand.
#   benches/memory.sh [path/to/cdts] [N ...]      (default: target/release/cdts, 1000 10000 100000)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/cdts}"
shift || true
sizes=("${@:-1000 10000 100000}")
[ -x "$bin" ] || cargo build --release --quiet
python3 - "$bin" ${sizes[@]} <<'PY'
import json, os, resource, subprocess, sys, tempfile
binary, sizes = sys.argv[1], [int(n) for n in sys.argv[2:]]
q = [0.3, -0.6, 0.2, -2.1, 0.4, 1.7, -0.5, -0.4, 0.3, -0.7, -1.5, -0.2, 2.2, 1.1]
print("| configurations | request (MB) | response (MB) | peak RSS (MB) | peak - request (MB) |")
print("|---:|---:|---:|---:|---:|")
for n in sizes:
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        f.write('{"configurations": [')
        f.write(",".join(json.dumps([x + 1e-6 * k for x in q]) for k in range(n)))
        f.write("]}")
        path = f.name
    size = os.path.getsize(path)
    # Each run in its own child of a fresh process, so that RUSAGE_CHILDREN is this run's peak.
    probe = ("import resource,subprocess,sys\n"
             "with open(sys.argv[2]) as i:\n"
             "  p = subprocess.Popen([sys.argv[1], 'eval'], stdin=i, stdout=subprocess.PIPE)\n"
             "  n = 0\n"
             "  while chunk := p.stdout.read(1 << 20): n += len(chunk)\n"
             "  code = p.wait()\n"
             "print(code, n, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", probe, binary, path], capture_output=True, text=True).stdout.split()
    code, response, rss_kb = int(out[0]), int(out[1]), int(out[2])
    os.unlink(path)
    status = "" if code == 0 else f" (exit {code})"
    print(f"| {n} | {size/1e6:.1f} | {response/1e6:.1f} | {rss_kb/1024:.0f}{status} | {rss_kb/1024 - size/2**20:.0f} |")
PY
