#!/usr/bin/env bash
# kouxing batch end to end: a manifest of LINES sentences with 3 bad lines (an unknown syllable, an
# id with a path separator, an id given twice) into small silent videos and curves; the run killed
# part way and resumed without redoing what was done; the outputs against say's and curves' own;
# four shards through GNU parallel, Slurm's and Kubernetes' variables, and --jobs 2 against one run,
# byte for byte; the errors of the manifest and the options.
#   batch_test.sh KOUXING LINES [sanitized]   (50 in the release pass, fewer under the sanitizers)
set -u
kx=$1
lines=${2:-50}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
common=(--voice none --size 64x48 --fps 15 --outputs mp4,curves)
options=("${common[@]}" --jobs 1)

# the manifest: short texts, every 7th line with a rate of its own, in TSV for a few
words=(你好 中国 科大 八宝粥 不怕 麻烦 学生 今天 下午 老师 声调 清楚 意思 普通话 图书馆 大家)
manifest=$tmp/corpus.jsonl
for i in $(seq 0 $((lines - 1))); do
  text=${words[$((i % ${#words[@]}))]}${words[$(((i * 7 + 3) % ${#words[@]}))]}
  case $i in
    3) printf '{"id": "s%03d", "text": "xq9 qqq"}\n' "$i" ;;           # unknown syllables
    7) printf '{"id": "bad/s%03d", "text": "%s"}\n' "$i" "$text" ;;   # a path separator
    10) printf '{"id": "s%03d", "text": "%s"}\n' 5 "$text" ;;          # s005 again
    *) if [ $((i % 7)) = 0 ]; then
         printf '{"id": "s%03d", "text": "%s", "rate": 5}\n' "$i" "$text"
       else
         printf '{"id": "s%03d", "text": "%s"}\n' "$i" "$text"
       fi ;;
  esac
done >"$manifest"
good=$((lines - 3))

# killed_after N DIR OPTION…: a batch into DIR killed (SIGTERM) once it has made N videos; its exit
# status in $killed
killed_after() {
  local n=$1 dir=$2 pid
  shift 2
  "$kx" batch "$manifest" -o "$dir/" "$@" 2>/dev/null &
  pid=$!
  for _ in $(seq 600); do
    [ "$(ls "$dir" 2>/dev/null | grep -c '\.mp4$')" -ge "$n" ] && break
    sleep 0.1
  done
  kill -TERM "$pid" 2>/dev/null
  wait "$pid"
  killed=$?
}

# 1. Killed part way, then resumed: what was done stays (the same files, not rewritten).
killed_after 4 "$tmp/one" "${options[@]}"
before=$(ls "$tmp/one" | grep -c '\.mp4$')
check "the first run, killed after $before videos, stops (exit $killed) leaving no summary" \
  "$([ "$killed" != 0 ] && [ "$before" -ge 4 ] && [ "$before" -lt "$good" ] && [ ! -e "$tmp/one/summary.json" ]; echo $?)"
check "and no temporary files" "$(ls -A "$tmp/one" | grep -q '^\.kouxing' && echo 1 || echo 0)"
(cd "$tmp/one" && stat -c '%n %i %Y' *.mp4 >"$tmp/stamps")  # a file made again is a new inode
"$kx" batch "$manifest" -o "$tmp/one/" "${options[@]}" >"$tmp/second.out" 2>"$tmp/second.err"
rc=$?
check "the resumed run reports the 3 bad lines (exit $rc, 1 expected)" "$([ "$rc" = 1 ]; echo $?)"
videos=$(ls "$tmp/one" | grep -c '\.mp4$')
check "$good of $lines lines made a video and curves" \
  "$([ "$videos" = "$good" ] && [ "$(ls "$tmp/one" | grep -c '\.csv$')" = "$good" ]; echo $?)"
grep -q "failed: $manifest:4 (s003): <text>:1:1: unknown syllable 'xq" "$tmp/second.err" &&
  grep -q "failed: $manifest:8: the id has a path separator" "$tmp/second.err" &&
  grep -q "failed: $manifest:11: the id s005 is also an earlier line's" "$tmp/second.err"
check "each failure named by its line and reason" $? || cat "$tmp/second.err"
python3 - "$tmp/one/summary.json" "$before" "$good" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
before, good = int(sys.argv[2]), int(sys.argv[3])
status = [l["status"] for l in s["lines"]]
assert s["skipped"] == before and s["done"] == good - before and s["failed"] == 3, (s["skipped"], s["done"], s["failed"])
assert status.count("skipped") == before and all(l["frames"] > 0 for l in s["lines"] if l["status"] == "done")
assert [l["line"] for l in s["lines"]] == sorted(l["line"] for l in s["lines"])
PY
check "the summary: $before skipped (done before the kill), the rest done, 3 failed, frames for each" $?
(cd "$tmp/one" && stat -c '%n %i %Y' $(cut -d' ' -f1 "$tmp/stamps") >"$tmp/kept")
check "the videos made before the kill were not made again" "$(cmp -s "$tmp/stamps" "$tmp/kept"; echo $?)"
"$kx" batch "$manifest" -o "$tmp/one/" "${options[@]}" 2>/dev/null
check "a third run skips every good line" \
  "$(python3 -c "import json,sys; s=json.load(open(sys.argv[1])); sys.exit(s['skipped'] != $good or s['done'] != 0)" "$tmp/one/summary.json"; echo $?)"

# 2. The outputs are say's and curves' own.
for id in s000 s001; do  # s000 at a rate of its own
  line=$(grep "\"$id\"" "$manifest")
  text=$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['text'])" "$line")
  rate=$(python3 -c "import json,sys; print(json.loads(sys.argv[1]).get('rate', ''))" "$line")
  "$kx" say "$text" ${rate:+--rate "$rate"} -o "$tmp/say.mp4" --voice none --size 64x48 --fps 15 2>/dev/null
  "$kx" curves "$text" ${rate:+--rate "$rate"} --voice none --fps 15 -o "$tmp/curves.csv"
  check "$id.mp4 is say's video, $id.csv curves' output" \
    "$(cmp -s "$tmp/say.mp4" "$tmp/one/$id.mp4" && cmp -s "$tmp/curves.csv" "$tmp/one/$id.csv"; echo $?)"
