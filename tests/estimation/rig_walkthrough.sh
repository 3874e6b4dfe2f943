#!/usr/bin/env bash
# docs/rig-walkthrough.md as a test: a UR10-type arm measured by a tracker
# at an unknown place (145 deg about z, some 2 m away), from the command
# line alone, data in mm/deg with point ids. Checks: identify converges and
# writes the robot and the placement; the placement is near the simulated
# one (the independent reference: the --placement given to simulate); on
# fresh poses the calibrated model is far better than the nominal one.
set -euo pipefail
kinsynth=$1
example=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
place=1.4m,-1.2m,0.9m,10deg,-5deg,145deg

"$kinsynth" synthesize "$example" --measure relative-position > reduced.kin
"$kinsynth" plan reduced.kin --as-written --measure relative-position --poses 60 --out plan.csv > /dev/null
"$kinsynth" simulate reduced.kin --plan plan.csv --measure relative-position --placement "$place" --noise 0.025mm \
  --units 'mm deg' --point-ids --out data.csv --truth-out truth.kin
grep -q '^# units: mm deg$' data.csv

# The id column must be declared.
if "$kinsynth" identify reduced.kin --data data.csv --measure relative-position 2> err.txt; then
  echo "read an undeclared point column"; exit 1
fi
grep -q "data.csv:3:1: error: unknown column 'point'" err.txt

"$kinsynth" identify reduced.kin --data data.csv --columns point=ignore --measure relative-position \
  --out calibrated.kin --placement-out placement.txt | tee identify.txt
grep -q "^converged" identify.txt
# The placement within 1 mm and 0.05 deg of the simulated one (sigma is
# some 4 um and 3e-4 deg here, so this bound is loose against the noise but
# tight against a wrong, equivalent solution).
awk -F', *' '{
  gsub(/mm|deg/, "");
  want[1]=1400; want[2]=-1200; want[3]=900; want[4]=10; want[5]=-5; want[6]=145;
  for (k = 1; k <= 6; ++k) {
    d = $k - want[k]; if (d < 0) d = -d;
    if ((k <= 3 && d > 1) || (k > 3 && d > 0.05)) { print "placement value " k " is " $k; exit 1 }
  }
}' placement.txt

"$kinsynth" simulate truth.kin --configurations 40 --seed 2 --length-error 0 --angle-error 0 \
  --measure relative-position --placement "$place" --noise 0.025mm --units 'mm deg' --out check.csv
"$kinsynth" validate calibrated.kin --nominal reduced.kin --data check.csv --measure relative-position | tee validate.txt
# RMS position error (mm): nominal about a millimetre or more, calibrated
# at the noise (0.025 mm per coordinate: 0.043 mm per point).
awk '$1 == "nominal" && !($3 > 0.5) { print "nominal RMS " $3; exit 1 }
     $1 == "calibrated" && !($3 < 0.08) { print "calibrated RMS " $3; exit 1 }' validate.txt
grep -q "^calibrated" validate.txt
