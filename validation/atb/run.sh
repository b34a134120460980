#!/usr/bin/env bash
# egress on ATB's ACES II deck (the ATB 95th male in the ACES II seat, no settle: the deck's initial
# conditions) and on ATB's three one-change variants, each compared with ATB V.3's own run of it
# (validation/atb/reference/). Writes validation/atb/<variant>/compare.{md,json,png} and summary.md.
# Usage (from anywhere): validation/atb/run.sh
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
cd "$ROOT"
cargo build -q --release
EG="$ROOT/target/release/egress"
OUT="${OUT:-$ROOT/out/atb}"
mkdir -p "$OUT"
# As ATB computes it: plane contacts at ATB's point of application (rho from the friction function,
# PLELP) unless CONTACT=deepest; belt points lift off as ATB's HBPLAY unless LIFT_OFF=false
CONTACT="${CONTACT:-deck}"
LIFT_OFF="${LIFT_OFF:-true}"
declare -A SETS=(
  [base]=""
  [nowind]="--set wind=false"
  [norotation]="--set seat_rotation=false"
  [seatframe_comp]="--set card_c=seat_axes"
)
for v in base nowind norotation seatframe_comp; do
  # shellcheck disable=SC2086
  "$EG" simulate --occupant atb-95m --seat aces2 --posture deck --no-settle --set contact_point="$CONTACT" --set belt_lift_off="$LIFT_OFF" ${SETS[$v]} --out "$OUT/$v" > "$OUT-$v.log" 2>&1 || { cat "$OUT-$v.log"; exit 1; }
  "$EG" atb compare "$OUT/$v" "$HERE/reference/$v.csv" --out "$HERE/$v" > /dev/null
done
python3 - "$HERE" <<'PY'
import json, sys, os
here = sys.argv[1]
rows = []
for v in ["base", "nowind", "norotation", "seatframe_comp"]:
    c = json.load(open(os.path.join(here, v, "compare.json")))
    ch = {d["channel"]: d for d in c["channels"]}
    def pk(name):
        d = ch.get(name)
        return "-" if d is None else f'{d["reference_peak"][0]/1e3:.2f} / {d["run_peak"][0]/1e3:.2f} ({d["peak_diff_pct"]:+.0f} %)'
    g = c["cg_path"]
    rows.append(f'| {v} | {g["rms_pct_first_0_2_s"]:.1f} % | {g["rms_pct"]:.1f} % | {pk("joint_force:P[N]")} | {pk("joint_force:W[N]")} | {pk("joint_force:HP[N]")} | {pk("plane_normal_force:1[N]")} | {ch["segment_accel:H[g]"]["reference_peak"][0]:.1f} / {ch["segment_accel:H[g]"]["run_peak"][0]:.1f} g |')
head = "| run | C.G. path RMS, first 0.2 s | C.G. path RMS, 0.5 s | P force kN, ATB / egress | W force | HP force | seat pan | head accel |\n|---|---|---|---|---|---|---|---|\n"
open(os.path.join(here, "summary.md"), "w").write(head + "\n".join(rows) + "\n")
print(head + "\n".join(rows))
PY