done

# a TextGrid as say --textgrid-out writes it and a glb as export makes it (the release pass: fitting
# the glb's morph basis takes a while under the sanitizers)
printf '{"id": "g1", "text": "你好", "outputs": ["textgrid", "glb"]}\n' >"$tmp/glb.jsonl"
"$kx" say 你好 -o "$tmp/g1.mp4" --textgrid-out "$tmp/g1.TextGrid" --voice none --size 64x48 --fps 15 2>/dev/null
if [ "${3:-}" != sanitized ]; then
  "$kx" batch "$tmp/glb.jsonl" -o "$tmp/glb/" --voice none --size 64x48 --fps 15 --jobs 1 2>/dev/null
  "$kx" export 你好 -o "$tmp/g1.glb" --voice none --size 64x48 --fps 15 2>/dev/null
  check "g1.glb is export's glb, g1.TextGrid say's" \
    "$(cmp -s "$tmp/g1.glb" "$tmp/glb/g1.glb" && cmp -s "$tmp/g1.TextGrid" "$tmp/glb/g1.TextGrid"; echo $?)"
fi

# 3. Shards: GNU parallel runs four, Slurm's and Kubernetes' variables pick them; --jobs 2.
same_as_one() {  # DIR: every output equal to the single run's, and no more or fewer
  diff <(cd "$tmp/one" && ls | grep -v '^summary' | xargs md5sum) <(cd "$1" && ls | grep -v '^summary' | xargs md5sum) >/dev/null
}
if command -v parallel >/dev/null; then
  parallel --will-cite -j 2 "$kx" batch "$manifest" -o "$tmp/parallel/" "${options[@]}" --shard {}/4 ::: 0 1 2 3 2>/dev/null
  check "4 shards through GNU parallel: the same files as one run, byte for byte" "$(same_as_one "$tmp/parallel"; echo $?)"
  check "each shard wrote its summary" "$(ls "$tmp/parallel"/summary-{0,1,2,3}-of-4.json >/dev/null; echo $?)"
