#!/usr/bin/env bash
# Replays the bad inputs and faults of issue 10 against every command and checks each against the
# README's contract: exit 2 for anything wrong with what the user gave (inputs, flags, output paths),
# exit 1 for a run that cannot give a meaningful answer, exit 0 otherwise; the message names the
# flag, file, line or field (checked with a pattern per case) and never an internal temporary name;
# a failed run leaves no output and no temporary file behind. Every case runs under
# `ulimit -v 4000000` (4 GB of address space): a crash (abort 134, kill 137, segfault 139) fails it.
#
# Usage (from anywhere): validation/reliability/run.sh [--quick]
#   --quick skips the fault trials (disk full, kill -9); they need root for the tmpfs mount.
# Prints one line per case and a summary; writes validation/reliability/results.txt.
set -uo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
cd "$ROOT"
cargo build -q --release || exit 1
EG="$ROOT/target/release/egress"
QUICK=0
[[ "${1:-}" == "--quick" ]] && QUICK=1
W="$(mktemp -d /tmp/egress-reliability.XXXXXX)"
trap 'rm -rf "$W"' EXIT
cd "$W"
RESULTS="$HERE/results.txt"
: > "$W/results.txt"
PASS=0
FAIL=0

# ---------------------------------------------------------------- fixtures (made here, not committed)
python3 - <<'PY'
import math
# a half-sine pulse with a 0.05 s pre-trigger window (the CSV contract allows t < 0)
with open("pretrigger.csv", "w") as f:
    f.write("time[s],seat_accel[g]\n")
    for i in range(-500, 2001):
        t = i * 1e-4
        a = 10.0 * math.sin(math.pi * t / 0.1) if 0 <= t <= 0.1 else 0.0
        f.write(f"{t:.6f},{a:.6f}\n")
with open("late.csv", "w") as f:  # starts after the run ends (--duration 0.05)
    f.write("time[s],seat_accel[g]\n0.5,0\n0.6,10\n0.7,0\n")
with open("zeros.csv", "w") as f:
    f.write("time[s],seat_accel[g],cg_disp[m]\n")
    for i in range(2000):
        f.write(f"{i*1e-4:.6f},0,0\n")
with open("three.csv", "w") as f:
    f.write("time[s],seat_accel[g],cg_disp[m]\n0,0,0\n0.001,5,-0.0001\n0.002,10,-0.0004\n")
with open("tiny_dt.csv", "w") as f:
    f.write("time[s],seat_accel[g],cg_disp[m]\n")
    for i in range(1000):
        t = i * 1e-13
        f.write(f"{t:.6e},{10*math.sin(i/100):.6f},{-1e-3*math.sin(i/200):.6e}\n")
open("binary.csv", "wb").write(bytes(range(256)) * 8)
open("latin1.csv", "wb").write("time[s],seat_accel[g],cg_disp[m]\n0,0,0\n# caf\xe9\n".encode("latin-1"))
open("binary.ron", "wb").write(b"\x00\xff\xfe" * 100)
open("latin1.ron", "wb").write("( name: \"Jos\xe9\" )".encode("latin-1"))
open("bad_header.csv", "w").write("time,accel\n0,0\n")
open("nonnumeric.csv", "w").write("time[s],seat_accel[g],cg_disp[m]\n0,0,0\n0.001,abc,0\n")
open("decreasing.csv", "w").write("time[s],seat_accel[g],cg_disp[m]\n0,0,0\n0.002,1,0\n0.001,2,0\n")
open("nan.csv", "w").write("time[s],seat_accel[g],cg_disp[m]\n0,0,0\n0.001,NaN,0\n")
open("empty.csv", "w").write("")
open("bad_syntax.ron", "w").write("(name: \"x\", segments: [ (name: \"LT\" ")
open("trunc.lin", "w").write("TRUNCATED DECK\n1 2 3\n")
PY
"$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower 15.5,45.5,0.170,0.169 --csv good.csv > /dev/null
mkdir -p a b somedir foreign && cp good.csv a/t.csv && cp good.csv b/t.csv && echo keep > foreign/notes.txt
echo "not a folder" > afile
sed 's/root_position_in: (5.19, 0.0, -4.36)/root_position_in: (5.19, 0.0, -398.0)/' "$ROOT/occupants/gebod-50m.ron" > high.ron
grep -q -- "-398.0" high.ron || { echo "fixture high.ron: posture line not found" >&2; exit 1; }
sed '0,/weight_lb: 24.87/s//weight_lb: -24.87/' "$ROOT/occupants/gebod-50m.ron" > negmass.ron
printf '(name: "x", mass_kg: 60.0)\n' > lumped_incomplete.ron
sed 's/k1_lb_per_in: 1000.0/k1_lb_per_in: -1000.0/' "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" > lumped_negk.ron
grep -q -- "-1000.0" lumped_negk.ron || { echo "fixture lumped_negk.ron: k1 not found" >&2; exit 1; }
"$EG" synth --tests 1 --out rawpair > /dev/null && cp rawpair/test01.csv raw.csv && rm -rf rawpair
"$EG" simulate --no-settle --duration 0.02 --out run0 > /dev/null
head -c 2000 "$ROOT/seats/aces2.ron" > seat_trunc.ron

