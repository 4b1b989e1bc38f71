#!/usr/bin/env bash
# kouxing serve on a free loopback port, driven by serve-client (tests/serve_client.cpp): a
# sentence's streamed audio is say --wav's (up to the padding to the video's length, which is
# silence) and its phones are `phones --voice espeak`'s; a sentence stopped mid-stream ends early;
# 8 clients × 3 sentences at once, with one that never reads and one that sends garbage, all
# answered whole and alike; a foreign Origin, a foreign Host and a missing token refused; POST
# /say's files; SIGTERM closes it with exit 0; issue 38's hostile cases (planted links and FIFOs,
# a shutdown with a worker busy, a ping flood, the soak of 48 hostile and 4 honest clients). Logs
# stay in OUT_DIR.
#   serve_test.sh KOUXING SERVE_CLIENT OUT_DIR [sanitized]
set -u
kx=$1 client=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; [ -n "${server:-}" ] && kill "$server" 2>/dev/null' EXIT
# shellcheck source=tests/lib.sh
source "$(dirname "$0")/lib.sh"
if ! "$kx" phones ni3 --voice espeak >/dev/null 2>&1; then echo "serve_test: no voice (kouxing-speak)"; exit 77; fi

# start_server LOG ARGS…: on a free port, $port set once it listens
start_server() {
  local log=$1
  shift
  rm -f "$tmp/port"
  "$kx" serve --port 0 --port-file "$tmp/port" "$@" 2>"$log" &
  server=$!
  for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
  port=$(cat "$tmp/port" 2>/dev/null)
}

start_server "$out/serve.log" --max-buffered 128
check "serve listens and writes its port" "$([ -n "$port" ]; echo $?)" || { cat "$out/serve.log"; exit 1; }

# 1. One sentence: the audio is say's, the phones are the voice's.
text=中国科大
timeout 60 "$client" "$port" "$text" --pcm "$tmp/stream.pcm" --phones "$tmp/stream.phones" \
  --messages "$out/one.jsonl" >"$out/one.txt"
check "a sentence over WebSocket is answered whole (exit $?)" "$(grep -qx ok "$out/one.txt"; echo $?)" ||
  cat "$out/one.txt"
"$kx" say "$text" -o "$tmp/say.mp4" --wav "$tmp/say.wav" 2>/dev/null
ffmpeg -v error -y -i "$tmp/say.wav" -f s16le "$tmp/say.pcm"
n=$(stat -c %s "$tmp/stream.pcm")
cmp -s -n "$n" "$tmp/stream.pcm" "$tmp/say.pcm"
rc=$?
check "the streamed audio ($n bytes) is say --wav's PCM from its start" "$rc"
rest=$(tail -c +$((n + 1)) "$tmp/say.pcm" | tr -d '\0' | wc -c)
check "say --wav's $(($(stat -c %s "$tmp/say.pcm") - n)) bytes after it are its padding to the video (silence)" \
  "$([ "$rest" = 0 ] && [ "$n" -gt 40000 ]; echo $?)"
"$kx" phones "$text" --voice espeak | tail -n +2 | cut -f1-3 >"$tmp/phones"
diff "$tmp/phones" "$tmp/stream.phones" >"$tmp/diff"
rc=$?
check "the streamed phones are phones --voice espeak's" "$rc" || cat "$tmp/diff"
check "its first message is start, then chunks, then end" \
  "$(head -1 "$out/one.jsonl" | grep -q '"type":"start"' && tail -1 "$out/one.jsonl" | grep -q '"type":"end"'; echo $?)"
timeout 60 "$client" "$port" "$text" --pcm "$tmp/again.pcm" --options '{"chunkMs": 40}' >/dev/null
check "smaller chunks carry the same audio" "$(cmp -s "$tmp/again.pcm" "$tmp/stream.pcm"; echo $?)"
# the face beyond speech per sentence: still, every head rotation is 0; seed 7, others than seed 1's
turns() {  # every chunk's head rotations, a frame a line
  python3 -c 'import json, sys
for line in open(sys.argv[1]):
    m = json.loads(line)
    if m["type"] == "chunk": print("\n".join(" ".join("%g" % v for v in r) for r in m["head"]["rotations"]))' "$1"
}
timeout 60 "$client" "$port" "$text" --messages "$tmp/still.jsonl" --options '{"still": true}' >/dev/null
timeout 60 "$client" "$port" "$text" --messages "$tmp/seed7.jsonl" --options '{"seed": 7}' >/dev/null
check "still: the head's rotations are all 0" \
  "$(turns "$tmp/still.jsonl" | tr -d ' 0\n-' | grep -q . && echo 1 || echo 0)"