else
  [ "${CI:-}" = true ] && check "GNU parallel is installed (scripts/setup)" 1
  echo "skipped: GNU parallel is not installed"
fi
for k in 1 2 3 4; do  # an array of --array=1-4
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_COUNT=4 \
    "$kx" batch "$manifest" -o "$tmp/slurm/" "${options[@]}" 2>/dev/null
done
check "Slurm's array variables: the same files as one run" "$(same_as_one "$tmp/slurm"; echo $?)"
JOB_COMPLETION_INDEX=2 "$kx" batch "$manifest" -o "$tmp/k8s/" "${options[@]}" --shard-count 4 2>/dev/null
python3 - "$tmp/k8s/summary-2-of-4.json" "$manifest" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
sentences = [l for l in open(sys.argv[2]) if l.strip()]
assert [l["line"] for l in s["lines"]] == list(range(3, len(sentences) + 1, 4)), [l["line"] for l in s["lines"]]
PY
check "Kubernetes' JOB_COMPLETION_INDEX=2 of --shard-count 4: the lines 3, 7, 11, …" $?
"$kx" batch "$manifest" -o "$tmp/jobs/" "${common[@]}" --jobs 2 2>/dev/null
rc=$?
check "--jobs 2: the same files as one run (exit $rc)" "$(same_as_one "$tmp/jobs" && [ "$rc" = 1 ]; echo $?)"
# --jobs 2 killed part way: its workers stop with it, nothing half-made is left, and a rerun finishes
killed_after 2 "$tmp/jobskill" "${common[@]}" --jobs 2
for _ in $(seq 50); do pgrep -f "$tmp/jobskill/" >/dev/null || break; sleep 0.1; done
check "a killed --jobs 2 run takes its workers with it and leaves no temporary files" \
  "$(! pgrep -f "$tmp/jobskill/" >/dev/null && ! ls -A "$tmp/jobskill" | grep -q '^\.kouxing'; echo $?)"
"$kx" batch "$manifest" -o "$tmp/jobskill/" "${common[@]}" --jobs 2 2>/dev/null
check "and the rerun makes the rest: the same files as one run" "$(same_as_one "$tmp/jobskill"; echo $?)"
python3 - "$tmp/jobs/summary.json" "$good" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert [l["line"] for l in s["lines"]] == sorted(l["line"] for l in s["lines"])
assert s["done"] == int(sys.argv[2]) and s["failed"] == 3, (s["done"], s["failed"])
PY
check "--jobs 2's summary in the manifest's order, $good done and 3 failed" $?

# 4. TSV, and what is wrong with the manifest or the options.
printf 'id\ttext\trate\noneline\t你好\t3\n' >"$tmp/m.tsv"
"$kx" batch "$tmp/m.tsv" -o "$tmp/tsv/" --voice none --size 64x48 --outputs curves,textgrid 2>/dev/null
check "a TSV manifest: curves and a TextGrid" "$([ -s "$tmp/tsv/oneline.csv" ] && [ -s "$tmp/tsv/oneline.TextGrid" ]; echo $?)"
printf 'name\ttext\n' >"$tmp/noid.tsv"
expect_exit "a TSV header without an id column" 2 "the TSV header must name an id column" -- \
  "$kx" batch "$tmp/noid.tsv" -o "$tmp/x/"
expect_exit "a manifest that is not there" 2 "cannot open" -- "$kx" batch "$tmp/none.jsonl" -o "$tmp/x/"
expect_exit "--shard 4/4" 2 "--shard takes K/N with 0 <= K < N" -- "$kx" batch "$manifest" -o "$tmp/x/" --shard 4/4
expect_exit "JOB_COMPLETION_INDEX without --shard-count" 2 "give --shard-count N" -- \
  env JOB_COMPLETION_INDEX=1 "$kx" batch "$manifest" -o "$tmp/x/"
