#!/usr/bin/env bash
# Builds fuzz/corpus/<target>/ from the project's own files and, when it is there, the real AIBO
# data in ../shared/data/aibo (read in place, never copied into the repository: corpus/ is ignored).
# Run from anywhere: bash fuzz/seed-corpora.sh
set -euo pipefail
fuzz=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$fuzz")
aibo="${CMPACK_AIBO_DATA:-$root/../shared/data/aibo}"
corpus="$fuzz/corpus"
mkdir -p "$corpus"/{threshold_table,colour_classes,image_png,image_planar_yuv,image_yuyv,parameter_files,motion_script,observation_log,team_packet,replay}

# Seeds `file` into `target` with the given prefix bytes (printf escapes) in front.
seed() {
    local target=$1 prefix=$2 file=$3 name
    name=$(basename "$file")
    { printf "$prefix"; cat "$file"; } > "$corpus/$target/${prefix//\\/}-$name"
}

for table in "$root"/config/vision/*.tm "$aibo"/*.tm; do [ -f "$table" ] && seed threshold_table '' "$table"; done
for classes in "$root"/config/vision/*.col "$aibo"/*.col; do [ -f "$classes" ] && seed colour_classes '' "$classes"; done
for picture in "$aibo"/*.png "$root"/docs/render/*.png; do
    [ -f "$picture" ] || continue
    seed image_png '\x00' "$picture"
    seed image_png '\x01' "$picture"
done
# Small raw frames: width 8, height 4, every byte value in turn.
python3 - "$corpus" <<'PY'
import sys
corpus = sys.argv[1]
planar = bytes([8, 4]) + bytes(range(96))
packed = bytes([8, 4]) + bytes(range(64))
open(f"{corpus}/image_planar_yuv/8x4.yuv", "wb").write(planar)
open(f"{corpus}/image_yuyv/8x4.yuyv", "wb").write(packed)
PY
# Every shipped parameter file under every family byte (the fuzzer keeps what adds coverage).
family=0
while [ $family -lt 23 ]; do
    for parameters in "$root"/config/*/*.toml; do seed parameter_files "\\x$(printf %02x $family)" "$parameters"; done
    family=$((family + 1))
done
for script in "$root"/crates/motion/scripts/*.txt; do seed motion_script '' "$script"; done
cat > "$corpus/observation_log/walk.jsonl" <<'JSONL'
{"t": 0.0, "odometry": [0.01, 0.0, 0.002]}
{"t": 0.04, "landmarks": [{"name": "attacked-left", "range": 1.9, "bearing": 0.4}, {"name": "attacked-goal-left-edge", "bearing": -0.1}]}

{"t": 0.08, "odometry": [0.012, -0.001, 0.0]}
JSONL
# A short modelled match's replay, from the cmpack command itself.
(cd "$root" && cargo run -q -p cmpack -- match --half-minutes 0.02 --players 1 --perception modelled \
    -o "$corpus/replay/short.replay" > /dev/null 2>&1) || echo "no replay seed: cmpack did not build" >&2
echo "corpora in $corpus"