TOWER=15.5,45.5,0.170,0.169
QUICKRUN=(--no-settle --duration 0.02)

# ---------------------------------------------------------------- the checker
# t NAME EXPECTED_RC PATTERN [--absent PATH]... -- CMD ARGS...
t() {
    local name="$1" want="$2" pat="$3"; shift 3
    local absent=()
    while [[ "$1" == "--absent" ]]; do absent+=("$2"); shift 2; done
    [[ "$1" == "--" ]] && shift
    local out rc
    out="$( (ulimit -v 4000000; timeout 600 "$@") 2>&1 )"
    rc=$?
    local why=""
    if (( rc == 134 || rc == 137 || rc == 139 || rc == 124 )); then why="crash or hang (exit $rc)"
    elif [[ "$rc" != "$want" ]]; then why="exit $rc, want $want"
    elif ! grep -qE -- "$pat" <<< "$out"; then why="message does not match /$pat/"
    elif grep -qE -- '\.egress-[0-9]+-[0-9]+\.(tmp|run|old)' <<< "$out"; then why="message names a temporary path"
    elif grep -q "panicked" <<< "$out"; then why="panic"
    fi
    for p in "${absent[@]}"; do
        [[ -e "$p" ]] && why="${why:+$why; }$p exists after a failed run"
    done
    local left
    left="$(find "$W" -name '.*.egress-*' 2>/dev/null | head -1)"
    [[ -n "$left" ]] && why="${why:+$why; }temporary left behind: $left"
    local first
    first="$(grep -m1 -E 'egress:|error|wrote|peak|fit|DRI|settle' <<< "$out" | cut -c1-150)"
    if [[ -z "$why" ]]; then
        PASS=$((PASS + 1)); printf 'PASS  %-58s exit %s  %s\n' "$name" "$rc" "$first" | tee -a "$W/results.txt"
    else
        FAIL=$((FAIL + 1)); printf 'FAIL  %-58s %s  | %s\n' "$name" "$why" "$first" | tee -a "$W/results.txt"
    fi
}
section() { printf '\n## %s\n' "$1" | tee -a "$W/results.txt"; }

# ---------------------------------------------------------------- 1. sizes computed from user input
section "allocations bounded before they are made (exit 2, the size asked for and the limit)"
t "simulate --set duration_s=1e6" 2 "at most 100000" --absent o1 -- "$EG" simulate --set duration_s=1e6 --out o1
t "simulate --duration 1e6" 2 "at most 100000" --absent o1 -- "$EG" simulate --duration 1e6 --out o1
t "simulate --set dt_s=1e-12" 2 "duration_s.*at most" --absent o1 -- "$EG" simulate --set dt_s=1e-12 --out o1
t "simulate --set settle_max_s=1e9" 2 "settle_max_s.*at most" --absent o1 -- "$EG" simulate --set settle_max_s=1e9 --out o1
t "synth --rate-hz 1e9 --tests 1" 2 "rate-hz.*<= 1000000" --absent o1 -- "$EG" synth --rate-hz 1e9 --tests 1 --out o1
t "synth --tests 100000000" 2 "tests.*1 to 1000" --absent o1 -- "$EG" synth --tests 100000000 --out o1
t "synth 1000 tests x 10 s x 1 MHz" 2 "tests.*at most 10000000" --absent o1 -- "$EG" synth --tests 1000 --t-end-s 10 --rate-hz 1e6 --out o1
t "dri --tower ... --duration 1e4" 2 "duration.*at most" -- "$EG" dri --tower $TOWER --duration 1e4
t "dri --tower ... --dt 1e-12" 2 "duration.*at most" -- "$EG" dri --tower $TOWER --dt 1e-12
t "lumped --tower ... --duration 1e5" 2 "duration.*at most" --absent x.csv -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower $TOWER --duration 1e5 --csv x.csv
t "lumped --tower ... --dt 1e-15" 2 "duration.*at most" --absent x.csv -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower $TOWER --dt 1e-15 --csv x.csv

