#!/usr/bin/env bash
# Robust identification through the command line: a UR5 measured at 120
# poses with 25 um noise, one measurement moved by 5 mm. The outlier is
# named and listed in the residual file; with --loss huber the error on a
# separate clean file comes back to that of the outlier-free fit.
set -euo pipefail
kinsynth=$1
robots=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

"$kinsynth" synthesize "$robots/ur5.kin" --measure position > reduced.kin
"$kinsynth" simulate reduced.kin --configurations 120 --noise 0.025mm --seed 3 --out fit.csv --truth-out truth.kin
"$kinsynth" simulate truth.kin --configurations 200 --noise 0.025mm --length-error 0 --angle-error 0 --seed 7 --out clean.csv
# Pose 17 (the 17th data line) moves 5 mm in x.
awk -F', ' 'BEGIN { OFS = ", " } /^[-0-9]/ { if (++n == 17) $7 = $7 + 0.005 } { print }' fit.csv > spoiled.csv

held_out() { sed -n 's/^calibrated *[0-9.]* *\([0-9.]*\) .*/\1/p' "$1"; }
"$kinsynth" identify reduced.kin --data fit.csv --validate clean.csv > clean.txt
"$kinsynth" identify reduced.kin --data spoiled.csv --validate clean.csv --residuals-out plain.csv > plain.txt
"$kinsynth" identify reduced.kin --data spoiled.csv --validate clean.csv --loss huber --out robust.kin \
  --residuals-out robust.csv > robust.txt
grep -q "^  no measurement beyond 3 sigma" clean.txt
grep -q "^  outliers beyond 3 sigma (1 of 120): pose 17$" plain.txt
grep -q "^  outliers beyond 3 sigma (1 of 120): pose 17$" robust.txt
grep -q "^loss: huber, scale .* mm (estimated" robust.txt
grep -q "^condition number of the column-scaled identification Jacobian: " robust.txt
grep -q "^# loss huber with scale" robust.kin
awk -v c="$(held_out clean.txt)" -v p="$(held_out plain.txt)" -v r="$(held_out robust.txt)" 'BEGIN {
  printf "held-out RMS: outlier-free %s mm, plain %s mm, huber %s mm\n", c, p, r;
  if (!(r <= 1.1 * c) || !(p > 1.5 * c)) exit 1 }'

# The residual file: a header, one line per pose, the outlier marked; its
# after-calibration residual is the 5 mm that was added.
test "$(grep -vc '^#' robust.csv)" = 121
header=$(awk '!/^#/ { print; exit }' robust.csv)
case "$header" in "pose, q1, q2, q3, q4, q5, q6, weight, before_x, before_y, before_z, before_norm, before_t_x"*", after_t, outlier") ;;
  *) echo "unexpected header: $header"; exit 1 ;; esac
awk -F', ' '!/^#/ && $1 != "pose" { flagged += $NF; if ($NF == 1) { pose = $1; norm = $(NF - 5) } }
  END { if (flagged != 1 || pose != 17 || norm < 0.0049 || norm > 0.0051) { print "flagged", flagged, pose, norm; exit 1 } }' robust.csv

# Refuses to overwrite the residual file unless asked.
if "$kinsynth" identify reduced.kin --data spoiled.csv --residuals-out robust.csv > /dev/null 2> err.txt; then
  echo "overwrote robust.csv without --force"; exit 1
fi
grep -q -- "--force" err.txt
"$kinsynth" identify reduced.kin --data spoiled.csv --residuals-out robust.csv --force > /dev/null

# A bad loss or scale is refused, naming the option.
! "$kinsynth" identify reduced.kin --data spoiled.csv --loss tukey 2> err.txt
grep -q -- "--loss: 'tukey' is not a loss" err.txt
! "$kinsynth" identify reduced.kin --data spoiled.csv --loss huber --loss-scale -1mm 2> err.txt
grep -q -- "--loss-scale" err.txt

# --holdout: poses are named by their number in the file, in the fit's
# residuals and in the held-out errors. Every fifth pose is held out, so the
# spoiled pose 17 is fitted; spoiled again at pose 20, it is held out, named
# as the worst held-out pose and as a likely bad measurement.
"$kinsynth" identify reduced.kin --data spoiled.csv --loss huber --holdout 0.2 > holdout.txt
grep -q "^  outliers beyond 3 sigma (1 of 96): pose 17$" holdout.txt
awk -F', ' 'BEGIN { OFS = ", " } /^[-0-9]/ { if (++n == 20) $7 = $7 + 0.005 } { print }' spoiled.csv > spoiled2.csv
"$kinsynth" identify reduced.kin --data spoiled2.csv --loss huber --holdout 0.2 > holdout2.txt
grep -q "^calibrated .* 20$" holdout2.txt
grep -q "^  poses beyond 3 sigma of the fit (sigma .* mm per coordinate), likely bad measurements: pose 20 (5.* mm); the other 23: RMS " holdout2.txt
# The JSON names the held-out poses as the file does: the worst is pose 20
# (the 4th held out), and the likely bad measurements are pose 20 alone.
"$kinsynth" identify reduced.kin --data spoiled2.csv --loss huber --holdout 0.2 --json > holdout2.json 2> /dev/null
grep -q '"calibrated":{"position":{"mean":[^}]*"worst_pose":20}' holdout2.json
grep -q '"likely_bad_measurements":\[{"pose":20,"standardized":[0-9.e+]*,"position_error":0.00[45][0-9]*}\]' holdout2.json

# --json: one object on stdout, the notes on stderr.
"$kinsynth" identify reduced.kin --data spoiled.csv --loss cauchy --json --validate clean.csv --out j.kin > out.json 2> notes.txt
grep -q '"outliers":\[17\]' out.json
grep -q '"correlation":\[\[1' out.json
grep -q '"kind":"cauchy"' out.json
grep -q "wrote the calibrated robot model" notes.txt
! grep -q "wrote" out.json
echo "robust pipeline passed"
