#!/bin/bash
# A paper-scale specimen at rest, for `dem-bench --packing`: make-specimen's Calcite HM specimen
# (3317 clumps, settling and ten pre-compaction cycles), then 60 ms under gravity with damping 0.3
# and no plate load. make-specimen stops at the last lift-off of the plate, while the specimen is
# still springing back (975 contacts, 4938 a few thousand steps later); at rest it has about 10,300.
# At most 11 minutes on two cores (645 s with builds running beside it).
#
#   bench/solver/specimen_at_rest.sh [OUT_DIR] [BUILD]
#
# OUT_DIR: where the snapshots go (build/dem-bench-specimen); BUILD: a build folder (build/release).
# Prints the dem-bench command that times the specimen beside YADE and LIGGGHTS.
set -euo pipefail
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mkdir -p "${1:-$root/build/dem-bench-specimen}" && cd "${1:-$root/build/dem-bench-specimen}" && pwd)
build=${2:-$root/build/release}
for p in solver/make-specimen solver/dem-run bench/solver/dem-bench; do
  [[ -x $build/$p ]] || { echo "specimen_at_rest: $build/$p: not built" >&2; exit 2; }
done
specimen=$out/calcite-hm-rep1.h5 rest=$out/calcite-hm-rep1-rest.h5
# Snapshots are written under a temporary name and renamed, so a file that exists is whole.
[[ -f $specimen ]] || "$build/solver/make-specimen" -c "$root/config/paper.json" -m calcite_hm -r 1 -o "$specimen"
cat > "$out/at-rest.json" <<EOF
{
  "_comment": "written by bench/solver/specimen_at_rest.sh: the specimen left to come to rest",
  "start_from": "$(basename "$specimen")",
  "gravity": [0, 0, -9.81], "numerical_damping": 0.3,
  "run": {"duration": "60 ms"},
  "output": {"recording": "at-rest-recording.h5", "record_every": "5 ms", "snapshot": "$(basename "$rest")"}
}
EOF
"$build/solver/dem-run" --quiet "$out/at-rest.json"
echo "specimen at rest: $rest"
echo "time it: $build/bench/solver/dem-bench --work $out --packing $rest --threads 2 --rounds 5 --yade --liggghts"
