#!/usr/bin/env bash
# The farm test (issue 17): a real single-node Slurm on localhost renders 8 frames of the
# furball turntable as a 4-task array; every frame equals, to the bit, the frame one
# `furgather render --frames 1-8` process renders. Then a task is cancelled mid-run: no broken
# EXR is left, and `tools/farm submit --resume` renders exactly the missing frames, after which
# the whole sequence again equals the one-process frames. Last, the node is lost mid-run: Slurm
# requeues its tasks, which render only the frames still missing, again equal to the bit.
# docs/farm.md describes the cluster and every step.
#   tests/farm/farm_test.sh FURGATHER_EXE     (ctest runs it as the test "farm")
set -euo pipefail

furgather=$(realpath "${1:?usage: farm_test.sh FURGATHER_EXE}")
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
farm="$repo/tools/farm"
pixels="$here/exr_pixels.py"
scene="$repo/scenes/furball_orbit.json"
# Small frames (about a second each on a busy 2-core machine), the scene's own camera path;
# the Vulkan validation layers on: a validation message fails the render (exit 3, no file).
render_opts=(--resolution 96x72 --spp 1 --diffuse-rays 4 --specular-rays 2 --skin-rays 2 --validation)

. "$here/slurm_cluster.sh"

fail() { echo "farm-test: FAIL: $*" >&2; exit 1; }
say() { echo "farm-test: $*" >&2; }
frame() { printf '%s/orbit.%04d.exr' "$1" "$2"; }
now() { date +%s.%N; }
elapsed() { python3 -c "print(f'{$(now) - $1:.1f}')"; }

