#!/usr/bin/env bash
# Issue 4, item 5 (multibody part): the residual loop on the multibody GEBOD 50th male's C.G. curves in
# the tower seat on three Table 1 pulses (5842, 5843, 5850): what does the lumped bilinear model lack
# that the multibody model has? Regenerates validation/loop/multibody/results/{loop.json,residuals.png,stdout.txt}.
# The multibody curves are noise-free; --sigma-accel 0.49 m/s^2 (0.05 g, the synthetic bench's
# accelerometer noise) sets the scale of the GLS noise model.
set -euo pipefail
cd "$(dirname "$0")/../../.."
cargo build --release -q --bin egress
OUT=validation/loop/multibody/results
TMP="$(mktemp -d)"; trap 'rm -rf "$TMP"' EXIT
for row in "5842:13.2,36.34,0.149,0.182" "5843:15.5,45.5,0.170,0.169" "5850:19.4,37.72,0.154,0.172"; do
    n=${row%%:*}; p=${row#*:}
    # the tower seat does not bring the occupant to rest within the default settle: go on anyway
    ./target/release/egress simulate --occupant gebod-50m --seat tower --tower "$p" --duration 0.3 --allow-unsettled --posture deck --set contact_point=deepest --set plane_edges=point --set belt_lift_off=false --out "$TMP/$n" > /dev/null
    cp "$TMP/$n/cg.csv" "$TMP/gebod-$n.csv"
done
./target/release/egress loop "$TMP"/gebod-*.csv --weight-lb 173.55 --sigma-accel 0.49 --out "$OUT" > "$TMP/stdout.txt"
# the run folder is replaced whole by the loop; its printed report goes in after
cp "$TMP/stdout.txt" "$OUT/stdout.txt"
cat "$OUT/stdout.txt"
