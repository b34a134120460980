# Issue 23, "the first hour": the shipped examples, the README's commands, progress off a terminal,
# the documented time-step limit and posture example, the pictures, and which built-in occupant
# settles in which built-in seat. Sourced by run.sh (its `t` checker, `section`, `$EG`, `$ROOT`; the
# working folder is run.sh's temporary one, so these runs also show that nothing needs the repository
# root as the current folder).

# helpers (`t` runs a command under `timeout`, so they are files, not shell functions)
cat > png_size.py <<'PY'
import struct, sys
print(*struct.unpack(">II", open(sys.argv[1], "rb").read(24)[16:24]))
PY
cat > head_angle.py <<'PY'
# the change of the neck-to-head line's angle from the seat vertical at t = 0 (after the settle)
# between two runs' atb_channels.csv; `held` wants more than 3 deg, `undone` less than 0.5 deg
import csv, math, sys
def angle(run):
    r = next(csv.DictReader(open(run + "/atb_channels.csv")))
    g = lambda s, a: float(r[f"segment_cg:{s}:{a}[m]"])
    return math.degrees(math.atan2(g("H", "x") - g("N", "x"), g("N", "z") - g("H", "z")))
d = angle(sys.argv[1]) - angle(sys.argv[2])
ok = d > 3 if sys.argv[3] == "held" else abs(d) < 0.5
print(f"{d:.2f} deg: {sys.argv[3] if ok else 'not ' + sys.argv[3]}")
sys.exit(0 if ok else 1)
PY

section "first hour: examples/ holds a scenario, a plan and a pulse, and they run from any folder"
t "simulate --scenario examples/scenario.ron (from another folder)" 0 "wrote fh1" -- "$EG" simulate --scenario "$ROOT/examples/scenario.ron" --out fh1
t "simulate --seat tower --pulse examples/pulse.csv" 0 "wrote fh2" -- "$EG" simulate --seat tower --pulse "$ROOT/examples/pulse.csv" --duration 0.1 --out fh2
t "sweep --plan examples/plan.ron (12 runs, short)" 0 "12 runs.*2 settles" -- "$EG" sweep --plan "$ROOT/examples/plan.ron" --duration 0.05 --out fh3
t "dri --pulse examples/pulse.csv" 0 "DRI" -- "$EG" dri --pulse "$ROOT/examples/pulse.csv"
t "the cargo example programs are still examples (Cargo.toml, no [[example]] shadowed)" 0 "export_assembly.rs.*population_validation.rs" -- bash -c "ls '$ROOT/examples' | tr '\n' ' '"

