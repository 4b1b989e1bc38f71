#!/usr/bin/env bash
# kouxing view in a window on a virtual display (run under xvfb-run by CTest): the 3D view of a
# stepped frame against say's own frame and a golden; a sentence typed into the text box changes
# the timeline; a viseme table edited while the window runs changes the curves, a broken edit is
# shown and the window goes on; the sound SDL's disk driver played is the sentence's speech, and
# each frame was drawn within a frame of the audio clock. Pictures and logs stay in OUT_DIR.
#   viewer_test.sh KOUXING IMAGE_COMPARE SOURCE_DIR OUT_DIR
set -u
kx=$1 compare=$2 src=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"; [ -n "${viewer:-}" ] && kill "$viewer" 2>/dev/null' EXIT
# shellcheck source=tests/lib.sh
source "$src/tests/lib.sh"
if [ -z "${DISPLAY:-}" ]; then echo "viewer_test: no DISPLAY (run it under xvfb-run)"; exit 77; fi

# JSON lines: `jq`-like questions asked of a log with Python's json module.
ask() {  # ask LOG PYTHON-EXPRESSION-OVER-events
  python3 -c 'import json,sys; events=[json.loads(l) for l in open(sys.argv[1]) if l.strip()]; print(eval(sys.argv[2]))' "$1" "$2"
}
# wait_for LOG EXPRESSION SECONDS: until the expression over the log's events is True
wait_for() {
  local i
  for ((i = 0; i < $3 * 10; i++)); do
    [ -f "$1" ] && [ "$(ask "$1" "$2" 2>/dev/null)" = True ] && return 0
    sleep 0.1
  done
  return 1
}

# 1. A stepped frame is say's frame (one renderer, two contexts), and a golden.
frames=20
timeout 120 "$kx" view 中国科大 --frames $frames --size 320x240 --frame mouth --screenshot "$out/view-frame.png" \
  --window-shot "$out/window.png" --log "$out/stepped.jsonl" 2>"$tmp/err"
check "view --frames writes the 3D view and the window (exit $?)" \
  "$([ -s "$out/view-frame.png" ] && [ -s "$out/window.png" ]; echo $?)" || cat "$tmp/err"
"$kx" say 中国科大 -o "$tmp/say/" --size 320x240 --frame mouth 2>/dev/null
last=$(printf 'frame_%05d.png' $((frames - 1)))
"$compare" "$out/view-frame.png" "$tmp/say/$last" >"$tmp/cmp"
rc=$?  # (taken before the message's $(…), which would set $? anew)
check "the viewer's frame $((frames - 1)) is say's ($(cat "$tmp/cmp"))" $rc
"$compare" "$out/view-frame.png" "$tmp/say/frame_00030.png" >/dev/null
check "and not say's frame 30 (the comparison tells frames apart)" "$([ $? = 1 ]; echo $?)"
"$compare" "$out/view-frame.png" "$src/tests/golden/viewer_zhongguokeda_19.png" >"$tmp/cmp"
rc=$?
check "the viewer's frame matches its golden ($(cat "$tmp/cmp"))" $rc
timeout 120 "$kx" view 中国科大 --frames $frames --size 320x240 --frame mouth --screenshot "$tmp/again.png" 2>/dev/null
check "a stepped frame is the same bytes every run" "$(cmp -s "$tmp/again.png" "$out/view-frame.png"; echo $?)"

# 2. Typing a sentence (pinyin, then Han) into the text box: the timeline changes.
printf '%s\n' '# the text box takes the focus and what is typed replaces its text' '4 type ba1 ba4 ma1' '8 enter' \
  '14 type 妈妈' '18 enter' >"$tmp/script"
timeout 120 "$kx" view 中国科大 --frames 26 --script "$tmp/script" --log "$out/typed.jsonl" \
  --window-shot "$out/typed.png" 2>"$tmp/err"
check "view with a script runs (exit $?)" $? || cat "$tmp/err"
phones() {  # phones LOG TEXT: the phones of that sentence's timeline
  ask "$1" "' '.join(i[2] for e in events if e['event']=='sentence' and e['text']=='$2' for i in e['timeline'] if i[2])"
}
check "the first sentence's timeline ($(phones "$out/typed.jsonl" 中国科大))" \
  "$([ "$(phones "$out/typed.jsonl" 中国科大)" = "ʈʂ ʊ ŋ k w o kʰ ɤ t a" ]; echo $?)"
check "typed pinyin becomes the timeline ($(phones "$out/typed.jsonl" "ba1 ba4 ma1"))" \
  "$([ "$(phones "$out/typed.jsonl" "ba1 ba4 ma1")" = "p a p a m a" ]; echo $?)"
check "typed Han becomes the timeline ($(phones "$out/typed.jsonl" 妈妈))" \
  "$([ "$(phones "$out/typed.jsonl" 妈妈)" = "m a m a" ]; echo $?)"

