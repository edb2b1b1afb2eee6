#!/usr/bin/env bash
# Renders the example views in this folder with `cmpack render` (run from anywhere; needs cargo).
set -euo pipefail
cd "$(dirname "$0")"
cmpack() { cargo run --quiet --bin cmpack -- "$@"; }
frame=$(mktemp --suffix=.yuv)
trap 'rm -f "$frame"' EXIT

# The goalie's view from in front of its own (sky-blue) goal, down the field to the yellow goal.
cmpack render --pose -1.95,0.1,0 --ball 0.4,-0.2 \
  --robot red:-0.6,0.5,-20deg --robot red:0.9,-0.3,160deg --robot blue:0.2,0.2,10deg --robot blue:1.6,0.6,200deg \
  --seed 1 -o from-goal.png --truth from-goal.json --yuv "$frame"
# The same frame through the low-level vision with the table shipped for rendered frames.
cmpack segment "$frame" --size 176x144 --thresholds ../../config/vision/rendered.tm \
  --colors ../../config/vision/rendered.col --cmap from-goal-segmented.png > /dev/null

# From the halfway line, facing the pink-over-green marker on the left wall.
cmpack render --pose 0.1,-0.2,85deg --head 5deg,0,0 --robot blue:0.75,0.9,-60deg \
  --seed 2 -o midfield-marker.png --truth midfield-marker.json

# Close behind the ball, head tilted down at it, the yellow goal beyond.
cmpack render --pose 1.0,-0.15,10deg --head -15deg,0,0 --ball 1.4,-0.08 \
  --seed 3 -o near-ball.png --truth near-ball.json
