#!/usr/bin/env bash
# Makes the localization figures and tables in this folder (run from anywhere; needs cargo).
set -euo pipefail
cd "$(dirname "$0")"
cmpack() { cargo run --quiet --release --bin cmpack -- "$@"; }

# The report's Figure 8 from the live PCBL code.
cmpack plot localization -o figure-8.png > /dev/null
# Ten 60 s runs (seeds 0-9) with every frame rendered and run through the whole vision; the first drawn.
cmpack eval localization --runs 10 --seed 0 --perception rendered -o eval-rendered.json --plot run-seed-0.png \
  > eval-rendered.txt 2> /dev/null
# The same runs with modelled percepts (the fitted observation model, no rendering).
cmpack eval localization --runs 10 --seed 0 --perception modelled -o eval-modelled.json > eval-modelled.txt 2> /dev/null