check "still: the alive layer moved the head without it" \
  "$(turns "$out/one.jsonl" | tr -d ' 0\n-' | grep -q . && echo 0 || echo 1)"
check "seed 7 turns the head otherwise than the default seed" \
  "$([ "$(turns "$tmp/seed7.jsonl")" != "$(turns "$out/one.jsonl")" ]; echo $?)"
timeout 60 "$client" "$port" "$text" --pcm "$tmp/16k.pcm" --options '{"sampleRate": 16000}' >/dev/null
n16=$(stat -c %s "$tmp/16k.pcm")
check "sampleRate 16000: $n16 bytes for $n at 22050" \
  "$([ $((n16 * 22050 / 16000 / 2)) -ge $((n / 2 - 30)) ] && [ $((n16 * 22050 / 16000 / 2)) -le $((n / 2 + 30)) ]; echo $?)"

# 2. Stopped after two chunks, at the voice's pace: it ends early, saying so.
long="今天天气很好，我们一起去公园散步吧。你觉得怎么样？"
timeout 60 "$client" "$port" "$long" --stop-after 2 --options '{"pace": "realtime"}' >"$out/stop.txt"
read -r _ _ _ _ _ _ _ chunks _ interrupted < <(grep '^sentence' "$out/stop.txt")
check "a stopped sentence ends after the chunks already on their way ($chunks) and says it was interrupted" \
  "$(grep -qx ok "$out/stop.txt" && [ "$interrupted" = 1 ] && [ "$chunks" -lt 10 ]; echo $?)" || cat "$out/stop.txt"

# 3. Load: 8 clients × 3 sentences, one client that never reads, one that sends garbage.
timeout 300 "$client" "$port" "$text" "$long" 爸爸妈妈不怕麻烦 --clients 8 --idle-client --garbage-client \
  >"$out/load.txt"
rc=$?
answered=$(grep -c '^sentence' "$out/load.txt")
check "8 clients × 3 sentences answered whole and alike beside a silent reader and a garbage sender (exit $rc)" \
  "$([ "$rc" = 0 ] && [ "$answered" = 24 ]; echo $?)" || grep FAIL "$out/load.txt"
check "the client that never read lost its sentences, said in the log" \
  "$(grep -q 'the client is not reading' "$out/serve.log"; echo $?)"
check "the garbage was answered with errors and logged" \
  "$(grep -q 'bad-json' "$out/serve.log" && grep -q 'not UTF-8' "$out/serve.log"; echo $?)"

# 4. Other sites: a foreign Origin (a page elsewhere) and a foreign Host (DNS rebinding).
check "a WebSocket from a foreign Origin is refused" \
  "$("$client" "$port" x --origin https://evil.example --expect-refused >/dev/null; echo $?)"
check "a WebSocket with a foreign Host is refused" \
  "$("$client" "$port" x --host "evil.example:$port" --expect-refused >/dev/null; echo $?)"
check "a WebSocket from the service's own page is not" \
  "$("$client" "$port" ni3 --origin "http://localhost:$port" | grep -qx ok; echo $?)"
check "GET / from a foreign Host is refused (403)" \
  "$([ "$("$client" "$port" --http GET / --host "evil.example:$port")" = 403 ]; echo $?)"

# 5. Files over HTTP, and bad requests answered.
check "a request header over 16 kB is answered 431 (issue 38: it was closed without an answer)" \
  "$([ "$("$client" "$port" --http GET / --header-bytes 20000)" = 431 ]; echo $?)"
check "and one under it is answered" "$([ "$("$client" "$port" --http GET / --header-bytes 8000)" = 200 ]; echo $?)"
status=$("$client" "$port" --http POST /say --body '{"text": "中国科大", "format": "wav"}' --out "$tmp/post.wav")
check "POST /say wav is say --wav's file ($status)" "$([ "$status" = 200 ] && cmp -s "$tmp/post.wav" "$tmp/say.wav"; echo $?)"
status=$("$client" "$port" --http POST /say --body '{"text": "ni3 hao3", "format": "mp4"}' --out "$tmp/post.mp4")
streams=$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$tmp/post.mp4" 2>/dev/null | sort | tr '\n' ' ')
check "POST /say mp4 is a video with its voice ($status: $streams)" \
  "$([ "$status" = 200 ] && [ "$streams" = "audio video " ]; echo $?)"
