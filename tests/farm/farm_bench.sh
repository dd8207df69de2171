#!/usr/bin/env bash
# Benchmark for docs/farm.md: wall time of an 8-frame sequence of scenes/furball_orbit.json
# rendered by one `furgather render --frames 1-8` process against the same frames as a
# 4-task Slurm array (tools/farm) on a single-node Slurm on localhost, alternating the two
# `--repeat` times; every array frame is also checked against the one-process frame (bits).
#   tests/farm/farm_bench.sh [--repeat N] [--tasks N] [-- RENDER OPTIONS]
# (default render options: --resolution 320x240; run as root: it starts munged and Slurm).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
furgather="$repo/build/release/host/furgather"
repeat=2 tasks=4
opts=(--resolution 320x240)
while [ $# -gt 0 ]; do
    case "$1" in
        --repeat) repeat=${2:?--repeat needs a value}; shift 2 ;;
        --tasks) tasks=${2:?--tasks needs a value}; shift 2 ;;
        --) shift; opts=("$@"); break ;;
        *) echo "farm_bench.sh: unknown argument '$1'" >&2; exit 2 ;;
    esac
done
[ -x "$furgather" ] || { echo "farm_bench.sh: build furgather first ($furgather)" >&2; exit 2; }
lvp=$(ls /usr/share/vulkan/icd.d/lvp_icd.*.json 2>/dev/null | head -1)
if [ -z "${FURGATHER_DEVICE:-}" ] && [ -n "$lvp" ]; then
    export VK_DRIVER_FILES=$lvp VK_ICD_FILENAMES=$lvp # the test's device: lavapipe
fi

. "$here/slurm_cluster.sh"
tmp=$(mktemp -d /tmp/furgather-farm-bench.XXXXXX)
chmod 755 "$tmp"
cluster_owned_dir=$tmp # the renders write below it
trap 'cluster_stop; rm -rf "$tmp"' EXIT
cluster_start "$tmp/cluster"
scene="$repo/scenes/furball_orbit.json"
now() { date +%s.%N; }

echo "render options: ${opts[*]}; $tasks tasks; $(nproc) CPUs; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-4s %-12s %8s\n' run how "wall s"
for ((r = 1; r <= repeat; r++)); do
    rm -rf "$tmp/one" "$tmp/array"; mkdir -p "$tmp/one" "$tmp/array"
    t0=$(now)
    "$furgather" render "$scene" --frames 1-8 -o "$tmp/one/orbit.exr" --quiet "${opts[@]}"
    printf '%-4s %-12s %8.1f\n' "$r" "one process" "$(python3 -c "print($(now) - $t0)")"
    t0=$(now)
    "$repo/tools/farm" submit "$scene" -o "$tmp/array/orbit.exr" --frames 1-8 --tasks "$tasks" \
        --furgather "$furgather" -- "${opts[@]}" >/dev/null
    "$repo/tools/farm" wait -o "$tmp/array/orbit.exr" --timeout 3600 --quiet
    printf '%-4s %-12s %8.1f\n' "$r" "$tasks-task array" "$(python3 -c "print($(now) - $t0)")"
    for f in 1 2 3 4 5 6 7 8; do
        n=$(printf %04d "$f")
        python3 "$here/exr_pixels.py" same "$tmp/array/orbit.$n.exr" "$tmp/one/orbit.$n.exr"
    done
done
echo "every array frame equals the one-process frame to the bit; load after: $(cut -d' ' -f1-3 /proc/loadavg)"