section "first hour: every README sh command is runnable (tests/readme_commands.rs runs them all)"
# each `cargo run --release -- SUB ...` line of the README names a subcommand the binary has
t "every README subcommand exists (--help exits 0)" 0 "checked [1-9][0-9]* subcommands" -- bash -c '
    n=0
    for sub in $(grep -oE "cargo run --release -- [a-z-]+( (import|compare|check|plot))?" "'"$ROOT"'/README.md" | sed "s/cargo run --release -- //" | sort -u | tr " " "+"); do
        "'"$EG"'" ${sub//+/ } --help > /dev/null || { echo "no subcommand: ${sub//+/ }"; exit 1; }
        n=$((n + 1))
    done
    echo "checked $n subcommands"'
t "README names no file that is not shipped (examples/*)" 0 "all shipped" -- bash -c '
    for f in $(grep -oE "examples/[a-z_]+\.(ron|csv|slurm)" "'"$ROOT"'/README.md" | sort -u); do
        [[ -f "'"$ROOT"'/$f" ]] || { echo "missing $f"; exit 1; }
    done
    echo "all shipped"'

section "first hour: progress is plain lines on stderr off a terminal, and only on stderr"
t "sweep: progress lines on a non-terminal stderr" 0 "egress sweep: 6/6 \(100 %\)" -- "$EG" sweep --vary pulse_scale=0.9,1.0 --vary cushion_scale=1,2 --duration 0.05 --out fh4
t "sweep: stdout carries no progress line" 0 "^stdout clean$" -- bash -c "'$EG' sweep --vary pulse_scale=0.9,1.1 --duration 0.05 --out fh5 2>/dev/null | grep -q 'egress sweep:' && echo 'progress on stdout' || echo 'stdout clean'"
"$EG" synth --tests 2 --effect stiffening --out fh6 > /dev/null
t "loop: progress lines on a non-terminal stderr" 0 "egress loop: done: [0-9]+/[0-9]+ in" -- "$EG" loop fh6/test01.csv fh6/test02.csv --weight-lb 145
t "tower-loop: progress lines on a non-terminal stderr" 0 "egress tower-loop: done: [0-9]+/[0-9]+ in" -- "$EG" tower-loop --out fh7
if (( QUICK == 0 )); then
    t "validate-multibody: progress lines on a non-terminal stderr" 0 "egress validate-multibody: done: 18/18 in" -- "$EG" validate-multibody --out fh8
fi

section "first hour: the documented time-step limit is the one checked (dt_s < 2.407e-4 s, CFC 1000)"
t "--set dt_s=2.4e-4 (just below the limit) runs" 0 "wrote fh9" -- "$EG" simulate "${QUICKRUN[@]}" --set dt_s=2.4e-4 --out fh9
t "--set dt_s=2.41e-4 (just above) exits 2 naming dt_s and the limit" 2 "dt_s.*CFC 1000.*2.407e-4" --absent fh10 -- "$EG" simulate "${QUICKRUN[@]}" --set dt_s=2.41e-4 --out fh10
t "--set dt_s=5e-4 exits 2 with the same reason" 2 "dt_s.*CFC 1000" --absent fh10 -- "$EG" simulate "${QUICKRUN[@]}" --set dt_s=5e-4 --out fh10
t "simulate --help documents the same limit" 0 "dt_s.*< 2.407e-4 s.*CFC 1000" -- "$EG" simulate --help

section "first hour: the documented posture examples do what they say"
t "simulate --set posture.head_gap_in=2 (the head 2 in forward of the pad)" 0 "wrote fh11" -- "$EG" simulate --set posture.head_gap_in=2 --duration 0.002 --out fh11
t "the settle holds it: head-pad gap at t = 0 within 10 mm of 50.8 mm (measured 42.5: the body sinks into the cushion)" 0 "held" -- python3 -c "import json,sys; g=json.load(open('fh11/summary.json'))['start']['head_pad_gap_m']; print(f'{g*1e3:.1f} mm:', 'held' if abs(g-0.0508)<0.01 else 'moved'); sys.exit(0 if abs(g-0.0508)<0.01 else 1)"
t "simulate --posture deck --set pitch.H_deg=10" 0 "wrote fh13" -- "$EG" simulate --posture deck --set pitch.H_deg=10 --duration 0.002 --out fh13
t "simulate --posture deck (reference)" 0 "wrote fh14" -- "$EG" simulate --posture deck --duration 0.002 --out fh14
t "in the deck posture the free settle undoes the pitch (less than 0.5 deg left)" 0 "deg: undone" -- python3 head_angle.py fh14 fh13 undone

section "first hour: the pictures (looked at by eye; here their layout)"
t "cg.png: three panels, one unit each" 0 "^1000 1020$" -- python3 png_size.py fh1/cg.png
t "loads.png: five panels (forces and moments apart)" 0 "^1000 1600$" -- python3 png_size.py fh1/loads.png
t "summary.png: a row of 4 responses per factor (2), a row of fits if any" 0 "^1800 (640|960)$" -- python3 png_size.py fh4/summary.png
t "summary.png of the plan: 3 factor rows, a row of fits if any" 0 "^1800 (960|1280)$" -- python3 png_size.py fh3/summary.png
"$EG" simulate --occupant atb-95m --seat aces2 --posture deck --no-settle --duration 0.1 --out fh15 > /dev/null 2>&1
t "atb compare of a run with ATB's reference" 0 "wrote fhc" -- "$EG" atb compare fh15 "$ROOT/validation/atb/reference/base.csv" --out fhc
t "atb compare: compare.png is a grid of three columns" 0 "^1800 [0-9]+$" -- python3 png_size.py fhc/compare.png
t "fit --plot (SVG, to read its labels)" 0 "." -- "$EG" fit fh6/test01.csv --model bilinear --weight-lb 145 --plot fh16.svg
t "fit plot: one unit (mm) on both panels, no inches" 0 "^2 0$" -- bash -c "echo \$(grep -c 'displacement \[mm\]\|residual \[mm\]' fh16.svg) \$(grep -c '\[in\]' fh16.svg)"

section "first hour: every built-in occupant settles in every built-in seat in the ejection posture (README)"
for pair in gebod-50m:aces2 gebod-50m:tower atb-95m:aces2 atb-95m:tower male-50:aces2 male-50:tower female-5:aces2 female-5:tower male-95:aces2 male-95:tower hybrid3-50m:aces2 hybrid3-50m:tower; do
    t "settles: ${pair%%:*} in ${pair##*:}" 0 "at rest after" -- "$EG" simulate --occupant "${pair%%:*}" --seat "${pair##*:}" --duration 0.002 --out "fhs-${pair/:/-}"
done
for pair in hybrid3-50m:aces2 hybrid3-50m:tower; do
    t "does not settle in its file's own posture (exit 1, named): ${pair%%:*} in ${pair##*:}" 1 "settle did not reach rest.*body" --absent "fhs-deck-${pair/:/-}" -- "$EG" simulate --posture deck --occupant "${pair%%:*}" --seat "${pair##*:}" --duration 0.002 --out "fhs-deck-${pair/:/-}"
done
