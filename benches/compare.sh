#!/usr/bin/env bash
# This project against native Pinocchio, in the same minutes: ROUNDS rounds (default 3) of
# ../shared/bench/pinocchio_native.sh, benches/pinocchio_dynamics.sh and `cdts bench --json` for
# both backends (canonical, native),
# interleaved so that every round sees the same machine load; prints the README's comparison tables.
# Every tool reports medians of its own repetitions; over the rounds the table keeps each kernel's
# best (least disturbed) round, the same estimator for both sides, because load bursts on this
# shared 2-core machine only ever add time.
# Usage: benches/compare.sh [ROUNDS] [PINOCCHIO_NATIVE_SCRIPT]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROUNDS=${1:-5}
NATIVE=${2:-$HERE/../../shared/bench/pinocchio_native.sh}
OUT=$(mktemp -d)
cargo build --release --quiet --manifest-path "$HERE/../Cargo.toml"
for r in $(seq "$ROUNDS"); do
  "$NATIVE" 2>/dev/null | tail -1 >"$OUT/pin_kin.$r"
  "$HERE/pinocchio_dynamics.sh" 2>/dev/null | tail -1 >"$OUT/pin_dyn.$r"
  "$HERE/../target/release/cdts" bench --json --backend canonical >"$OUT/cdts.$r"
  "$HERE/../target/release/cdts" bench --json --backend native >"$OUT/native.$r"
done
python3 - "$OUT" "$ROUNDS" <<'EOF'
import json, sys
out, rounds = sys.argv[1], int(sys.argv[2])
load = lambda name: [json.load(open(f"{out}/{name}.{r}")) for r in range(1, rounds + 1)]
kin, dyn, ours, native = load("pin_kin"), load("pin_dyn"), load("cdts"), load("native")
best = min
def mine(kernel, algebra, runs=None):
    values = [r[kernel].get(algebra) for r in (runs or ours) if r[kernel].get(algebra) is not None]
    return best(values) if values else None
def pin(runs, key):
    return best(r[key] for r in runs)
dyn_keys = {k: k for k in dyn[0]}
rows = [
    ("FK (end-effector motor)", "fk", "FK + tcp frame", pin(kin, "fk_plus_tcp_frame_ns")),
    ("FK + analytic Jacobian 8x7", "jacobian", "frame Jacobian LWA", pin(kin, "frame_jacobian_tcp_LWA_ns")),
    ("FK + geometric Jacobian (LWA)", "geometric_jacobian", "frame Jacobian LWA", pin(kin, "frame_jacobian_tcp_LWA_ns")),
    ("FK + geometric J and J̇ (LWA)", "geometric_jacobian_with_rates", "frame Jacobian + time variation LWA", pin(dyn, "frame_jacobian_time_variation_LWA_ns")),
    ("RNEA", "rnea", "rnea", pin(dyn, next(k for k in dyn_keys if k.startswith("rnea")))),
    ("forward dynamics", "forward_dynamics", "aba", pin(dyn, next(k for k in dyn_keys if k.startswith("aba")))),
    ("closed chain: 2 Pandas + plate, forward dynamics", "closed_chain_forward_dynamics", "constraintDynamics", pin(dyn, "constraint_dynamics_ns")),
]
print(f"best of {rounds} rounds (ns)\n")
print("| kernel | canonical dq / cga (ns) | native dq / cga (ns) | Pinocchio (same rounds) | canonical / Pinocchio | native / Pinocchio |")
print("|---|---|---|---|---|---|")
for label, kernel, pname, p in rows:
    d, c = mine(kernel, "dq"), mine(kernel, "cga")
    nd, nc = mine(kernel, "dq", native), mine(kernel, "cga", native)
    print(f"| {label} | {d:.0f} / {c:.0f} | {nd:.0f} / {nc:.0f} | {pname} {p:.0f} | {d / p:.2f}x / {c / p:.2f}x | {nd / p:.2f}x / {nc / p:.2f}x |")
print("\n| kernel | canonical dq / cga / pga (ns) | native dq / cga / pga (ns) | native cga / dq | native pga / dq |")
print("|---|---|---|---|---|")
fmt = lambda v: "—" if v is None else f"{v:.0f}"
for kernel in sorted(ours[0]):
    d, c, g = (mine(kernel, a) for a in ("dq", "cga", "pga"))
    nd, nc, ng = (mine(kernel, a, native) for a in ("dq", "cga", "pga"))
    ratio = lambda x: f"{x / nd:.2f}" if nd and x else "—"
    print(f"| {kernel} | {fmt(d)} / {fmt(c)} / {fmt(g)} | {fmt(nd)} / {fmt(nc)} / {fmt(ng)} | {ratio(nc)} | {ratio(ng)} |")
EOF
rm -r "$OUT"