status=$("$client" "$port" --http POST /say --body '{"text": "xyz", "format": "wav"}' --out "$tmp/bad.json")
check "POST /say of text without a syllable is a 400 naming the text ($status)" \
  "$([ "$status" = 400 ] && grep -q 'bad-text' "$tmp/bad.json"; echo $?)" || cat "$tmp/bad.json"
check "POST /say of broken JSON is a 400" \
  "$([ "$("$client" "$port" --http POST /say --body '{"text": ')" = 400 ]; echo $?)"
check "GET of a file that is not the page's is a 404" \
  "$([ "$("$client" "$port" --http GET /../../etc/passwd)" = 404 ]; echo $?)"

# 6. SIGTERM: closed, exit 0.
kill -TERM "$server"
wait "$server"
rc=$?
server=
check "SIGTERM stops the service with exit 0 ($rc)" "$([ "$rc" = 0 ] && grep -q 'stopped' "$out/serve.log"; echo $?)"

# 7. A token, when given, is required; one shorter than 16 bytes (an empty one matched every
#    request that carried one) is refused at the start (issue 38).
token=0123456789abcdef0123456789abcdef
start_server "$out/token.log" --token "$token"
check "without its token a WebSocket is refused" \
  "$("$client" "$port" ni3 --expect-refused >/dev/null; echo $?)"
check "with an empty token it is refused" "$("$client" "$port" ni3 --token '' --expect-refused >/dev/null; echo $?)"
check "with a wrong token of its length it is refused" \
  "$("$client" "$port" ni3 --token "${token%?}0" --expect-refused >/dev/null; echo $?)"
check "with its token and more it is refused" \
  "$("$client" "$port" ni3 --token "${token}0" --expect-refused >/dev/null; echo $?)"
check "with it, it is answered" "$("$client" "$port" ni3 --token "$token" | grep -qx ok; echo $?)"
kill -TERM "$server" && wait "$server"
server=
# 8. Connections beyond the limit are refused while the others stay open.
start_server "$out/limit.log" --max-connections 1
check "beyond --max-connections a WebSocket is refused (503)" \
  "$("$client" "$port" ni3 --idle-client --expect-refused >/dev/null; echo $?)"
# (the slot is free once the service's work for the closed connection has stopped: a moment)
answered=1
for _ in $(seq 30); do "$client" "$port" ni3 2>/dev/null | grep -qx ok && answered=0 && break; sleep 0.1; done
check "and answered once that connection has closed" "$answered"
kill -TERM "$server" && wait "$server"
server=
check "the refusal was logged" "$(grep -q 'refused: 1 connections open' "$out/limit.log"; echo $?)"
# 9. issue 38: each POST /say's files go in a private folder of its own (mkdtemp, 0700) under the
#    temporary folder: links and FIFOs planted at the names it used to write (kouxing-serve-PID-N)
#    neither get a file overwritten nor stall it; nothing is left behind.
mkdir -p "$tmp/t"
printf 'precious\n' >"$tmp/victim"
TMPDIR=$tmp/t start_server "$out/private.log"
for n in 0 1 2 3; do
  ln -s "$tmp/victim" "$tmp/t/kouxing-serve-$server-$n.mp4"
  ln -s "$tmp/victim" "$tmp/t/kouxing-serve-$server-$n.wav"
  mkfifo "$tmp/t/kouxing-serve-$server-$((n + 4)).mp4" "$tmp/t/kouxing-serve-$server-$((n + 4)).wav"
done
statuses=
for format in wav mp4 wav mp4; do
  statuses="$statuses $(timeout 60 "$client" "$port" --http POST /say --body "{\"text\": \"ni3\", \"format\": \"$format\"}" --out "$tmp/p.$format")"
done
check "POST /say beside planted links and FIFOs: answered ($statuses), the link's target untouched" \
  "$([ "$statuses" = " 200 200 200 200" ] && [ "$(cat "$tmp/victim")" = precious ]; echo $?)"
check "and no request's folder is left" "$([ -z "$(find "$tmp/t" -name 'kouxing-serve-??????' -type d)" ]; echo $?)"
# a long video: its folder is private while it is made, and SIGTERM ends the service within its
# deadline (8 s) even with the worker busy, leaving nothing behind
long_text=$(printf '我们是中国科学技术大学的学生。%.0s' $(seq 60))
"$client" "$port" --http POST /say --body "{\"text\": \"$long_text\", \"format\": \"mp4\"}" --out "$tmp/long.mp4" \
  --timeout 120 >/dev/null 2>&1 &