# 3. The viseme table edited while the window runs: the curves change; a broken edit is shown, the
# window goes on, and the mended table is used again.
cp "$src/assets/visemes.yaml" "$tmp/table.yaml"
"$kx" view 八八 --table "$tmp/table.yaml" --loop --mute --log "$out/reload.jsonl" 2>"$tmp/reload-err" &
viewer=$!
sentences="[e['curves'] for e in events if e['event']=='sentence']"
wait_for "$out/reload.jsonl" "len($sentences) >= 1" 60
check "the window shows the first sentence" $?
first=$(ask "$out/reload.jsonl" "$sentences[0]")
sed -i 's/target: {jaw_open: 0.75}/target: {jaw_open: 0.3}/' "$tmp/table.yaml"
wait_for "$out/reload.jsonl" "len($sentences) >= 2 and $sentences[-1] != '$first' and \
[e for e in events if e['event']=='curves_shown'][-1]['curves'] == $sentences[-1]" 30
check "an edit of the table changes the curves on screen" $?
sed -i 's/target: {jaw_open: 0.3}/target: {jaw_open: [0.3}/' "$tmp/table.yaml"
wait_for "$out/reload.jsonl" "any(e['event']=='error' and 'table.yaml:' in e['message'] for e in events)" 30
check "a broken edit is shown as an error" $?
error=$(ask "$out/reload.jsonl" "[e['message'] for e in events if e['event']=='error'][-1]")
check "the error names the file, line and column ($error)" "$([[ $error =~ table\.yaml:[0-9]+:[0-9]+ ]]; echo $?)"
drawn=$(ask "$out/reload.jsonl" "len([e for e in events if e['event']=='frame'])")
wait_for "$out/reload.jsonl" "len([e for e in events if e['event']=='frame']) > $drawn + 10" 30
check "the window goes on drawing after the error" $?
cp "$src/assets/visemes.yaml" "$tmp/table.yaml"
wait_for "$out/reload.jsonl" "$sentences[-1] == '$first'" 30
check "the mended table gives the first curves again" $?
kill -TERM $viewer
wait $viewer
check "SIGTERM closes the window cleanly (exit $?)" $?
viewer=
check "the log ends with quit" "$([ "$(ask "$out/reload.jsonl" "events[-1]['event']")" = quit ]; echo $?)"

# 3b. The rig: a broken edit is shown, the mended rig loads the head again.
cp "$(dirname "$kx")/assets/head.rig.yaml" "$tmp/rig.yaml"
"$kx" view 八八 --rig "$tmp/rig.yaml" --loop --mute --log "$out/rig.jsonl" 2>"$tmp/rig-err" &
viewer=$!
wait_for "$out/rig.jsonl" "any(e['event']=='curves_shown' for e in events)" 60
sed -i 's/^kouxing_rig: 2/kouxing_rig: [2/' "$tmp/rig.yaml"
wait_for "$out/rig.jsonl" "any(e['event']=='error' and 'rig.yaml:' in e['message'] for e in events)" 30
rc=$?
check "a broken rig is shown as an error ($(ask "$out/rig.jsonl" "[e['message'] for e in events if e['event']=='error'][-1:]"))" $rc
cp "$(dirname "$kx")/assets/head.rig.yaml" "$tmp/rig.yaml"
wait_for "$out/rig.jsonl" "any(e['event']=='model' and e['ok'] for e in events)" 30
check "the mended rig loads the head again" $?
kill -TERM $viewer
wait $viewer
check "and the window closes cleanly (exit $?)" $?
viewer=

# 4. The sound: SDL's disk driver writes what the device played. It is say's speech (say --wav,
# which is padded with silence to the video's length, as the viewer's sound is) from where the
# viewer starts (where the face first moves, or a frame before the voice sounds), then silence
# to the end of the device's last buffer; and every frame was drawn within one frame (33 ms at
# 30 fps) of the audio clock, read again once the frame was on screen.
"$kx" say 中国科大 -o "$tmp/say.mp4" --wav "$tmp/say.wav" 2>/dev/null
SDL_AUDIODRIVER=disk SDL_DISKAUDIOFILE="$tmp/played.raw" timeout 60 "$kx" view 中国科大 --once \
  --window 480x360 --log "$out/audio.jsonl" 2>"$tmp/err"
check "view --once plays the sentence through and quits (exit $?)" $? || cat "$tmp/err"
python3 - "$tmp/say.wav" "$tmp/played.raw" "$out/audio.jsonl" >"$tmp/audio" <<'EOF'
import json, sys, wave
events = [json.loads(l) for l in open(sys.argv[3])]
wav = wave.open(sys.argv[1])
# where the viewer starts (start_ms): where the face first moves, or a frame before the voice
start = [e['start_ms'] for e in events if e['event'] == 'sentence'][0]
speech = wav.readframes(1 << 30)[2 * int(start * wav.getframerate() / 1000):]
played = open(sys.argv[2], 'rb').read()
# SDL's thread may write a buffer of silence while the device opens paused: silence before the
# speech's first sound is not compared, the sound from there on is
def from_sound(pcm):
    k = 0
    while k + 1 < len(pcm) and pcm[k] == 0 and pcm[k + 1] == 0:
        k += 2
    return pcm[k:]
