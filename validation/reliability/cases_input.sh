# Issue 23, the input side: sourced by run.sh (its `t` checker, `section`, `$EG`, `$ROOT`, `$TOWER`,
# `QUICKRUN` and fixtures), run in its temporary folder. Fixtures this file needs are made here.
# Each section is one item of the issue: sizes bounded before allocation, unphysical input exit 2,
# values quoted in the units written, options that do not apply, outputs checked before the run,
# sweeps and merge.

# ---------------------------------------------------------------- fixtures
printf 'time[s],seat_accel[g]\n0,0\n10000,10\n' > ms_as_s.csv           # milliseconds under time[s]
printf 'time[s],seat_accel[g]\n0,0\n0.05,100000\n0.1,0\n' > g1e5.csv   # a 1e5 g pulse
python3 -c "
import sys
sys.stdout.write('time[s],seat_accel[g]\n' + '0,0\n' * 10000001)" > rows_11m.csv  # 10 000 001 rows
sed '0,/weight_lb: 24.87/s//weight_lb: 1e300/' "$ROOT/occupants/gebod-50m.ron" > mass1e300.ron
grep -q "weight_lb: 1e300" mass1e300.ron || { echo "fixture mass1e300.ron: weight not found" >&2; exit 1; }
python3 - "$ROOT/occupants/gebod-50m.ron" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
# the first segment's ellipsoid semi-axes: 1000 in (25 m), then -2 in
m = re.search(r"semi_axes_in: \(([^)]*)\)", text)
assert m, "semi_axes_in not found"
open("axis_huge.ron", "w").write(text[:m.start()] + "semi_axes_in: (1000.0, 5.0, 5.0)" + text[m.end():])
open("axis_neg.ron", "w").write(text[:m.start()] + "semi_axes_in: (-2.0, 5.0, 5.0)" + text[m.end():])
PY
# the ACES II seat with a contact friction coefficient of 50 and a belt-point one of 99
sed 's/name: "FRICTION FUNC.", x_unit: In, y_unit: Dimensionless, form: Constant(0.5)/name: "FRICTION FUNC.", x_unit: In, y_unit: Dimensionless, form: Constant(50.0)/' "$ROOT/seats/aces2.ron" > friction50.ron
sed 's/form: Constant(0.99), d4: 0.99)/form: Constant(0.99), d4: 99.0)/' "$ROOT/seats/aces2.ron" > beltfriction99.ron
grep -q "Constant(50.0)" friction50.ron && grep -q "d4: 99.0" beltfriction99.ron || { echo "fixture friction: not edited" >&2; exit 1; }
# the GEBOD occupant with its segment list written seven times (105 segments)
python3 - "$ROOT/occupants/gebod-50m.ron" <<'PY'
import sys
text = open(sys.argv[1]).read()
i = text.index("segments: [") + len("segments: [")
depth, j = 1, i
while depth:  # the matching `]`, past comments and strings
    c = text[j]
    if text.startswith("//", j):
        j = text.index("\n", j); continue
    if c == '"':
        j = text.index('"', j + 1) + 1; continue
    depth += {"[": 1, "]": -1}.get(c, 0); j += 1
body = text[i:j - 1].rstrip()
body += "" if body.endswith(",") else ","
open("segments105.ron", "w").write(text[:i] + body * 7 + text[j - 1:])
PY
# a sweep of two runs, one of which fails (the Hybrid III in its file's own posture does not come
# to rest), as two shards
"$EG" sweep --occupant hybrid3-50m --vary posture=ejection,deck --duration 0.02 --shard 1/2 --out sh1 > /dev/null 2>&1
"$EG" sweep --occupant hybrid3-50m --vary posture=ejection,deck --duration 0.02 --shard 2/2 --out sh2 > /dev/null 2>&1
[[ -f sh1/summary.csv && -f sh2/summary.csv ]] || { echo "fixture shards: no summary.csv" >&2; exit 1; }
# shard 2's row of run r0002 given run r0001's value of posture
mkdir -p sh2bad && sed 's/^r0002,deck,/r0002,ejection,/' sh2/summary.csv > sh2bad/summary.csv
grep -q '^r0002,ejection,' sh2bad/summary.csv || { echo "fixture sh2bad: row not edited" >&2; exit 1; }

