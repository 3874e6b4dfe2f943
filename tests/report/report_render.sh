#!/usr/bin/env bash
# Renders kinsynth's HTML reports in headless Chromium: every image the page
# references exists, the JSON twin parses, and the screenshot is not blank
# (far larger than the screenshot of an empty page of the same size, whose
# PNG of one colour compresses to almost nothing).
# Usage: report_render.sh KINSYNTH [SCREENSHOT_COPY]
set -euo pipefail
kinsynth=$1
copy=${2:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$kinsynth" plan scara --poses 20 --candidates 400 --per-axis 2 --report plan_report > plan.txt
"$kinsynth" plan scara --per-axis 4 --report axis_plan_report > axis_plan.txt
"$kinsynth" study fig2 --runs 5 --report study_report > study.txt
"$kinsynth" study fig1 --runs 5 --range -60deg,60deg --report fig1_report > fig1.txt
# fig1 states the joint range it assumed, here the one given.
grep -q "within \[-60, 60\] deg (--range)" fig1.txt
grep -q "within \[-60, 60\] deg (--range)" fig1_report/index.html
"$kinsynth" synthesize scara --measure position > reduced.kin
"$kinsynth" simulate reduced.kin --configurations 60 --out data.csv > /dev/null
"$kinsynth" identify reduced.kin --data data.csv --out calibrated.kin --report identify_report > identify.txt
# Estimates of angles in deg as the text gives them, their changes in mrad
# as the figure plots them; lengths in mm throughout.
grep -q "<td>[^<]* deg</td><td>[^<]* deg</td><td>[^<]* mrad</td><td>[^<]* mrad</td>" identify_report/index.html
grep -q "<td>[^<]* mm</td><td>[^<]* mm</td><td>[^<]* mm</td><td>[^<]* mm</td>" identify_report/index.html
"$kinsynth" simulate reduced.kin --configurations 30 --seed 2 --out check.csv > /dev/null
# Pose data with an orientation sigma far above the simulated noise (0.05 deg
# against 0.003 deg): the report states the fit's warning about the weights,
# before the estimates, and names the rig.
"$kinsynth" synthesize scara --measure pose > reduced_pose.kin
"$kinsynth" simulate reduced_pose.kin --measure pose --configurations 80 --out pose.csv > /dev/null
"$kinsynth" identify reduced_pose.kin --data pose.csv --position-sigma 0.05mm --orientation-sigma 0.05deg \
  --report pose_identify_report > pose_identify.txt
grep -q "after weighting" pose_identify.txt
grep -q "<h2>Warnings</h2>" pose_identify_report/index.html
grep -q "after weighting" pose_identify_report/index.html
grep -q "80 pose measurements" pose_identify_report/index.html
# Held out, pose 20 (the 4th of every fifth) turned by 0.01 rad: the report
# plots the orientation residuals as well as the positions, and its
# validation section names pose 20 as a likely bad measurement.
awk -F', ' 'BEGIN { OFS = ", " } /^[-0-9]/ { if (++n == 20) $NF = $NF + 0.01 } { print }' pose.csv > pose_bad.csv
"$kinsynth" identify reduced_pose.kin --data pose_bad.csv --position-sigma 0.05mm --orientation-sigma 0.003deg \
  --holdout 0.2 --report pose_holdout_report > pose_holdout.txt
grep -q '<img src="orientation_residuals.svg"' pose_holdout_report/index.html
grep -q "<h2>Validation: held out (16 poses)</h2>" pose_holdout_report/index.html
grep -q "Validation poses beyond 3 sigma of the fit ([^)]*), likely bad measurements: pose 20 ([0-9.e-]* mm, 0.5[0-9]* deg); the other 15" \
  pose_holdout_report/index.html
grep -q "likely bad measurements: pose 20 " pose_holdout.txt
"$kinsynth" validate calibrated.kin --nominal reduced.kin --data check.csv --report validate_report > validate.txt
"$kinsynth" analyze planar2r --report analyze_report > analyze.txt
# The analyze report's JSON twin is the analysis JSON: the same rank as the text.
grep -q "^rank: 14 of 20 parameters identifiable" analyze.txt
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["rank"] == 14 and len(d["singular_values"]) > 14, d' \
  analyze_report/report.json
reports="plan_report axis_plan_report study_report fig1_report identify_report pose_identify_report validate_report
  analyze_report pose_holdout_report"
for dir in $reports; do
  test -s "$dir/index.html"
  python3 -m json.tool "$dir/report.json" > /dev/null
  # Every <img src=...> names a file of the report.
  refs=$(grep -o '<img src="[^"]*"' "$dir/index.html" | sed 's/<img src="//; s/"$//')
  test -n "$refs"
  for f in $refs; do
    test -s "$dir/$f" || { echo "$dir/index.html references $f, which does not exist"; exit 1; }
    grep -q "<svg" "$dir/$f" || { echo "$dir/$f is not an SVG"; exit 1; }
  done
done

shot() {  # URL PNG
  timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$work/profile" \
    --window-size=1000,1400 --screenshot="$2" "$1" > /dev/null 2>&1 || true
  test -s "$2" || { echo "chromium wrote no screenshot of $1"; exit 1; }
  head -c 8 "$2" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" || { echo "$2 is not a PNG"; exit 1; }
}
printf '<!DOCTYPE html><html><body></body></html>\n' > blank.html
shot "file://$work/blank.html" blank.png
for dir in $reports; do shot "file://$work/$dir/index.html" "$dir.png"; done
blank=$(stat -c %s blank.png)
for dir in $reports; do
  png=$dir.png
  size=$(stat -c %s "$png")
  echo "$png: $size bytes (blank page: $blank bytes)"
  if [ "$size" -lt $((blank * 10)) ]; then echo "$png looks blank"; exit 1; fi
done
if [ -n "$copy" ]; then cp plan_report.png "$copy"; fi
