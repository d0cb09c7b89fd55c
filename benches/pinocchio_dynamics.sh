#!/usr/bin/env bash
# Native Pinocchio RNEA / ABA / CRBA timings for the Panda (median ns, one JSON line), built against
# the Pinocchio headers that ../shared/bench/pinocchio_native.sh installs (run that first once).
# Usage: benches/pinocchio_dynamics.sh [WORKDIR]  (default $TMPDIR/pinocchio-native)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
W=${1:-${TMPDIR:-/tmp}/pinocchio-native}
P=$(ls -d "$W"/venv/lib/python3*/site-packages/cmeel.prefix | head -1)
if [ ! -x "$W/pin_dynamics" ] || [ "$HERE/pinocchio_dynamics.cpp" -nt "$W/pin_dynamics" ]; then
  g++ -std=c++17 -O3 -DNDEBUG -Wno-deprecated-declarations \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
    -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -DBOOST_FUSION_INVOKE_FUNCTION_OBJECT_MAX_ARITY=12 \
    -I"$P/include" -I"$P/include/eigen3" "$HERE/pinocchio_dynamics.cpp" -o "$W/pin_dynamics"
fi
"$W/pin_dynamics"
