#!/usr/bin/env bash
# Runs one egress binary through the commands whose outputs a refactor must leave byte-identical
# (issue 19, acceptance 5) and writes every output under OUT, with wall-clock fields removed.
# Compare two binaries (e.g. the commit before a refactor and after it):
#   validation/refactor/snapshot.sh /tmp/egress-before /tmp/snap-before
#   validation/refactor/snapshot.sh target/release/egress /tmp/snap-after
#   diff -r /tmp/snap-before /tmp/snap-after && echo identical
# Usage: validation/refactor/snapshot.sh EGRESS_BINARY OUT [--quick]
#   --quick skips the long regenerations (validate-multibody, compare tower, the population runs).
set -uo pipefail
EG="$(realpath "$1")"
OUT="$2"
QUICK=0
[[ "${3:-}" == "--quick" ]] && QUICK=1
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
rm -rf "$OUT"
mkdir -p "$OUT"
OUT="$(realpath "$OUT")"
cd "$ROOT"
# one case: NAME then the command line; stdout, stderr and the exit code are kept beside the outputs
run() {
  local name="$1"; shift
  ( "$@" ) > "$OUT/$name.stdout" 2> "$OUT/$name.stderr"
  echo "$?" > "$OUT/$name.rc"
}
run simulate_default "$EG" simulate --out "$OUT/simulate_default"
run simulate_atb95 "$EG" simulate --occupant atb-95m --seat aces2 --posture deck --no-settle --out "$OUT/simulate_atb95"
run simulate_deck "$EG" simulate --atb validation/atb/decks/ejection.lin --out "$OUT/simulate_deck"
run simulate_human "$EG" simulate --atb validation/atb/decks/human.lin --out "$OUT/simulate_human"
for d in validation/atb/decks/*.lin; do
  b="$(basename "$d" .lin)"
  run "import_$b" "$EG" atb import "$d" --out "$OUT/import_$b"
done
run atb_compare "$EG" atb compare "$OUT/simulate_atb95" validation/atb/reference/base.csv --out "$OUT/atb_compare"
run seat_check_aces2 "$EG" seat check seats/aces2.ron
run seat_check_tower "$EG" seat check seats/tower.ron
run seat_plot "$EG" seat plot seats/aces2.ron --out "$OUT/seat_plot.png"
run sweep "$EG" sweep --vary pulse_scale=0.8,1.0 --jobs 2 --duration 0.15 --out "$OUT/sweep"
run sweep_s1 "$EG" sweep --vary pulse_scale=0.8,1.0 --jobs 2 --duration 0.15 --shard 1/2 --out "$OUT/shard-1"
run sweep_s2 "$EG" sweep --vary pulse_scale=0.8,1.0 --jobs 2 --duration 0.15 --shard 2/2 --out "$OUT/shard-2"
run merge "$EG" merge "$OUT/shard-1" "$OUT/shard-2" --out "$OUT/merged"
run compare_aces2 "$EG" compare --out "$OUT/compare_aces2"
run tower_loop "$EG" tower-loop --out "$OUT/tower_loop"
run paper "$EG" paper --out "$OUT/paper" --no-curves
run synth "$EG" synth --effect stiffening --out "$OUT/synth"
run occupant "$EG" occupant --sex female --percentile 5 --out "$OUT/female-5.ron"
run dri "$EG" dri --tower 15.5,45.5,0.170,0.169
run lumped "$EG" lumped validation/paper/table2/sim-A4KPAQD-linear.ron --tower 15.5,45.5,0.170,0.169 --csv "$OUT/lumped.csv"
if [[ $QUICK == 0 ]]; then
  run compare_tower "$EG" compare --seat tower --allow-unsettled --out "$OUT/compare_tower"
  run validate_multibody "$EG" validate-multibody --out "$OUT/validate_multibody"
  run tower_loop_linear "$EG" tower-loop --baseline linear --out "$OUT/tower_loop_linear"
fi
# wall-clock fields aside: JSON keys and Markdown table cells named wall, progress bars
find "$OUT" -type f \( -name '*.json' -o -name '*.md' -o -name '*.stdout' -o -name '*.stderr' -o -name '*.csv' -o -name '*.ron' \) -print0 |
  xargs -0 sed -i -E -e '/wall/d' -e '/elapsed|ETA/d' -e 's#'"$OUT"'#OUT#g'
# the convergence table's last column is wall time per step (validate-multibody)
find "$OUT" -type f \( -name 'validation.md' -o -name 'validate_multibody.stdout' \) -print0 |
  xargs -0 -r sed -i -E 's/^(\| (default|half step|exact reference) \|.*\|) [0-9.]+ \|$/\1 wall \|/'
echo "snapshot in $OUT"
