#!/usr/bin/env bash
# Makes the pictures in this folder with `cmpack render`, `cmpack sonar` and `cmpack plot radial`
# (run from anywhere; needs cargo).
set -euo pipefail
cd "$(dirname "$0")"
cmpack() { cargo run --quiet --bin cmpack -- "$@"; }
frame=$(mktemp --suffix=.yuv)
trap 'rm -f "$frame"' EXIT

# A view down the field with the ball, a red and a blue robot and the yellow goal, head tilted down.
cmpack render --pose 0,0,0 --head -0.3,0,0 --ball 0.5,0.12 --robot red:0.95,-0.3,90deg --robot blue:1.4,0.45,3.0 \
  --seed 5 -o /dev/null --yuv "$frame"
# Its visual sonar: scan lines, clear stretches and objects (like the CMPack'02 report's Figure 6).
cmpack sonar "$frame" --size 176x144 --head -0.3,0,0 --thresholds ../../config/vision/rendered.tm \
  --colors ../../config/vision/rendered.col -o scan-lines.json --draw scan-lines.png > scan-lines.txt

# The radial model after walking 6 s between two walls with the head scanning (like Figure 7).
cmpack plot radial --seconds 6 -o radial-model.png > radial-model.txt