# ---------------------------------------------------------------- 2. no silent nonsense
section "no exit 0 on bad input or with nonsense output"
t "simulate: occupant 10 m above the pan in its own posture (settle never rests)" 1 "settle did not reach rest" --absent o2 -- "$EG" simulate --occupant high.ron --posture deck --out o2
t "simulate: the same occupant seated by the ejection posture comes to rest" 0 "at rest after" -- "$EG" simulate --occupant high.ron --duration 0.002 --out o2s
t "simulate --pulse that starts after the run ends" 2 "late.csv.*after the run ends" --absent o2 -- "$EG" simulate --pulse late.csv --no-settle --duration 0.05 --out o2
t "synth --scale NaN" 2 "scale" --absent o2 -- "$EG" synth --scale NaN --tests 1 --out o2
t "synth --scale -1" 2 "scale" --absent o2 -- "$EG" synth --scale=-1 --tests 1 --out o2
t "synth --sigma-g NaN" 2 "sigma-g" --absent o2 -- "$EG" synth --sigma-g NaN --tests 1 --out o2
t "synth --sigma-g -0.1" 2 "sigma-g" --absent o2 -- "$EG" synth --sigma-g=-0.1 --tests 1 --out o2
t "synth --weight-lb inf" 2 "weight-lb" --absent o2 -- "$EG" synth --weight-lb inf --tests 1 --out o2
t "synth --rate-hz 0" 2 "rate-hz" --absent o2 -- "$EG" synth --rate-hz 0 --tests 1 --out o2
t "synth --tests 0" 2 "tests" --absent o2 -- "$EG" synth --tests 0 --out o2
t "loop --sigma-accel 0" 2 "sigma-accel" -- "$EG" loop good.csv --weight-lb 145 --sigma-accel 0
t "loop --sigma-accel=-1" 2 "sigma-accel" -- "$EG" loop good.csv --weight-lb 145 --sigma-accel=-1
t "loop --sigma-accel NaN" 2 "sigma-accel" -- "$EG" loop good.csv --weight-lb 145 --sigma-accel NaN
t "fit on all-zero data" 1 "not identifiable.*zero" -- "$EG" fit zeros.csv --weight-lb 145
t "fit on a 3-sample file" 1 "not identifiable.*3 samples" -- "$EG" fit three.csv --weight-lb 145
t "fit on a 1e-13 s sampled file" 1 "not identifiable" -- "$EG" fit tiny_dt.csv --weight-lb 145
t "fit bilinear on a 3-sample file" 1 "not identifiable" -- "$EG" fit three.csv --model bilinear --weight-lb 145
t "fit: unidentifiable fit writes no parameter file" 1 "not identifiable" --absent p.ron -- "$EG" fit zeros.csv --weight-lb 145 --params-out p.ron
t "fit --curves with two inputs of one name" 2 "--curves.*a/t.csv and b/t.csv" --absent curves -- "$EG" fit a/t.csv b/t.csv --weight-lb 145 --curves curves

