#!/usr/bin/env bash
# End to end through the command line with a manufacturer-style UR URDF:
# analyze -> synthesize -> simulate -> identify -> export --format urdf, then
# the exported URDF reloads with the calibrated kinematics (its end frame
# equals the calibrated model's) while the original file is left untouched.
# Usage: urdf_pipeline.sh KINSYNTH DATA_DIR [WORK_DIR]; with WORK_DIR the
# files are kept there for urdf_pipeline_test.cpp's checks.
set -euo pipefail
kinsynth=$1
data=$2
if [ -n "${3:-}" ]; then
  work=$3
  rm -rf "$work"
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
cd "$work"

cp "$data/ur5_ros.urdf" ur5.urdf
tool=0.03,0.02,0.1
"$kinsynth" analyze ur5.urdf --tip tool0 --measure position --tool-point "$tool" | tee analyze.txt
# eq. (20): 3 + 4r = 27 for six revolute joints and a tool point off the last axis.
grep -q "rank 27" analyze.txt
"$kinsynth" synthesize ur5.urdf --tip tool0 --measure position --tool-point "$tool" > reduced.kin
grep -q "complete and irreducible" reduced.kin
"$kinsynth" simulate reduced.kin --configurations 80 --noise 0.01mm --out data.csv --truth-out truth.kin
# The measurement file's joint columns carry the URDF's joint names.
grep -q "shoulder_pan_joint" data.csv
"$kinsynth" identify reduced.kin --data data.csv --out calibrated.kin | tee identify.txt
grep -q "^converged" identify.txt
"$kinsynth" export calibrated.kin --format urdf --urdf ur5.urdf --tip tool0 --out calibrated.urdf
cmp ur5.urdf "$data/ur5_ros.urdf"
# The original is never the output.
if "$kinsynth" export calibrated.kin --format urdf --urdf ur5.urdf --tip tool0 --out ur5.urdf --force 2> err.txt; then
  echo "export wrote over the original URDF"; exit 1
fi
grep -q "original" err.txt

q="0.3, -0.5, 1, 0.2, 0.4, 0.1"
frame() { "$kinsynth" fk "$@" --q "$q" | grep -E '^  \[|^position'; }
frame calibrated.kin > calibrated_frame.txt
frame calibrated.urdf --tip tool0 > exported_frame.txt
frame ur5.urdf --tip tool0 > nominal_frame.txt
diff calibrated_frame.txt exported_frame.txt
# The calibration moved the end frame (by the simulated errors, about a millimetre).
if diff -q nominal_frame.txt exported_frame.txt > /dev/null; then
  echo "the exported URDF has the nominal kinematics"; exit 1
fi
