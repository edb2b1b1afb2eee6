#!/usr/bin/env bash
# Draws what the high-level vision finds in rendered views (`cmpack render`, then `cmpack see --draw`),
# and runs the 2000-frame evaluation (run from anywhere; needs cargo).
set -euo pipefail
cd "$(dirname "$0")"
cmpack() { cargo run --quiet --release --bin cmpack -- "$@"; }
frame=$(mktemp --suffix=.yuv)
trap 'rm -f "$frame"' EXIT

# see NAME HEAD RENDER-ARGUMENTS...: renders the view with head TILT,PAN,ROLL and sees it.
see() {
  local name=$1 head=$2
  shift 2
  cmpack render --head "$head" "$@" -o /dev/null --yuv "$frame"
  cmpack see "$frame" --size 176x144 --head "$head" --draw "$name.png" -o "$name.json" > "$name.txt"
}

# The goalie's view down the field: the yellow goal, markers at both walls, four robots, the ball.
see from-goal 4.8deg,0,0 --pose -1.95,0.1,0 --ball 0.4,-0.2 \
  --robot red:-0.6,0.5,-20deg --robot red:0.9,-0.3,160deg --robot blue:0.2,0.2,10deg --robot blue:1.6,0.6,200deg --seed 1
# The yellow goal ahead and to the right, a blue robot in front of its right post.
see goal-ahead 0,-10deg,0 --pose 0.6,0.2,10deg --robot blue:1.5,-0.2,150deg --seed 2
# The ball cut by the image's right edge, a red robot beyond.
see ball-at-edge -20deg,5deg,5deg --pose -0.5,0.3,0 --ball 0.1,0.05 --robot red:0.4,0.1,180deg --seed 3
# Looking along the right wall from the halfway line: markers at the yellow end and halfway, rolled head.
see along-wall 2deg,-40deg,-8deg --pose -0.3,-0.9,30deg --ball 0.5,-1.0 --seed 4

cmpack eval vision --frames 2000 --seed 0 -o eval-2000.json > eval-2000.txt