# ---------------------------------------------------------------- 3. inputs that are not text files
section "a folder or a non-UTF-8 file as input: exit 2 naming the path"
t "fit DIR" 2 "somedir: is a folder" -- "$EG" fit somedir --weight-lb 145
t "fit binary.csv" 2 "binary.csv:[0-9]+: not UTF-8" -- "$EG" fit binary.csv --weight-lb 145
t "fit latin1.csv" 2 "latin1.csv:3: not UTF-8" -- "$EG" fit latin1.csv --weight-lb 145
t "simulate --occupant DIR" 2 "somedir: is a folder" --absent o3 -- "$EG" simulate --occupant somedir --out o3
t "simulate --occupant binary.ron" 2 "binary.ron:1: not UTF-8" --absent o3 -- "$EG" simulate --occupant binary.ron --out o3
t "simulate --occupant latin1.ron" 2 "latin1.ron:1: not UTF-8" --absent o3 -- "$EG" simulate --occupant latin1.ron --out o3
t "simulate --seat DIR" 2 "somedir: is a folder" --absent o3 -- "$EG" simulate --seat somedir --out o3
t "simulate --seat binary.ron" 2 "binary.ron:1: not UTF-8" --absent o3 -- "$EG" simulate --seat binary.ron --out o3
t "simulate --scenario DIR" 2 "somedir: is a folder" --absent o3 -- "$EG" simulate --scenario somedir --out o3
t "simulate --pulse binary.csv" 2 "binary.csv:[0-9]+: not UTF-8" --absent o3 -- "$EG" simulate --pulse binary.csv --out o3
t "lumped DIR" 2 "somedir: is a folder" -- "$EG" lumped somedir --tower $TOWER
t "lumped binary.ron" 2 "binary.ron:1: not UTF-8" -- "$EG" lumped binary.ron --tower $TOWER
t "dri --pulse DIR" 2 "somedir: is a folder" -- "$EG" dri --pulse somedir
t "dri --pulse latin1.csv" 2 "latin1.csv:3: not UTF-8" -- "$EG" dri --pulse latin1.csv
t "reduce DIR" 2 "somedir: is a folder" --absent r.csv -- "$EG" reduce somedir --out r.csv
t "loop DIR" 2 "somedir: is a folder" -- "$EG" loop somedir --weight-lb 145
t "atb import DIR" 2 "somedir: is a folder" --absent o3 -- "$EG" atb import somedir --out o3
t "atb import binary deck" 2 "binary.csv:[0-9]+: not UTF-8" --absent o3 -- "$EG" atb import binary.csv --out o3
t "missing input file" 2 "nosuch.csv: No such file" -- "$EG" fit nosuch.csv --weight-lb 145

# ---------------------------------------------------------------- 4. output paths
section "an output path that cannot be written: exit 2 naming the user's path, never a temporary one"
t "fit --report /proc/r.json" 2 "/proc/r.json" -- "$EG" fit good.csv --weight-lb 145 --report /proc/r.json
t "fit --report DIR" 2 "somedir: is a folder" -- "$EG" fit good.csv --weight-lb 145 --report somedir
t "fit --plot /proc/p.png" 2 "/proc/p.png" -- "$EG" fit good.csv --weight-lb 145 --plot /proc/p.png
t "fit --plot p.txt (not png/svg)" 2 "p.txt: plot file must end in .png or .svg" --absent p.txt -- "$EG" fit good.csv --weight-lb 145 --plot p.txt
t "fit --params-out /proc/p.ron" 2 "/proc/p.ron" -- "$EG" fit good.csv --weight-lb 145 --params-out /proc/p.ron
t "fit --curves at an existing file" 2 "afile: exists and is not a folder" -- "$EG" fit good.csv --weight-lb 145 --curves afile
t "simulate --out at an existing file" 2 "afile: exists and is not a folder" -- "$EG" simulate "${QUICKRUN[@]}" --out afile
t "simulate --out /proc/x" 2 "/proc/x" -- "$EG" simulate "${QUICKRUN[@]}" --out /proc/x
t "simulate --out a foreign non-empty folder" 2 "foreign: is a folder egress did not write" -- "$EG" simulate "${QUICKRUN[@]}" --out foreign
t "reduce --out at an existing folder" 2 "somedir: is a folder" -- "$EG" reduce raw.csv --out somedir
t "lumped --csv /proc/x.csv" 2 "/proc/x.csv" -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower $TOWER --csv /proc/x.csv
t "paper --out /proc/p" 2 "/proc/p" -- "$EG" paper --no-curves --out /proc/p
t "synth --out at an existing file" 2 "afile" -- "$EG" synth --tests 1 --out afile
t "tower-loop --out at an existing file" 2 "afile" -- "$EG" tower-loop --out afile
t "atb compare --out /proc/c" 2 "/proc/c" -- "$EG" atb compare run0 "$ROOT/validation/atb/reference/base.csv" --out /proc/c

