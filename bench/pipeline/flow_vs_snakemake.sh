#!/usr/bin/env bash
# flow against Snakemake on the same generated workflow: SAMPLES chains of STEPS jobs each
# (default 100 x 100 = 10,000 jobs, plus the `all` target). Both read the very same file: the
# workflow uses only syntax the two share.
#
#   bench/pipeline/flow_vs_snakemake.sh [FLOW_BINARY] [SAMPLES] [STEPS]
#
# Measures, for each tool, in its own scratch directory:
#   DAG build     --dag on a fresh directory (parse, build the graph, print DOT)
#   dry run       -n on a fresh directory (every job must run; each is listed with its reason)
#   no-op rerun   a real run once everything is up to date (best of 3 for flow)
# Times come from /usr/bin/time (10 ms resolution): wall and CPU (user + system).
# flow builds the outputs once with -j2; Snakemake gets a copy of them (cp -a keeps the times, so
# its mtime checks pass) instead of running 10,000 jobs itself.
set -euo pipefail
flow=${1:-build/release/bin/flow}
samples=${2:-100}
steps=${3:-100}
flow=$(realpath "$flow")
command -v snakemake > /dev/null || { echo "snakemake not found (Debian package 'snakemake')" >&2; exit 2; }
work=$(mktemp -d /tmp/flow_bench.XXXXXX)
trap 'rm -rf "$work"' EXIT

generate() {
  echo "rule all:"
  echo "    input: expand(\"out/s{s}/step$((steps - 1)).txt\", s=range($samples))"
  echo
  echo "rule step0:"
  echo "    output: \"out/s{s}/step0.txt\""
  echo "    shell: \"echo {wildcards.s} > {output}\""
  for ((k = 1; k < steps; k++)); do
    echo
    echo "rule step$k:"
    echo "    input: \"out/s{s}/step$((k - 1)).txt\""
    echo "    output: \"out/s{s}/step$k.txt\""
    echo "    shell: \"cat {input} > {output}; echo $k >> {output}\""
  done
}

# Runs "$@" quietly and prints "WALL CPU" in seconds (CPU = user + system, children included).
# On a shared machine the wall time includes waiting for a core; the CPU time does not.
seconds() {
  local out=$work/time.txt
  /usr/bin/time -f "%e %U %S" -o "$out" "$@" > /dev/null 2>&1 || { echo "failed: $*" >&2; exit 1; }
  awk '{printf "%.3f %.3f\n", $1, $2 + $3}' "$out"
}

ratio() {  # /usr/bin/time resolves 10 ms: below that a ratio means nothing
  awk -v a="$1" -v b="$2" 'BEGIN { if (b < 0.01) print "n/a"; else printf "%.1fx\n", a / b }'
}

best_of_3() {  # the run with the least wall time
  local best="" t
  for _ in 1 2 3; do
    t=$(seconds "$@")
    if [ -z "$best" ] || (($(echo "${t% *} < ${best% *}" | bc -l))); then best=$t; fi
  done
  echo "$best"
}

mkdir -p "$work/flow" "$work/snake"
generate > "$work/flow/Snakefile"
cp "$work/flow/Snakefile" "$work/snake/Snakefile"
jobs=$((samples * steps))
echo "workflow: $samples samples x $steps steps = $jobs jobs (+ all); $(nproc) cores; $(snakemake --version | head -1) is Snakemake's version"

cd "$work/flow"
f_dag=$(best_of_3 "$flow" -s Snakefile --dag)
f_dry=$(best_of_3 "$flow" -s Snakefile -n)
echo "building the outputs once with flow -j2 ..."
f_build=$(seconds "$flow" -s Snakefile -j2 -q)
f_noop=$(best_of_3 "$flow" -s Snakefile -j2)
"$flow" -s Snakefile -j2 2>&1 | grep -q "nothing to be done" || { echo "flow's no-op rerun did work" >&2; exit 1; }

cd "$work/snake"
s_dag=$(seconds snakemake -s Snakefile --cores 2 --dag)
s_dry=$(seconds snakemake -s Snakefile --cores 2 -n)
cp -a "$work/flow/out" "$work/snake/out"
s_noop=$(seconds snakemake -s Snakefile --cores 2)
snakemake -s Snakefile --cores 2 -n 2>&1 | grep -q "Nothing to be done" || echo "note: Snakemake's no-op rerun planned work" >&2

printf "\n%-12s %10s %10s %14s %14s %10s %10s\n" "measure" "flow wall" "flow CPU" "snakemake wall" \
  "snakemake CPU" "wall ratio" "CPU ratio"
for row in "DAG build:$f_dag:$s_dag" "dry run:$f_dry:$s_dry" "no-op rerun:$f_noop:$s_noop"; do
  IFS=: read -r name f s <<< "$row"
  read -r fw fc <<< "$f"
  read -r sw sc <<< "$s"
  printf "%-12s %9.3fs %9.3fs %13.3fs %13.3fs %10s %10s\n" "$name" "$fw" "$fc" "$sw" "$sc" \
    "$(ratio "$sw" "$fw")" "$(ratio "$sc" "$fc")"
done
read -r bw bc_ <<< "$f_build"
printf "\nflow's first build of all %d jobs with -j2: %.1f s wall, %.1f s CPU (%.2f ms wall per job)\n" "$jobs" "$bw" \
  "$bc_" "$(echo "$bw * 1000 / $jobs" | bc -l)"
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg) (on $(nproc) cores)"