# ---------------------------------------------------------------- 1. bounds before allocation
section "issue 23: every size and span bounded before allocation (exit 2 naming the file and the bound)"
t "simulate: 2-row pulse over 1e4 s (ms under time[s])" 2 "ms_as_s.csv.*MAX_SEAT_GRID_POINTS" --absent i1 -- "$EG" simulate --pulse ms_as_s.csv "${QUICKRUN[@]}" --out i1
t "compare: the same pulse" 2 "ms_as_s.csv.*MAX_SEAT_GRID_POINTS" --absent i1 -- "$EG" compare --pulse ms_as_s.csv "${QUICKRUN[@]}" --out i1
t "sweep: the same pulse, refused before --out is made" 2 "ms_as_s.csv.*MAX_SEAT_GRID_POINTS" --absent i1 -- "$EG" sweep --pulse ms_as_s.csv --vary pulse_scale=1,2 "${QUICKRUN[@]}" --out i1
t "dri --pulse with 10 000 001 rows" 2 "rows_11m.csv.*10000001 rows.*MAX_SAMPLES" -- "$EG" dri --pulse rows_11m.csv
t "simulate --pulse with 10 000 001 rows" 2 "rows_11m.csv.*MAX_SAMPLES" --absent i1 -- "$EG" simulate --pulse rows_11m.csv "${QUICKRUN[@]}" --out i1
t "dri --pulse of 1e5 g" 2 "g1e5.csv:3.*100000 g.*MAX_SEAT_ACCEL_G" -- "$EG" dri --pulse g1e5.csv
t "lumped --pulse of 1e5 g" 2 "g1e5.csv:3.*MAX_SEAT_ACCEL_G" --absent i1.csv -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --pulse g1e5.csv --csv i1.csv
t "dri --tower with a 1e5 g peak" 2 "peak_g.*MAX_SEAT_ACCEL_G" -- "$EG" dri --tower 1e5,45.5,0.170,0.169
t "simulate --set pulse_scale=1000 (ACES II pulse past 500 g)" 2 "pulse_scale.*factor 1000.*MAX_SEAT_ACCEL_G" --absent i1 -- "$EG" simulate --set pulse_scale=1000 "${QUICKRUN[@]}" --out i1
t "simulate: a segment of 1e300 lb" 2 "mass1e300.ron.*segments\[0\].weight_lb.*1e300 lb.*MAX_SEGMENT_MASS_KG" --absent i1 -- "$EG" simulate --occupant mass1e300.ron "${QUICKRUN[@]}" --out i1
t "simulate: an ellipsoid semi-axis of 1000 in" 2 "axis_huge.ron.*semi_axes_in.*1000 in.*MAX_SEMI_AXIS_M" --absent i1 -- "$EG" simulate --occupant axis_huge.ron "${QUICKRUN[@]}" --out i1
sed 's/location_in_parent_in: (-1.45, 0.0, -2.24)/location_in_parent_in: (-1.45, 0.0, -2e300)/' "$ROOT/occupants/gebod-50m.ron" > farjoint.ron
sed 's/principal_moments_lb_in_s2: (0.9202, 0.8451, 1.0672)/principal_moments_lb_in_s2: (0.9202e300, 0.8451e300, 1.0672e300)/' "$ROOT/occupants/gebod-50m.ron" > hugemoments.ron
sed 's/(id: 2, name: "BACK PANEL.  13 DEGR", owner: Seat, points_in: ((0.0, 9.0, -40.0)/(id: 2, name: "BACK PANEL.  13 DEGR", owner: Seat, points_in: ((0.0, 9.0, -4e300)/' "$ROOT/seats/tower.ron" > farplane.ron
t "simulate: a joint 2e300 in from its segment (before: a posture error with a 1e300 mm gap)" 2 "farjoint.ron.*joints\[0\].location_in_parent_in.*-2e300 in.*MAX_SEGMENT_OFFSET_M" --absent i1 -- "$EG" simulate --occupant farjoint.ron "${QUICKRUN[@]}" --out i1
t "simulate: principal moments of 1e300 lb in s^2 (before: diverged in the settle, exit 1)" 2 "hugemoments.ron.*principal_moments_lb_in_s2.*lb in s\^2.*MAX_SEGMENT_MOMENT_KG_M2" --absent i1 -- "$EG" simulate --occupant hugemoments.ron "${QUICKRUN[@]}" --out i1
t "simulate: a plane point 4e300 in away (before: called collinear)" 2 "farplane.ron.*planes\[1\].points_in\[0\].*-4e300.*MAX_PLANE_POINT_M" --absent i1 -- "$EG" simulate --seat farplane.ron "${QUICKRUN[@]}" --out i1
t "simulate: an occupant of 105 segments" 2 "segments105.ron.*segments.*105 segments; at most 100 .limits::MAX_SEGMENTS" --absent i1 -- "$EG" simulate --occupant segments105.ron "${QUICKRUN[@]}" --out i1
t "simulate --set belt_slack_in=1e308" 2 "belt_slack_in.*1e308 in.*MAX_BELT_SLACK_M" --absent i1 -- "$EG" simulate --set belt_slack_in=1e308 --out i1
t "simulate --set belt_slack_m=5" 2 "belt_slack_m.*5 m.*MAX_BELT_SLACK_M" --absent i1 -- "$EG" simulate --set belt_slack_m=5 --out i1
t "simulate: a contact friction coefficient of 50" 2 "friction50.ron.*plane_contacts.*function 14.s coefficient 50.*MAX_FRICTION" --absent i1 -- "$EG" simulate --seat friction50.ron "${QUICKRUN[@]}" --out i1
t "simulate: a belt-point friction coefficient of 99" 2 "beltfriction99.ron.*points\[1\].friction.*is 99.*MAX_FRICTION" --absent i1 -- "$EG" simulate --seat beltfriction99.ron "${QUICKRUN[@]}" --out i1
t "simulate --set anchor_dz_m=-3" 2 "anchor_dz_m.*-3 m.*MAX_ANCHOR_MOVE_M" --absent i1 -- "$EG" simulate --set anchor_dz_m=-3 --out i1