tmp=$(mktemp -d /tmp/furgather-farm-test.XXXXXX)
chmod 755 "$tmp" # munged wants every directory above its socket open to all (o+x)
cluster_owned_dir=$tmp # the renders write below it
cleanup() {
    local rc=$?
    cluster_stop
    if [ "$rc" -ne 0 ]; then
        say "logs kept in $tmp (slurm: $tmp/cluster/log, tasks: */.farm/orbit/logs)"
    else
        rm -rf "$tmp"
    fi
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Slurm absent or not answering: a clear message and exit 2, before any cluster exists.
expect_exit2() {
    local what=$1 pattern=$2; shift 2
    local out rc=0
    out=$("$@" 2>&1) || rc=$?
    [ "$rc" -eq 2 ] || fail "$what: exit $rc, expected 2 ($out)"
    grep -q -- "$pattern" <<<"$out" || fail "$what: the message lacks '$pattern': $out"
    say "ok: $what -> exit 2: $out"
}
mkdir -p "$tmp/bad"
expect_exit2 "no sbatch on PATH" "no 'sbatch' on PATH" \
    env PATH=/nonexistent /usr/bin/python3 "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" \
    --frames 1-2 --furgather "$furgather" -- "${render_opts[@]}"
printf 'ClusterName=none\nSlurmctldHost=localhost(127.0.0.1)\nSlurmctldPort=%s\nNodeName=localhost\n' \
    "$(cluster_free_ports | cut -d' ' -f1)" >"$tmp/bad/slurm.conf"
expect_exit2 "no controller answering" "no controller answers" \
    env SLURM_CONF="$tmp/bad/slurm.conf" "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" \
    --frames 1-2 --furgather "$furgather" -- "${render_opts[@]}"
# Bad arguments: exit 2 with a message, before Slurm is asked anything.
expect_exit2 "unknown option" "unknown option '--chunks'" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --chunks 2
expect_exit2 "--chunk 0" "--chunk: must be an integer" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --chunk 0
expect_exit2 "--chunk with --tasks" "not both" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --chunk 2 --tasks 2
expect_exit2 "bad frame range" "--frames: expected A-B" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --frames 5-1
expect_exit2 "output not .exr" "must end in .exr" "$farm" submit "$scene" -o "$tmp/bad/orbit.png"
expect_exit2 "-o among the render options" "not allowed after --" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --furgather "$furgather" -- -o x.exr
expect_exit2 "a render option furgather refuses" "furgather refuses" \
    "$farm" submit "$scene" -o "$tmp/bad/orbit.exr" --furgather "$furgather" -- --spp 3
expect_exit2 "a missing scene" "no such scene file" \
    "$farm" submit "$tmp/none.json" -o "$tmp/bad/orbit.exr"
expect_exit2 "status of nothing submitted" "nothing submitted" "$farm" status -o "$tmp/bad/orbit.exr"

cluster_start "$tmp/cluster" || fail "the single-node Slurm did not start"

# The truth: one process renders frames 1-8.
mkdir -p "$tmp/one" "$tmp/array" "$tmp/cancel"
t0=$(now)
"$furgather" render "$scene" --frames 1-8 -o "$tmp/one/orbit.exr" --quiet "${render_opts[@]}"
say "one process, frames 1-8: $(elapsed "$t0") s wall"

# The comparison can fail: two different frames differ, a truncated file is broken.
python3 "$pixels" same "$(frame "$tmp/one" 1)" "$(frame "$tmp/one" 2)" >/dev/null &&
    fail "exr_pixels.py finds frames 1 and 2 equal"
head -c 20000 "$(frame "$tmp/one" 1)" >"$tmp/truncated.exr"
python3 "$pixels" check "$tmp/truncated.exr" >/dev/null && fail "exr_pixels.py accepts a truncated EXR"

same_as_one_process() {
    local dir=$1 f
    for f in 1 2 3 4 5 6 7 8; do
        python3 "$pixels" same "$(frame "$dir" "$f")" "$(frame "$tmp/one" "$f")" ||
            fail "frame $f in $dir differs from the one-process frame"
    done
}

# 1. The whole range as a 4-task array (2 frames a task).
t0=$(now)
"$farm" submit "$scene" -o "$tmp/array/orbit.exr" --frames 1-8 --tasks 4 \
    --furgather "$furgather" -- "${render_opts[@]}" >"$tmp/array/submit.out"
cat "$tmp/array/submit.out" >&2
grep -q "8 frames (1-8) in 4 tasks: 1-2 3-4 5-6 7-8" "$tmp/array/submit.out" ||
    fail "the array is not 4 chunks of 2 frames"
"$farm" wait -o "$tmp/array/orbit.exr" --timeout 150 || fail "the array did not finish (tools/farm wait: $?)"
say "4-task array, frames 1-8: $(elapsed "$t0") s wall (submit to the last frame)"
same_as_one_process "$tmp/array"
say "ok: all 8 array frames equal the one-process frames to the bit"
"$farm" status -o "$tmp/array/orbit.exr" | tee "$tmp/array/status.out" >&2
grep -Eq "done +8 +1-8" "$tmp/array/status.out" || fail "status does not show 8 frames done"
grep -Eq "device +8 +1-8 +llvmpipe" "$tmp/array/status.out" || fail "status does not show the frames' device"
expect_exit2 "a plain submit over present frames" "frames 1-8 already exist" \
    "$farm" submit "$scene" -o "$tmp/array/orbit.exr" --frames 1-8 --furgather "$furgather" \
    -- "${render_opts[@]}"

# 2. Cancel task 1 (frames 3-4) once it has written frame 3 and is rendering frame 4.
# scancel could lose the race against frame 4 (the frame takes about a second): then the
# attempt proves nothing and runs again, at most 3 times.
caught=""
for attempt in 1 2 3; do
    dir="$tmp/cancel/$attempt"
    mkdir -p "$dir"
    out=$("$farm" submit "$scene" -o "$dir/orbit.exr" --frames 1-8 --tasks 4 \
        --furgather "$furgather" -- "${render_opts[@]}")
    job=$(sed -n 's/.*submitted job \([0-9]*\).*/\1/p' <<<"$out")
    [ -n "$job" ] || fail "no job id in: $out"
    for ((i = 0; i < 1200; i++)); do
        [ -e "$(frame "$dir" 3)" ] && break
        sleep 0.05
    done
    [ -e "$(frame "$dir" 3)" ] || fail "frame 3 did not appear within 60 s"
    scancel "${job}_1"
    "$farm" wait -o "$dir/orbit.exr" --timeout 150 --quiet && rc=0 || rc=$?
    [ "$rc" -le 1 ] || fail "tools/farm wait after the cancel: exit $rc"
    if [ ! -e "$(frame "$dir" 4)" ]; then
        caught=$dir
        break
    fi
    say "attempt $attempt: task ${job}_1 finished frame 4 before scancel reached it; again"
done
[ -n "$caught" ] || fail "scancel never caught task 1 mid-run in 3 attempts"
dir=$caught
grep -q "CANCELLED" "$dir/.farm/orbit/logs/${job}_1.out" ||
    fail "task ${job}_1's log does not say it was cancelled"
say "ok: task ${job}_1 cancelled after frame 3, during frame 4"

# No broken EXR: every file named like a frame is complete; nothing else is named like one.
missing=()
for f in 1 2 3 4 5 6 7 8; do
    if [ -e "$(frame "$dir" "$f")" ]; then
        python3 "$pixels" check "$(frame "$dir" "$f")" || fail "frame $f is a broken EXR"
    else
        missing+=("$f")
    fi
done
[ "${missing[*]}" = "4" ] || fail "missing frames after the cancel: '${missing[*]}', expected 4"
for f in "$dir"/*; do
    case "$(basename "$f")" in orbit.000[1-8].exr) ;; *) fail "unexpected file after the cancel: $f" ;; esac
done
say "ok: after the cancel 7 complete frames, frame 4 absent (no partial file under its name)"
"$farm" status -o "$dir/orbit.exr" | tee "$dir/status.out" >&2
grep -Eq "done +7 +1-3,5-8" "$dir/status.out" || fail "status does not show 7 frames done"
grep -Eq "failed +1 +4" "$dir/status.out" || fail "status does not show frame 4 failed"
grep -Eq "task ${job}_1 \(frames 4\): .*CANCELLED" "$dir/status.out" || fail "status does not name the cancelled task"

# 3. --resume renders only frame 4; the other frames are not touched (same inode and mtime:
# the atomic writer would have renamed a new file over them).
stat -c '%n %i %Y.%y' "$dir"/orbit.000[1235678].exr >"$tmp/before.stat"
out=$("$farm" submit "$scene" -o "$dir/orbit.exr" --frames 1-8 --tasks 4 --resume \
    --furgather "$furgather" -- "${render_opts[@]}")
echo "$out" >&2
grep -q "1 frames (4) in 1 tasks: 4$" <<<"$out" || fail "--resume did not plan exactly frame 4"
rjob=$(sed -n 's/.*submitted job \([0-9]*\).*/\1/p' <<<"$out")
"$farm" wait -o "$dir/orbit.exr" --timeout 150 || fail "the resumed job did not finish"
rendered=$(cat "$dir/.farm/orbit/logs/${rjob}"_*.out | sed -n 's/^farm: rendering frames \([0-9-]*\):.*/\1/p' | tr '\n' ' ')
[ "$rendered" = "4 " ] || fail "the resumed job rendered '$rendered', expected only frame 4"
stat -c '%n %i %Y.%y' "$dir"/orbit.000[1235678].exr | cmp -s - "$tmp/before.stat" ||
    fail "--resume touched frames that were present"
same_as_one_process "$dir"
say "ok: --resume rendered only frame 4; all 8 frames equal the one-process frames to the bit"

# A second --resume finds nothing to do.
"$farm" submit "$scene" -o "$dir/orbit.exr" --frames 1-8 --resume --furgather "$furgather" \
    -- "${render_opts[@]}" | grep -q "nothing to submit" || fail "a complete sequence resubmitted"

# 4. A node lost mid-run: the node goes DOWN once task 0 has written frame 1 and renders frame
# 2. Slurm kills the running tasks and requeues them (tools/farm submits with --requeue); the
# node returns on its own (ReturnToService=2) and the requeued tasks render only the frames
# still missing. As with scancel, the failure can come too late (frame 2 done): then again.
node=$(hostname -s)
caught=""
for attempt in 1 2 3; do
    dir="$tmp/nodelost/$attempt"
    mkdir -p "$dir"
    out=$("$farm" submit "$scene" -o "$dir/orbit.exr" --frames 1-8 --tasks 4 \
        --furgather "$furgather" -- "${render_opts[@]}")
    job=$(sed -n 's/.*submitted job \([0-9]*\).*/\1/p' <<<"$out")
    for ((i = 0; i < 1200; i++)); do
        [ -e "$(frame "$dir" 1)" ] && break
        sleep 0.05
    done
    [ -e "$(frame "$dir" 1)" ] || fail "frame 1 did not appear within 60 s"
    scontrol update nodename="$node" state=down reason="farm test: node lost"
    t0=$(now)
    # Back in the queue, waiting to start again (or finished, if the failure came too late).
    for ((i = 0; i < 200; i++)); do
        squeue --noheader --array --jobs="$job" --format='%i %r' | grep -q "^${job}_0 BeginTime" && break
        sleep 0.1
    done
    squeue --array --jobs="$job" >&2
    present=$(cd "$dir" && ls orbit.*.exr | tr '\n' ' ')
    say "present while the tasks wait to be requeued: $present"
    stat -c '%n %i %Y.%y' "$dir"/orbit.*.exr >"$tmp/lost.stat"
    for ((i = 0; i < 100; i++)); do
        case "$(sinfo --noheader --nodes="$node" --format=%t)" in idle|alloc|mix) break ;; esac
        sleep 0.2
    done
    "$farm" wait -o "$dir/orbit.exr" --timeout 150 || fail "the requeued tasks did not finish"
    say "node lost: the sequence finished $(elapsed "$t0") s after the node went down"
    if grep -q "DUE TO NODE FAILURE" "$dir/.farm/orbit/logs/${job}_0.out" &&
        [[ "$present" != *orbit.0002.exr* ]]; then
        caught=$dir
        break
    fi
    say "attempt $attempt: task ${job}_0 finished frame 2 before the node failure reached it; again"
