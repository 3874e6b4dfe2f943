#!/usr/bin/env bash
# End to end through the command line: reduce the PUMA-560 model for
# position measurements, simulate an arm whose geometry is off nominal,
# identify its parameters, and check that the calibrated model predicts the
# simulated arm's tool position at a configuration not measured, far better
# than the nominal model does. The simulated arm's own model file is the
# independent reference.
set -euo pipefail
kinsynth=$1
robots=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

sed 's|^tool .*|tool 50mm 20mm 100mm|' "$robots/puma560.kin" > puma.kin
# The report is itself a model file: its lines of evidence are comments.
"$kinsynth" synthesize puma.kin --measure position --method rules > reduced.kin
"$kinsynth" simulate reduced.kin --per-axis 3 --noise 0.02mm --out data.csv --truth-out truth.kin
"$kinsynth" identify reduced.kin --data data.csv --out calibrated.kin | tee identify.txt
grep -q "^converged" identify.txt

# Refuses to overwrite what it wrote unless asked.
if "$kinsynth" identify reduced.kin --data data.csv --out calibrated.kin 2> err.txt; then
  echo "overwrote calibrated.kin without --force"; exit 1
fi
grep -q -- "--force" err.txt

# A fit that starts at its optimum converges and is written.
"$kinsynth" identify calibrated.kin --data data.csv --out again.kin | tee again.txt
grep -q "^converged" again.txt
test -s again.kin

# A value whose square overflows is refused, naming the measurement, and
# nothing is written.
awk -F', ' 'NR == 5 { $7 = "1e308" } { print }' OFS=', ' data.csv > overflow.csv
if "$kinsynth" identify reduced.kin --data overflow.csv --out overflow.kin 2> overflow.txt; then
  echo "identify accepted a value of 1e308"; exit 1
fi
grep -q "measurement [0-9]*: its residual at the starting parameters is not finite" overflow.txt
test ! -e overflow.kin

tool() { "$kinsynth" fk "$1" --q "0.3, -0.5, 1, 0.2, 0.4, 0.1" | sed -n 's/^tool point: x = \(.*\) m, y = \(.*\) m, z = \(.*\) m$/\1 \2 \3/p'; }
read -r tx ty tz <<< "$(tool truth.kin)"
read -r cx cy cz <<< "$(tool calibrated.kin)"
read -r nx ny nz <<< "$(tool reduced.kin)"
# 729 measurements with 0.02 mm noise: the prediction error is a few
# micrometres; the nominal model is off by millimetres.
awk -v tx="$tx" -v ty="$ty" -v tz="$tz" -v cx="$cx" -v cy="$cy" -v cz="$cz" -v nx="$nx" -v ny="$ny" -v nz="$nz" 'BEGIN {
  calibrated = sqrt((tx-cx)^2 + (ty-cy)^2 + (tz-cz)^2); nominal = sqrt((tx-nx)^2 + (ty-ny)^2 + (tz-nz)^2);
  printf "prediction error: calibrated %.3g m, nominal %.3g m\n", calibrated, nominal;
  if (calibrated > 5e-5 || nominal < 20 * calibrated) exit 1 }'