expect_exit "an unknown output" 2 "unknown output 'avi'" -- "$kx" batch "$manifest" -o "$tmp/x/" --outputs mp4,avi

# 5. issue 38: a TSV as spreadsheets save it (a byte order mark first) is read; a folder of an
#    output's name is not that output done; a folder, a device or a socket as the manifest makes
#    nothing, not even the output folder.
printf '\357\273\277id\ttext\nbom\t你好\n' >"$tmp/bom.tsv"
"$kx" batch "$tmp/bom.tsv" -o "$tmp/bom/" --voice none --outputs curves 2>"$tmp/bom.err"
check "a TSV with a byte order mark: its line made (exit $?)" "$([ -s "$tmp/bom/bom.csv" ]; echo $?)" || cat "$tmp/bom.err"
printf '{"id": "d", "text": "八"}\n' >"$tmp/dir.jsonl"
mkdir -p "$tmp/dir/d.csv"
"$kx" batch "$tmp/dir.jsonl" -o "$tmp/dir/" --voice none --outputs curves 2>"$tmp/dir.err"
rc=$?
check "a folder named d.csv is not d's curves: the line fails (exit $rc), not skipped" \
  "$([ "$rc" = 1 ] && grep -q '"status": *"failed"' "$tmp/dir/summary.json"; echo $?)" || cat "$tmp/dir.err"
python3 -c "import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])" "$tmp/sock"
for special in "$tmp:a folder" "/dev/zero:a device" "/dev/null:a device" "$tmp/sock:a socket"; do
  expect_exit "a manifest that is ${special#*:}" 2 "is ${special#*:}, not a file, a pipe or a FIFO" -- \
    timeout 20 "$kx" batch "${special%%:*}" -o "$tmp/never/"
  check "and no output folder for ${special#*:}" "$([ ! -e "$tmp/never" ]; echo $?)"
done

check "a TSV header without an id column made no output folder" "$([ ! -e "$tmp/x" ]; echo $?)"

# 6. issue 38: the manifest is read once, by batch itself, as a stream: through a pipe, <(…), -
#    and a FIFO every line is made whatever the number of workers (each worker used to reopen the
#    manifest: 0 or 4 of 8); the reading is bounded (a line over 1 MiB stops it, naming the line;
#    a stream that sends nothing gives up), and what was read before is kept.
eight() { for i in 1 2 3 4 5 6 7 8; do printf '{"id": "p%d", "text": "%s"}\n' "$i" "${words[$i]}"; done; }
all_eight() {  # DIR RC: exit 0, the eight curves, a summary of 8 done in order
  [ "$2" = 0 ] && [ "$(ls "$1" | grep -c '^p[1-8]\.csv$')" = 8 ] &&
    python3 -c "import json,sys; s=json.load(open(sys.argv[1])); l=[x['line'] for x in s['lines']]; sys.exit(not (s['done'] == 8 and l == sorted(l)))" "$1/summary.json"
}
stream=(--voice none --fps 15 --outputs curves)
for jobs in 1 2 3; do
  eight | timeout 120 "$kx" batch /dev/stdin -o "$tmp/pipe$jobs/" "${stream[@]}" --jobs "$jobs" 2>/dev/null
  rc=$?
  check "a manifest on a pipe (/dev/stdin), --jobs $jobs: 8 of 8 made (exit $rc)" "$(all_eight "$tmp/pipe$jobs" "$rc"; echo $?)"
