#!/usr/bin/env bash
# kouxing serve's pages (serve/web/) in headless Chromium with the service running, kouxing's own
# (three.js) and TalkingHead's (its streaming API on the avatar's Ready Player Me armature): a
# sentence typed and spoken, the face set to the middle of an /a/ and of a /p/ through the page's
# test hook: open, then closed, as kouxing's own frames of speech alone (/?still); and the alive
# page's head turned as kouxing turns it (tests/js/serve_page.mjs). The pictures stay in OUT_DIR.
#   serve_page.sh KOUXING SOURCE/tests OUT_DIR
set -u
kx=$1 here=$2 out=$3
js=$here/js
if ! command -v node >/dev/null || [ ! -d "$js/node_modules/three" ] || [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]; then
  [ "${KOUXING_REQUIRE_JS:-}" = 1 ] && { echo "FAIL: no node, tests/js/node_modules or chromium (KOUXING_REQUIRE_JS=1)"; exit 1; }
  echo "skipped: needs node, tests/js/node_modules and chromium (bash scripts/setup installs them)"
  exit 77
fi
rm -rf "$out" && mkdir -p "$out"
"$kx" serve --port 0 --port-file "$out/port" --frame mouth 2>"$out/serve.log" &
server=$!
trap 'kill "$server" 2>/dev/null' EXIT
for _ in $(seq 100); do [ -s "$out/port" ] && break; sleep 0.1; done
[ -s "$out/port" ] || { echo "FAIL: serve did not start"; cat "$out/serve.log"; exit 1; }
# kouxing's own frames of the sentence, at the page's size and framing
text="ba1 ba4 ma1"
"$kx" say "$text" -o "$out/frames/" --frame mouth --size 320x240 2>/dev/null || { echo "FAIL: say"; exit 1; }
"$kx" say "$text" -o "$out/still-frames/" --frame mouth --size 320x240 --still 2>/dev/null || { echo "FAIL: say --still"; exit 1; }
status=0
# speech alone: the lips against kouxing's; the alive face: the head's turn against kouxing's
timeout 300 node "$js/serve_page.mjs" "$(cat "$out/port")" "$out" "/?still" "$text" "$out/still-frames" || status=1
timeout 300 node "$js/serve_page.mjs" "$(cat "$out/port")" "$out" / "$text" "$out/frames" "$out/still-frames" || status=1
# TalkingHead adds its own motion (its idle head and body, eye blinks): only open and closed
timeout 300 node "$js/serve_page.mjs" "$(cat "$out/port")" "$out" /talkinghead.html "$text" || status=1
kill -TERM "$server" && wait "$server" || { echo "FAIL: serve did not stop cleanly"; status=1; }
exit $status
