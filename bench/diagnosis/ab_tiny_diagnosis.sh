#!/bin/bash
# Two builds of `diagnose` on one fixed tiny-box workload, alternately, with the ratio of their wall
# times: the simulations the diagnosis runs at the scale of the test suite's reduced benchmark (the
# base and three candidates' sensitivity runs, compression and shear, two seeds: 32 simulations,
# no refit, an empty cache each time). Both must give the same diagnosis; the script checks that
# their rankings and residuals agree.
#
#   bench/diagnosis/ab_tiny_diagnosis.sh BASE_BUILD [NEW_BUILD] [ROUNDS]
#
# BASE_BUILD, NEW_BUILD: build folders (e.g. a worktree's build/release, and build/release).
set -euo pipefail
if [[ $# -lt 1 || $1 == -h || $1 == --help ]]; then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
  exit $([[ $# -lt 1 ]] && echo 2 || echo 0)
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
base=$1 new=${2:-$root/build/release} rounds=${3:-2}
for b in "$base" "$new"; do
  [[ -x $b/analysis/diagnosis/diagnose ]] || { echo "ab_tiny_diagnosis: $b/analysis/diagnosis/diagnose: not built" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$new/data/parse-recordings" --source surrogate --out "$work/recordings" > "$work/parse.log" 2>&1 ||
  { cat "$work/parse.log" >&2; exit 1; }
run() {  # build label -> seconds
  rm -rf "$work/cache"
  local start end
  start=$(date +%s.%N)
  (cd "$root" && "$1/analysis/diagnosis/diagnose" --profile quick --patch analysis/diagnosis/tiny-profile.json \
    --model calcite_cdm --ballast calcite --tests all --recordings "$work/recordings" --seeds 1 2 \
    --mechanisms contact_creep abrasion rolling_resistance --no-refit --cache "$work/cache" \
    --out "$work/$2.json" > "$work/$2.log" 2>&1)
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
printf "%-6s %10s %10s %8s\n" round base_s new_s ratio
for ((k = 1; k <= rounds; ++k)); do
  tb=$(run "$base" base)
  tn=$(run "$new" new)
  printf "%-6s %10.1f %10.1f %8.2f\n" "$k" "$tb" "$tn" "$(echo "$tb / $tn" | bc -l)"
done
python3 - "$work/base.json" "$work/new.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
same = all(a[k] == b[k] for k in ("residuals", "ranking", "errors_before"))
print("same diagnosis:", "yes" if same else "NO")
sys.exit(0 if same else 1)
PY