done
timeout 120 "$kx" batch <(eight) -o "$tmp/procsub/" "${stream[@]}" 2>/dev/null
rc=$?
check "batch <(gen), two workers: 8 of 8 (exit $rc)" "$(all_eight "$tmp/procsub" "$rc"; echo $?)"
eight | timeout 120 "$kx" batch - -o "$tmp/dash/" "${stream[@]}" 2>/dev/null
rc=$?
check "batch - (standard input): 8 of 8 (exit $rc)" "$(all_eight "$tmp/dash" "$rc"; echo $?)"
mkfifo "$tmp/fifo"
(eight >"$tmp/fifo") &
timeout 120 "$kx" batch "$tmp/fifo" -o "$tmp/fifoout/" "${stream[@]}" --jobs 2 2>/dev/null
rc=$?
check "a FIFO with a writer: 8 of 8 (exit $rc)" "$(all_eight "$tmp/fifoout" "$rc"; echo $?)"
printf '{"id": "nonl", "text": "八"}' | timeout 60 "$kx" batch - -o "$tmp/nonl/" "${stream[@]}" 2>/dev/null
check "a last line without its line end is read" "$([ -s "$tmp/nonl/nonl.csv" ]; echo $?)"
printf 'id\ttext\nt1\t你好\n' | timeout 60 "$kx" batch - --format tsv -o "$tmp/tsvpipe/" "${stream[@]}" 2>/dev/null
check "a TSV on a pipe with --format tsv" "$([ -s "$tmp/tsvpipe/t1.csv" ]; echo $?)"
printf 'name\ttext\n' | expect_exit "a bad TSV header on a pipe" 2 "<stdin>:1: the TSV header must name an id column" -- \
  timeout 20 "$kx" batch - --format tsv -o "$tmp/never/"
check "and no output folder" "$([ ! -e "$tmp/never" ]; echo $?)"
{ yes '# a comment' | head -200000; eight; } | timeout 120 "$kx" batch - -o "$tmp/long/" "${stream[@]}" 2>/dev/null
rc=$?
check "a manifest of 200008 lines streams (exit $rc)" "$(all_eight "$tmp/long" "$rc"; echo $?)"
# bounded: a FIFO nobody writes, a writer that stalls, an endless line, /dev/zero through a pipe
mkfifo "$tmp/nowriter"
expect_exit "a FIFO with no writer gives up" 2 "nothing came for 1 s (a FIFO with no writer" -- \
  timeout 20 "$kx" batch "$tmp/nowriter" -o "$tmp/never/" --stream-wait 1
check "and makes no output folder" "$([ ! -e "$tmp/never" ]; echo $?)"
{ eight | head -2; sleep 8; } | expect_exit "a writer that stalls after 2 lines" 2 "nothing came for 1 s after line 2" -- \
  timeout 20 "$kx" batch - -o "$tmp/stall/" "${stream[@]}" --stream-wait 1
check "and the 2 lines before are made and in the summary" \
  "$([ -s "$tmp/stall/p2.csv" ] && grep -c '"status":"done"' "$tmp/stall/summary.json" | grep -qx 2; echo $?)"
head -c 3000000 /dev/zero | expect_exit "3 MB of NUL bytes through a pipe" 2 "<stdin>:1: the line is longer than 1 MiB" -- \
  timeout 20 "$kx" batch - -o "$tmp/never/"
# (/dev/zero through a pipe never ends: the read stops at the cap, not at the end)
expect_exit "cat /dev/zero | batch -" 2 "<stdin>:1: the line is longer than 1 MiB" -- \
  timeout 20 bash -c "cat /dev/zero | '$kx' batch - -o '$tmp/never/'"
check "neither made an output folder" "$([ ! -e "$tmp/never" ]; echo $?)"
{ eight | head -3; head -c 1100000 /dev/zero | tr '\0' x; echo; eight | tail -2; } >"$tmp/longline.jsonl"
for jobs in 1 2; do
  expect_exit "a line over 1 MiB after 3 good ones (--jobs $jobs)" 2 "longline.jsonl:4: the line is longer than 1 MiB" -- \
    timeout 60 "$kx" batch "$tmp/longline.jsonl" -o "$tmp/longline$jobs/" "${stream[@]}" --jobs "$jobs"
  check "the 3 lines before it kept, in the summary; none after" \
    "$([ -s "$tmp/longline$jobs/p3.csv" ] && [ ! -e "$tmp/longline$jobs/p7.csv" ] &&
       grep -c '"status":"done"' "$tmp/longline$jobs/summary.json" | grep -qx 3; echo $?)"
done

