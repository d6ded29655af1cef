#!/usr/bin/env bash
# Records N seeded RandomAdversary runs of the blocks world and replays
# each with `golem replay` (issue 6: "1,000 seeded RandomAdversary runs
# replay identically").  The test suite runs a sample (test_replay.cpp).
#   tests/replay_runs.sh [N] [BUILD_DIR]     (defaults: 1000, build)
set -u
runs=${1:-1000}
build=${2:-build}
here=$(cd "$(dirname "$0")/.." && pwd)
golem="$build/bin/golem"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
same=0
different=0
for seed in $(seq 1 "$runs"); do
    "$golem" run "$here/domains/blocks/blocks.pl" --adversary "$seed" --adversary-rate 0.5 \
        --trace jsonl > "$work/run.jsonl" 2>/dev/null
    if "$golem" replay "$work/run.jsonl" > "$work/replay.txt" 2>&1; then
        same=$((same + 1))
    else
        different=$((different + 1))
        echo "seed $seed: $(head -1 "$work/replay.txt")"
    fi
done
echo "$runs runs: $same replayed identically, $different did not"
[ "$different" -eq 0 ]
