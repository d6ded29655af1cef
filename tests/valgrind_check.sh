#!/usr/bin/env bash
# Runs the CLI on the Section 5.2 trace and the four examples under
# valgrind --leak-check=full and reports, for each, memory errors and the
# definitely-lost blocks that were not allocated inside libswipl or libgmp
# (golem never calls PL_cleanup(), so SWI-Prolog's own memory is still
# allocated at exit).  Exit 1 when any run has either.
#   tests/valgrind_check.sh [BUILD_DIR]      (default: build)
set -u
build=$(cd "${1:-build}" && pwd)
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# check NAME COMMAND...: one run under valgrind, from the build's bin/
check() {
    local name=$1 log="$work/$1.log"
    shift
    (cd "$build/bin" && valgrind --leak-check=full --show-leak-kinds=definite --num-callers=30 \
        --log-file="$log" "$@" > "$work/$name.out" 2>&1)
    local status=$?
    # a loss record's first three frames name who allocated the block
    local ours
    ours=$(awk '/definitely lost in/ { inside = 1; frames = 0; record = $0; next }
                inside && /^==[0-9]+== *$/ { inside = 0 }
                inside { frames++
                         if (frames <= 3 && $0 !~ /malloc|calloc|realloc|PL_malloc|libswipl|libgmp|operator new/)
                             print record " :: " $0 }' "$log" | sort -u)
    local errors
    errors=$(grep -cE '^==[0-9]+== (Invalid|Conditional jump|Use of uninitialised|Syscall param|Mismatched)' "$log")
    local lost
    lost=$(grep -oE 'definitely lost: [0-9,]+ bytes in [0-9,]+ blocks' "$log" || echo "definitely lost: 0 bytes")
    printf '%-22s exit %d, memory errors: %d, %s, of them golem'"'"'s: %s\n' \
        "$name" "$status" "$errors" "$lost" "$( [ -z "$ours" ] && echo none || echo "$ours")"
    if [ "$status" -ne 0 ] || [ "$errors" -ne 0 ] || [ -n "$ours" ]; then failed=1; fi
}

check cli_paper_trace ./golem run "$here/domains/blocks/blocks.pl" --exo "$here/domains/blocks/paper-5.2.exo"
for example in 01_paper_trace 02_sensor_thread 03_simulated_world 04_your_domain; do
    check "$example" "./golem-example-$example"
done
exit "$failed"