# a manifest line's own files: a FIFO or a device fails that line at once, the others are made
mkdir -p "$tmp/linefiles"
mkfifo "$tmp/linefiles/s.fifo"
printf '{"id": "f", "syllables": "s.fifo"}\n{"id": "d", "textgrid": "/dev/zero"}\n{"id": "ok", "text": "八"}\n' \
  >"$tmp/linefiles/m.jsonl"
timeout 60 "$kx" batch "$tmp/linefiles/m.jsonl" -o "$tmp/linefiles/out/" "${stream[@]}" 2>"$tmp/linefiles.err"
rc=$?
check "a line's FIFO or device fails that line at once, the rest made (exit $rc)" \
  "$([ "$rc" = 1 ] && grep -q 's.fifo: is a FIFO, not a file' "$tmp/linefiles.err" &&
     grep -q '/dev/zero: is a device' "$tmp/linefiles.err" &&
     [ -s "$tmp/linefiles/out/ok.csv" ]; echo $?)" || cat "$tmp/linefiles.err"

# 7. issue 38: a worker that dies fails its line only (another takes its place); a run killed by
#    SIGKILL (no handler runs) leaves temporary files, and the rerun clears those of processes that
#    are gone while a running sibling's (a Slurm task sharing the folder) and another host's stay.
for i in 1 2 3 4 5 6; do printf '{"id": "k%d", "text": "你好，我们是中国科大的学生。"}\n' "$i"; done >"$tmp/six.jsonl"
"$kx" batch "$tmp/six.jsonl" -o "$tmp/died/" --voice none --size 160x120 --jobs 2 2>"$tmp/died.err" &
bp=$!
for _ in $(seq 600); do worker=$(pgrep -f -- "--worker-socket.*$tmp/died/|$tmp/died/.*--worker-socket" | head -1); [ -n "$worker" ] && break; sleep 0.05; done
sleep 0.3
kill -KILL "$worker" 2>/dev/null
wait "$bp"
rc=$?
check "a worker killed: its line fails with the reason, the other 5 are made (exit $rc)" \
  "$([ "$rc" = 1 ] && grep -q 'the worker drawing it was killed by signal 9' "$tmp/died.err" &&
     [ "$(ls "$tmp/died" | grep -c '\.mp4$')" = 5 ]; echo $?)" || cat "$tmp/died.err"
setsid "$kx" batch "$tmp/six.jsonl" -o "$tmp/sigkill/" --voice none --size 160x120 --jobs 2 2>/dev/null &
for _ in $(seq 1200); do ls -A "$tmp/sigkill" 2>/dev/null | grep -q '^\.kouxing-' && break; sleep 0.05; done
kill -KILL -- "-$!" 2>/dev/null
wait $! 2>/dev/null
left=$(ls -A "$tmp/sigkill" | grep -c '^\.kouxing-')
host=$(hostname | tr -cd 'A-Za-z0-9._' | cut -c1-32)
sleep 300 &
sibling=$!
touch "$tmp/sigkill/.kouxing-$host-$sibling-AbCdEf" "$tmp/sigkill/.kouxing-otherhost-1-AbCdEf"
ln -s "$tmp/six.jsonl" "$tmp/sigkill/.kouxing-$host-999999999-link"
"$kx" batch "$tmp/six.jsonl" -o "$tmp/sigkill/" --voice none --size 160x120 --jobs 2 2>/dev/null
rc=$?
remaining=$(ls -A "$tmp/sigkill" | grep '^\.kouxing-' | sort | tr '\n' ' ')
kill "$sibling"
check "after SIGKILL ($left temporary files left), the rerun clears them but a running sibling's and another host's (exit $rc; left: $remaining)" \
  "$([ "$left" -ge 1 ] && [ "$rc" = 0 ] && [ "$remaining" = "$(printf '%s\n' ".kouxing-$host-$sibling-AbCdEf" .kouxing-otherhost-1-AbCdEf | sort | tr '\n' ' ')" ] &&
     [ -s "$tmp/six.jsonl" ]; echo $?)"

echo "batch_test: $pass passed, $fail failed"
[ "$fail" = 0 ]