# ---------------------------------------------------------------- 2. input errors exit 2
section "issue 23: an unphysical input or a bad --vary value exits 2 naming the field or the flag"
t "sweep --vary dt_s=1e-3 (was: numerical failure, exit 1)" 2 "--vary: run r0001 \(dt_s=1e-3\).*dt_s.*CFC 1000" --absent i2 -- "$EG" sweep --vary dt_s=1e-3 "${QUICKRUN[@]}" --out i2
t "sweep --vary cushion_scale=0.5,-1" 2 "--vary: run r0002 \(cushion_scale=-1\).*cushion_scale" --absent i2 -- "$EG" sweep --vary cushion_scale=0.5,-1 "${QUICKRUN[@]}" --out i2
t "sweep --vary belt_slack_in=0,1e308" 2 "--vary: run r0002.*belt_slack_in.*MAX_BELT_SLACK_M" --absent i2 -- "$EG" sweep --vary belt_slack_in=0,1e308 "${QUICKRUN[@]}" --out i2
t "sweep --vary anchor_dx_m=0,2" 2 "--vary: run r0002.*anchor_dx_m.*MAX_ANCHOR_MOVE_M" --absent i2 -- "$EG" sweep --vary anchor_dx_m=0,2 "${QUICKRUN[@]}" --out i2

# ---------------------------------------------------------------- 3. values in the units written
section "issue 23: a message quotes an imperial field's value as written, with its unit"
t "lumped k1_lb_per_in = -1000" 2 "k1_lb_per_in.*got -1000 lb/in" -- "$EG" lumped lumped_negk.ron --tower $TOWER
t "occupant weight_lb = -24.87" 2 "segments\[0\].weight_lb.*got -24.87 lb" --absent i3 -- "$EG" simulate --occupant negmass.ron --out i3
t "occupant semi_axes_in = -2" 2 "semi_axes_in.*got -2 in" --absent i3 -- "$EG" simulate --occupant axis_neg.ron --out i3