done
[ -n "$caught" ] || fail "the node failure never caught task 0 mid-run in 3 attempts"
dir=$caught
for log in "$dir/.farm/orbit/logs/${job}"_*.out; do
    runs=$(grep -c "^farm: task ${job}_[0-9]* on" "$log")
    if grep -q "DUE TO NODE FAILURE" "$log"; then
        # Killed mid-run, then run again: two runs. Or killed as it started, before its first
        # line (seen once: the message heads the log, one run follows): the message comes first.
        kill_line=$(grep -n "DUE TO NODE FAILURE" "$log" | head -1 | cut -d: -f1)
        run_line=$(grep -n "^farm: task ${job}_[0-9]* on" "$log" | head -1 | cut -d: -f1)
        [ "$runs" = 2 ] || { [ "$runs" = 1 ] && [ "$kill_line" -lt "$run_line" ]; } ||
            fail "$log: killed by the node failure but ran $runs times"
    else
        # Or the node went down as the task finished (its frames written, its process not yet
        # gone, so no message): requeued, its second run must find them present and render none.
        rendered=$(grep -c "^farm: rendering frames" "$log")
        [ "$runs" = 1 ] || { [ "$runs" = 2 ] && [ "$rendered" = 1 ] && grep -q ", to render -$" "$log"; } ||
            fail "$log: ran $runs times without a failure, rendering $rendered times"
    fi
done
grep -q "present 1, to render 2$" "$dir/.farm/orbit/logs/${job}_0.out" ||
    fail "requeued task 0 did not render exactly frame 2"
stat -c '%n %i %Y.%y' $(cut -d' ' -f1 "$tmp/lost.stat") | cmp -s - "$tmp/lost.stat" ||
    fail "the requeued tasks rewrote frames that were present when the node was lost"
same_as_one_process "$dir"
say "ok: after the node loss only the missing frames were rendered again; all 8 equal the one-process frames to the bit"
say "PASS"