speech, played = from_sound(speech), from_sound(played)
same = played[:len(speech)] == speech and not any(played[len(speech):])
frames = [e for e in events if e['event'] == 'frame' and e['playing'] and 'audio_ms' in e]
# A frame whose clock was read before the device's first request shows the start; the clock
# starts with that request, by as much as the driver asks for at once (SDL's disk driver: two
# buffers, about 30 ms), so such a frame is not a frame drawn late. Those are left out.
before_clock = [e for e in frames if e['time_ms'] - start < 1]
frames = [e for e in frames if e['time_ms'] - start >= 1]
late = [e for e in frames if abs(e['audio_ms'] - e['time_ms']) > 1000 / 30]
worst = max(abs(e['audio_ms'] - e['time_ms']) for e in frames)
print(f"{len(speech)} bytes of speech from {start:.0f} ms, {len(played)} played{'' if same else ' (not the same)'}; {len(frames)} frames, {len(late)} more than a frame "
      f"from the clock (worst {worst:.1f} ms; {len(before_clock)} before the clock started)")
sys.exit(0 if same and frames and not late else 1)
EOF
rc=$?
check "the sound played is the speech, every frame within a frame of it: $(cat "$tmp/audio")" $rc
cat "$tmp/audio"

# 5. A script that is not a file (issue 38): refused at once with what it is, never waited on.
mkfifo "$tmp/script.fifo"
for special in "$tmp/script.fifo:a FIFO" "/dev/zero:a device" "$tmp:a folder"; do
  timeout 20 "$kx" view 中国科大 --frames 4 --script "${special%%:*}" 2>"$tmp/err"
  rc=$?
  check "view --script naming ${special#*:}: exit 2 ($rc), saying so" \
    "$([ $rc = 2 ] && grep -qF "is ${special#*:}, not a file" "$tmp/err"; echo $?)" || cat "$tmp/err"
done

# 6. Every script line is checked when the script is read (issue 38): FILE:LINE: what is wrong,
#    exit 2, before any window.
bad=("zoom nan:zoom takes a number from 0.3 to 8" "zoom 100:zoom takes" "zoom:zoom takes" "orbit nan nan:orbit takes two numbers"
  "orbit 5:orbit takes two numbers" "pose bogus=1:pose: 'bogus' is no control" "pose jaw_open=nan:pose: jaw_open takes a number from 0 to 1"
  "pose jaw_open=2:pose: jaw_open takes" "pose lip_tilt=-1.5:pose: lip_tilt takes a number from -1 to 1"
  "pose jaw_open:pose takes CONTROL=VALUE"
  "view sideways:view takes front, side, three-quarter or mouth" "screenshot shot.jpg:screenshot takes one file name ending in .png"
  "window-shot a b.png:window-shot takes one file" "speed 0:speed takes a number from 0.25 to 2" "speed inf:speed takes"
  "seek -5:seek takes a time" "seek 1e400:seek takes" "loop maybe:loop takes on or off" "play now:play takes no argument"
  "quit 3:quit takes no argument" "type:type needs the text")
for case in "${bad[@]}"; do
  printf '# a script\n0 play\n2 %s\n' "${case%%:*}" >"$tmp/bad.script"
  timeout 20 "$kx" view 中国科大 --frames 4 --script "$tmp/bad.script" 2>"$tmp/err"
  rc=$?
  check "script line '${case%%:*}': exit 2 ($rc) at bad.script:3" \
    "$([ $rc = 2 ] && grep -qF "bad.script:3: ${case#*:}" "$tmp/err"; echo $?)" || cat "$tmp/err"
done

# 7. Every command works from frame 0 (issue 38): a `type` at frame 0 was dropped (the window's
#    first frames lay it out without its text box), and --once then waited for ever. Typed at 0
#    with its enter at 0, 1 or 6, the sentence is made and played, and --once quits; a script that
#    asks for no sentence (or one that fails) quits too.
for enter_at in 0 1 6; do
  printf '0 type ni3 hao3\n%s enter\n' "$enter_at" >"$tmp/early.script"
  timeout 60 "$kx" view --script "$tmp/early.script" --once --mute --voice none --log "$tmp/early.log" 2>"$tmp/err"
  rc=$?
  check "type at frame 0, enter at $enter_at: the sentence is made and --once quits (exit $rc)" \
    "$([ $rc = 0 ] && [ "$(ask "$tmp/early.log" "[e.get('text') for e in events if e['event'] == 'sentence']")" = "['ni3 hao3']" ]; echo $?)" ||
    cat "$tmp/err"
done
for script in '0 play' '0 zoom 2\n1 view side' '0 type xq9\n0 enter'; do
  printf "$script\n" >"$tmp/none.script"
  timeout 60 "$kx" view --script "$tmp/none.script" --once --mute --voice none 2>"$tmp/err"
  rc=$?
  check "a script with no sentence to play ($(printf "$script" | tr '\n' ';')): --once quits (exit $rc)" \
    "$([ $rc != 124 ]; echo $?)"
done

echo "viewer_test: $pass passed, $fail failed"
[ "$fail" = 0 ]