poster=$!
folder=
for _ in $(seq 100); do folder=$(find "$tmp/t" -maxdepth 1 -name 'kouxing-serve-??????' -type d | head -1); [ -n "$folder" ] && break; sleep 0.1; done
check "a request's folder is the service's alone (mode $(stat -c %a "$folder" 2>/dev/null))" \
  "$([ -n "$folder" ] && [ "$(stat -c %a "$folder")" = 700 ]; echo $?)"
sleep 1
began=$(date +%s%N)
kill -TERM "$server"
wait "$server"
rc=$?
took=$((($(date +%s%N) - began) / 1000000))
server=
kill "$poster" 2>/dev/null
check "SIGTERM with a long video being made: exit $rc within the 8 s deadline (${took} ms)" \
  "$([ "$rc" = 0 ] && [ "$took" -lt 9000 ]; echo $?)" || tail -3 "$out/private.log"
check "and its folder is removed" "$([ -z "$(find "$tmp/t" -name 'kouxing-serve-??????' -type d)" ]; echo $?)"

# 10. issue 38: a WebSocket client that sends pings and garbage and never reads is closed once its
#     answers pile up (every reply counts against its limit), and the service goes on.
start_server "$out/flood.log"
for _ in 1 2 3; do  # (a flood whose own TCP stalls first, exit 3, is tried again)
  python3 "$(dirname "$0")/serve_hostile.py" flood "$port" >"$tmp/flood.txt"
  [ $? != 3 ] && break
done
check "a client flooding pings without reading is closed: $(cat "$tmp/flood.txt")" \
  "$(grep -q '^closed by the service' "$tmp/flood.txt" && grep -q 'not reading its replies' "$out/flood.log"; echo $?)"
check "and the service still answers" "$("$client" "$port" ni3 | grep -qx ok; echo $?)"
if [ "${4:-}" != sanitized ]; then  # (the sanitizers keep freed memory in quarantine)
  rss=$(awk '/VmRSS/ {print $2}' "/proc/$server/status")
  for _ in 1 2 3 4 5; do python3 "$(dirname "$0")/serve_hostile.py" flood "$port" >/dev/null; done
  sleep 1
  rss_after=$(awk '/VmRSS/ {print $2}' "/proc/$server/status")
  check "five more floods leave its memory where it was (${rss} → ${rss_after} KiB)" \
    "$([ $((rss_after - rss)) -lt 10240 ]; echo $?)"
fi
kill -TERM "$server" && wait "$server"
server=

# 11. issue 38: the soak, bounded in time: 48 hostile connections (never reading, garbage,
#     slowloris) while 4 honest clients speak 20 sentences each; every one answered whole, the
#     memory after within 20 MB of before (the release pass: the sanitizers' memory is another).
if [ "${4:-}" != sanitized ]; then
  start_server "$out/soak.log"
  timeout 400 python3 "$(dirname "$0")/serve_hostile.py" soak "$port" "$server" "$client" 300 >"$out/soak.txt"
  rc=$?
  check "the soak: $(tr '\n' ' ' <"$out/soak.txt" | cut -c1-300)" "$rc" || tail -20 "$out/soak.txt"
  kill -TERM "$server" && wait "$server"
  server=
fi

expect_exit "serve --listen on a network needs a token" 2 "needs\|--token" -- "$kx" serve --listen 0.0.0.0 --port 0
expect_exit "serve --token ''" 2 "--token is 0 bytes: a token needs at least 16" -- timeout 10 "$kx" serve --token '' --port 0
expect_exit "serve --token of 15 bytes" 2 "--token is 15 bytes" -- timeout 10 "$kx" serve --token 0123456789abcde --port 0
expect_exit "serve --listen with an empty token" 2 "--token is 0 bytes" -- \
  timeout 10 "$kx" serve --listen 0.0.0.0 --token '' --port 0
expect_exit "an empty KOUXING_TOKEN" 2 "KOUXING_TOKEN is 0 bytes" -- env KOUXING_TOKEN= timeout 10 "$kx" serve --port 0
expect_exit "a short KOUXING_TOKEN with --listen" 2 "KOUXING_TOKEN is 6 bytes" -- \
  env KOUXING_TOKEN=s3cret timeout 10 "$kx" serve --listen 0.0.0.0 --port 0

echo "serve_test: $pass passed, $fail failed"
[ "$fail" = 0 ]