# ok NAME: count a check done by hand (the previous command's status)
ok() {
    if [[ "$1" == "0" ]]; then PASS=$((PASS + 1)); printf 'PASS  %s\n' "$2" | tee -a "$W/results.txt"
    else FAIL=$((FAIL + 1)); printf 'FAIL  %s\n' "$2" | tee -a "$W/results.txt"; fi
}
section "an output that is not a regular file is written through or into, never replaced (issue 23)"
LUMPED=("$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --tower $TOWER)
printf 'old' > real.csv && ln -sf real.csv link.csv
t "lumped --csv through a symlink" 0 "" -- "${LUMPED[@]}" --csv link.csv
[[ -L link.csv ]] && grep -q 'time\[s\]' real.csv; ok $? "the symlink stays a link and its target holds the CSV"
t "lumped --csv /dev/stdout" 0 'time\[s\]' -- "${LUMPED[@]}" --csv /dev/stdout
"${LUMPED[@]}" --csv /dev/stdout > redirected.csv 2>/dev/null; grep -q 'time\[s\]' redirected.csv; ok $? "--csv /dev/stdout redirected into a file writes the CSV into it"
t "lumped --csv /dev/full" 2 "/dev/full" -- "${LUMPED[@]}" --csv /dev/full
[[ -c /dev/full ]]; ok $? "/dev/full is still a device"
rm -f fifo && mkfifo fifo && { timeout 60 cat fifo > fromfifo & }
t "lumped --csv into a FIFO" 0 "" -- "${LUMPED[@]}" --csv fifo
wait; [[ -p fifo ]] && grep -q 'time\[s\]' fromfifo; ok $? "the FIFO is still a FIFO and its reader got the CSV"

# ---------------------------------------------------------------- 5. messages
section "every message names the flag, file, line or field, and the cause"
t "reduce raw.csv with --out missing" 2 "required arguments.*--out.*Usage|Usage: egress reduce" -- "$EG" reduce raw.csv
t "--set dt_s=1e-3 (largest dt the contacts allow)" 2 "dt_s.*CFC 1000" --absent o5 -- "$EG" simulate --set dt_s=1e-3 --out o5
t "--set belt_slack_m=-10" 2 "belt_slack_m.*belt .*long|belt_slack_m.*minus the length of belt" --absent o5 -- "$EG" simulate --set belt_slack_m=-10 --out o5
t "--set nosuchkey=1" 2 "--set.*unknown key .nosuchkey." -- "$EG" simulate --set nosuchkey=1 --out o5
t "--set dt_s=abc" 2 "--set.*dt_s" -- "$EG" simulate --set dt_s=abc --out o5
t "--set without =" 2 "--set.*KEY=VALUE|--set.*=" -- "$EG" simulate --set dt_s --out o5
t "--dt abc" 2 "'--dt <DT>'" -- "$EG" simulate --dt abc --out o5
t "--tower with 2 numbers" 2 "--tower.*4" -- "$EG" simulate --tower 1,2 --out o5
t "fit --weight-lb -5" 2 "weight-lb" -- "$EG" fit good.csv --weight-lb=-5
t "fit with no file" 2 "Usage: egress fit" -- "$EG" fit --weight-lb 145
t "unknown subcommand" 2 "unrecognized subcommand|Usage" -- "$EG" nosuchcommand
t "unknown flag" 2 "--nosuchflag" -- "$EG" simulate --nosuchflag
t "--occupant nosuch" 2 "--occupant.*nosuch.*built-in" -- "$EG" simulate --occupant nosuch --out o5
t "--seat nosuch" 2 "--seat.*nosuch.*built-in" -- "$EG" simulate --seat nosuch --out o5
t "--method foo" 2 "--method" -- "$EG" simulate --method foo --out o5
t "CSV with a header without units" 2 "bad_header.csv:1" -- "$EG" fit bad_header.csv --weight-lb 145
t "CSV with a non-numeric value" 2 "nonnumeric.csv:3" -- "$EG" fit nonnumeric.csv --weight-lb 145
t "CSV with decreasing time" 2 "decreasing.csv:4" -- "$EG" fit decreasing.csv --weight-lb 145
t "CSV with NaN" 2 "nan.csv:3" -- "$EG" fit nan.csv --weight-lb 145
t "empty CSV" 2 "empty.csv" -- "$EG" fit empty.csv --weight-lb 145
t "occupant RON syntax error" 2 "bad_syntax.ron:1:[0-9]+" -- "$EG" simulate --occupant bad_syntax.ron --out o5
t "occupant with a negative weight" 2 "negmass.ron.*segments\[0\]" -- "$EG" simulate --occupant negmass.ron --out o5
t "seat file cut short" 2 "seat_trunc.ron:[0-9]+:[0-9]+" -- "$EG" simulate --seat seat_trunc.ron --out o5
t "lumped file missing fields" 2 "lumped_incomplete.ron" -- "$EG" lumped lumped_incomplete.ron --tower $TOWER
t "lumped file with a negative stiffness" 2 "lumped_negk.ron.*k1" -- "$EG" lumped lumped_negk.ron --tower $TOWER
t "truncated ATB deck" 2 "trunc.lin" --absent o5 -- "$EG" atb import trunc.lin --out o5
t "--tower with a negative peak" 2 "tower" -- "$EG" dri --tower=-15.5,45.5,0.170,0.169

# ---------------------------------------------------------------- 6. valid input is accepted
section "valid input runs (exit 0) and its outputs are whole"
t "simulate --pulse with a pre-trigger window" 0 "wrote" -- "$EG" simulate --pulse pretrigger.csv --no-settle --duration 0.05 --out o6
t "dri --pulse with a pre-trigger window" 0 "DRI" -- "$EG" dri --pulse pretrigger.csv
t "lumped --pulse with a pre-trigger window" 0 "peak" -- "$EG" lumped "$ROOT/validation/paper/table2/tower-145lb-bilinear.ron" --pulse pretrigger.csv
t "fit a good curve" 0 "k" -- "$EG" fit good.csv --weight-lb 145 --report fit.json --curves c6 --plot fit.png
t "simulate, short" 0 "wrote" -- "$EG" simulate "${QUICKRUN[@]}" --out o7
t "simulate again into the same folder" 0 "wrote" -- "$EG" simulate "${QUICKRUN[@]}" --set dt_s=5e-5 --out o7
t "simulate into an empty existing folder" 0 "wrote" -- "$EG" simulate "${QUICKRUN[@]}" --out somedir
t "simulate --set dt_s=2e-4" 0 "wrote" -- "$EG" simulate "${QUICKRUN[@]}" --set dt_s=2e-4 --out o8
t "reduce a raw pair" 0 "wrote|cg" -- "$EG" reduce raw.csv --out r6.csv
t "atb import the ACES II deck" 0 "wrote" -- "$EG" atb import "$ROOT/validation/atb/decks/ejection.lin" --out deck6
t "--help" 0 "Usage" -- "$EG" --help
t "--version" 0 "egress" -- "$EG" --version
t "synth a campaign" 0 "wrote" -- "$EG" synth --tests 2 --out syn6
t "loop on that campaign" 0 "." -- "$EG" loop syn6/test01.csv syn6/test02.csv --weight-lb 145

# the two simulate runs into o7: the second replaced the first whole (its summary says dt 5e-5)
if grep -q '"dt_s": 0.00005' o7/summary.json && [[ -f o7/history.csv && -f o7/cg.png ]]; then
    PASS=$((PASS + 1)); echo "PASS  o7 holds the second run, whole" | tee -a "$W/results.txt"
else
    FAIL=$((FAIL + 1)); echo "FAIL  o7 does not hold the second run whole" | tee -a "$W/results.txt"
fi

# ---------------------------------------------------------------- 6b. case files of later rounds
# Each `cases_*.sh` beside this script adds sections with the same `t` checker (issue 23 onwards).
for cases in "$HERE"/cases_*.sh; do
    [[ -f "$cases" ]] && source "$cases"
done

# ---------------------------------------------------------------- 7. faults: disk full, kill -9
if (( QUICK == 0 )); then
    section "faults: a full disk and kill -9 leave no partial files and no mixed folders"
    bash "$HERE/faults.sh" "$EG" "$W/faults" | tee "$W/faults.txt" | tee -a "$W/results.txt"
    PASS=$((PASS + $(grep -c '^PASS' "$W/faults.txt")))
    FAIL=$((FAIL + $(grep -c '^FAIL' "$W/faults.txt")))
fi

printf '\n%d cases: %d pass, %d fail\n' $((PASS + FAIL)) "$PASS" "$FAIL" | tee -a "$W/results.txt"
cp "$W/results.txt" "$RESULTS"
(( FAIL == 0 ))