# ---------------------------------------------------------------- 4. options that do not apply
section "issue 23: an option that does not apply is refused naming both; a file or effect given twice is refused"
t "dri --pulse with --dt" 2 "--dt: applies to a --tower pulse, not to --pulse good.csv" -- "$EG" dri --pulse good.csv --dt 1e-3
t "lumped --pulse with --duration" 2 "--duration: applies to a --tower pulse, not to --pulse good.csv" --absent i4.csv -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --pulse good.csv --duration 1 --csv i4.csv
t "synth --bench with --tests" 2 "'--bench' cannot be used with '--tests" --absent i4 -- "$EG" synth --bench --tests 3 --out i4
t "synth --clean-seeds without --bench" 2 "required arguments were not provided.*|--bench" --absent i4 -- "$EG" synth --clean-seeds 3 --out i4
t "loop --sigma-accel on records with a pre-trigger window" 2 "--sigma-accel: applies to records without a pre-trigger window" -- "$EG" loop raw.csv --weight-lb 145 --sigma-accel 0.5
t "fit: the same file twice" 2 "\./good.csv: given twice \(also as argument 1, good.csv\)" -- "$EG" fit good.csv ./good.csv --weight-lb 145
t "loop: the same file twice" 2 "raw.csv: given twice" -- "$EG" loop raw.csv raw.csv --weight-lb 145
t "loop --effects with a repeated entry" 2 "--effects.*.stiffening. is given twice" -- "$EG" loop raw.csv --weight-lb 145 --effects stiffening,hysteresis,stiffening
t "simulate --allow-unsettled --no-settle" 2 "--allow-unsettled: applies to the 1 g settle, and this run has none" --absent i8 -- "$EG" simulate --allow-unsettled "${QUICKRUN[@]}" --out i8
t "simulate --atb DECK --allow-unsettled (the deck runs with no settle)" 2 "--allow-unsettled: applies to the 1 g settle" --absent i8 -- "$EG" simulate --atb "$ROOT/validation/atb/decks/ejection.lin" --allow-unsettled --duration 0.001 --out i8
t "fit --model linear --damping one-coefficient" 2 "--damping: applies to the bilinear model.s two phases, not to --model linear" -- "$EG" fit good.csv --weight-lb 145 --model linear --damping one-coefficient
t "loop --baseline linear --damping one-coefficient" 2 "--damping: applies to the bilinear baseline.s two phases" -- "$EG" loop good.csv --weight-lb 145 --baseline linear --damping one-coefficient
t "fit --cfc on a C.G. curve" 2 "--cfc: applies to a raw accelerometer pair, and good.csv gives a C.G. curve" -- "$EG" fit good.csv --weight-lb 145 --cfc 60

# ---------------------------------------------------------------- 5. outputs checked before the run
section "issue 23: every output path (its extension included) is checked before the run: no other output written"
t "lumped --csv x --plot p.txt: no CSV written" 2 "p.txt: plot file must end in .png or .svg" --absent i5.csv --absent p.txt -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower $TOWER --csv i5.csv --plot p.txt
t "fit --report r --plot p.txt: no report written" 2 "p.txt: plot file must end in .png or .svg" --absent i5.json -- "$EG" fit good.csv --weight-lb 145 --report i5.json --plot p.txt
t "fit --params-out under a file" 2 "afile/p.ron: afile is a file, not a folder" --absent i5.json -- "$EG" fit good.csv --weight-lb 145 --report i5.json --params-out afile/p.ron
t "reduce --plot p.txt: no CSV written" 2 "p.txt: plot file must end in .png or .svg" --absent i5.csv -- "$EG" reduce raw.csv --out i5.csv --plot p.txt
t "reduce --out a folder" 2 "somedir: is a folder" -- "$EG" reduce raw.csv --out somedir
t "seat plot --out seat.txt (before the settle)" 2 "seat.txt: plot file must end in .png or .svg" --absent seat.txt -- "$EG" seat plot aces2 --out seat.txt
t "loop --out at an existing file (before the loop)" 2 "afile: exists and is not a folder" -- "$EG" loop raw.csv --weight-lb 145 --out afile

# ---------------------------------------------------------------- 6. sweeps and merge
section "issue 23: merge checks rows against their ids and exits 1 when runs failed; a failed sweep leaves no summary.csv"
t "merge: a row whose values are another run's" 2 "sh2bad/summary.csv:[0-9]+: run r0002 has .posture. = .ejection.*gives that run .deck." --absent i6 -- "$EG" merge sh1 sh2bad --out i6
t "merge: shards with a failed run exit 1, saying how many" 1 "1 of 2 runs failed" -- "$EG" merge sh1 sh2 --out i6
[[ -f i6/summary.csv ]] && [[ "$(grep -c '^r000' i6/summary.csv)" == 2 ]]; ok $? "merge with a failed run still writes the whole summary.csv"
# a file-size limit stands in for a full disk (no root needed): summary.png cannot be written
t "sweep on a full disk (ulimit -f 100): no summary.csv" 2 "summary.png.*File too large" --absent i7/summary.csv -- bash -c 'trap "" XFSZ; ulimit -f 100; exec "$0" "$@"' "$EG" sweep --vary pulse_scale=0.9,1 "${QUICKRUN[@]}" --out i7
