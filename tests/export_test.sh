#!/usr/bin/env bash
# kouxing export end to end: every format of one sentence, one timing for all of them and the
# video, the same bytes each run, the Khronos validator on the glTF (when tests/js has its
# packages: scripts/setup installs them), and bad options refused with nothing left behind.
# usage: export_test.sh PATH/TO/kouxing SOURCE/tests [sanitized]
# With `sanitized` (the ASan/UBSan pass, where a fit takes a minute) one glTF is fitted, not five:
# the second run's bytes, the .gltf with shapes and the reshaped head are the release pass's.
set -u
kx=$1
here=$2
full=true
[ "${3:-}" = sanitized ] && full=false
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$here/lib.sh"
js=$here/js
validator=false
if command -v node >/dev/null && [ -d "$js/node_modules/gltf-validator" ]; then validator=true
elif [ "${KOUXING_REQUIRE_JS:-}" = 1 ]; then echo "FAIL: no tests/js/node_modules (scripts/setup installs them; KOUXING_REQUIRE_JS=1)"; exit 1
else echo "note: no tests/js/node_modules: the validator's checks are skipped (bash scripts/setup installs them)"; fi

text=中国科大
"$kx" export "$text" -o "$tmp/z.glb" --fit-table 2>"$tmp/fit.txt"
check "export writes a .glb and its speech beside it" $?
[ -s "$tmp/z.glb" ] && [ -s "$tmp/z.wav" ]
check "the .glb and z.wav are there" $?
grep -q "^kouxing: morph basis: jawOpen and [0-9]* components" "$tmp/fit.txt" && grep -q $'^components\tmax_mm\trms_mm' "$tmp/fit.txt"
check "the fitting is reported, with its table" $?
if $full; then
  mkdir "$tmp/again" && "$kx" export "$text" -o "$tmp/again/z.glb" 2>/dev/null && cmp -s "$tmp/z.glb" "$tmp/again/z.glb" &&
    cmp -s "$tmp/z.wav" "$tmp/again/z.wav"
  check "the same bytes each run" $?
  "$kx" export "$text" -o "$tmp/z.gltf" --shapes arkit,oculus 2>/dev/null && grep -q '"viseme_PP"' "$tmp/z.gltf" &&
    grep -q '"mouthSmileLeft"' "$tmp/z.gltf" && grep -q '"targetNames"' "$tmp/z.gltf"
  check "--shapes arkit,oculus names the targets, in a .gltf with its buffer embedded" $?
fi

# One timing everywhere: the video's frames, the glTF's animation, the CSV's rows, the JSONs'.
"$kx" say "$text" -o "$tmp/z.mp4" 2>/dev/null
video_frames=$(ffprobe -v error -count_frames -select_streams v -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/z.mp4")
"$kx" export "$text" -o "$tmp/z.csv" 2>"$tmp/csv.err"
"$kx" export "$text" -o "$tmp/a2f.json" --format a2f 2>/dev/null
"$kx" export "$text" -o "$tmp/vrm.json" --format vrm 2>/dev/null
"$kx" export "$text" -o "$tmp/th.json" --format talkinghead 2>/dev/null
"$kx" export "$text" -o "$tmp/thv.json" --format talkinghead --lipsync visemes 2>/dev/null
csv_rows=$(($(wc -l <"$tmp/z.csv") - 1))
frames_of() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"; }
[ "$csv_rows" = "$video_frames" ] && [ "$(frames_of "$tmp/a2f.json" 'd["numFrames"]')" = "$video_frames" ] &&
  [ "$(frames_of "$tmp/vrm.json" 'len(d["frames"])')" = "$video_frames" ] &&
  [ "$(frames_of "$tmp/th.json" 'len(d["anim"]["dt"])')" = "$video_frames" ] &&
  LC_ALL=C grep -aEq "\"frames\": *$video_frames\b" "$tmp/z.glb"
check "one frame count everywhere: the video's $video_frames = CSV rows $csv_rows = Audio2Face = VRM = TalkingHead = glTF" $?
head -1 "$tmp/z.csv" | grep -q '^Timecode,BlendShapeCount,EyeBlinkLeft,.*,JawForward,JawRight,JawLeft,JawOpen,MouthClose,MouthFunnel,MouthPucker,MouthRight,MouthLeft,.*,TongueOut,HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll$' &&
  [ "$(head -1 "$tmp/z.csv" | tr ',' '\n' | wc -l)" = 63 ] && sed -n 2p "$tmp/z.csv" | grep -q '^00:00:00:00.000,61,'
check "the Live Link Face CSV: Epic's header, 61 values a row, timecodes from 00:00:00:00.000" $?
grep -q "arkit weights: landmarks missed by" "$tmp/csv.err"
check "the ARKit solve's residual is reported" $?
# the jaw opens in the ARKit weights where the video's mouth opens (the a of 大: a large JawOpen)
python3 - "$tmp/z.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
jaw = [float(r["JawOpen"]) for r in rows]
assert max(jaw) > 0.4 and jaw[0] == 0 and jaw[-1] < 0.05, (max(jaw), jaw[0], jaw[-1])
PY
check "JawOpen rises from 0 to an open vowel and returns" $?
python3 - "$tmp/th.json" "$tmp/thv.json" "$tmp/z.wav" <<'PY'
import base64, json, sys, wave
d, v = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for o in (d, v):
    assert o["words"] == ["中", "国", "科", "大"], o["words"]
    assert len(o["words"]) == len(o["wtimes"]) == len(o["wdurations"])
    with wave.open(sys.argv[3]) as w:
        assert o["sampleRate"] == w.getframerate()
        assert base64.b64decode(o["audio"]) == w.readframes(w.getnframes())
# anim: kouxing's ARKit weights, and empty viseme lists (TalkingHead makes none of its own)
assert "jawOpen" in d["anim"]["vs"] and d["anim"]["dt"][0] == 0 and d["visemes"] == []
# visemes: Oculus codes in TalkingHead's spelling, no anim
assert "anim" not in v and v["visemes"], v
assert set(v["visemes"]) <= set("aa E I O U PP SS TH DD FF kk nn RR CH sil".split()), v["visemes"]
assert len(v["visemes"]) == len(v["vtimes"]) == len(v["vdurations"])
assert v["visemes"][:3] == ["CH", "U", "kk"], v["visemes"]  # zh o ng …: CH, then the rounded vowel
PY
check "the TalkingHead object: words, the video's audio, the ARKit anim (or the Oculus visemes)" $?

if $validator; then
  node "$js/validate.mjs" "$tmp/z.glb" >"$tmp/validator.txt" 2>&1 &&
    { ! $full || node "$js/validate.mjs" "$tmp/z.gltf" >>"$tmp/validator.txt" 2>&1; }
  check "the Khronos glTF validator: 0 errors, 0 unexplained warnings (.glb, and .gltf with shapes)" $? || cat "$tmp/validator.txt"
fi

# Any head kouxing rig accepts exports the same way: a reshaped head (wider, taller, deeper), its
# rig derived and calibrated, with the RPM armature.
assets=$(dirname "$kx")/assets
if $full; then
  "$(dirname "$kx")/tools/headprep" --reshape 1.25,1.1,1.15 "$assets/head.glb" "$assets/head.uncalibrated.rig.yaml" \
    "$tmp/wide.glb" "$tmp/wide.uncalibrated.rig.yaml" >/dev/null 2>&1 &&
    "$kx" rig "$tmp/wide.glb" --rig "$tmp/wide.uncalibrated.rig.yaml" --calibrate -o "$tmp/wide.rig.yaml" 2>/dev/null &&
    "$kx" export 爸爸 --head "$tmp/wide.glb" --rig "$tmp/wide.rig.yaml" --armature rpm -o "$tmp/wide_avatar.glb" 2>"$tmp/wide.err" &&
    grep -q "lip landmarks within 0\.[0-4]" "$tmp/wide.err"
  check "a reshaped head exports, its basis within 0.5 mm too" $? || cat "$tmp/wide.err"
  if $validator; then
    node "$js/validate.mjs" "$tmp/wide_avatar.glb" >"$tmp/validator.txt" 2>&1
    check "the reshaped head's avatar passes the validator" $? || cat "$tmp/validator.txt"
  fi
fi

# Refused, with nothing written.
expect_exit "an unknown format" 2 "--format must be" -- "$kx" export "$text" -o "$tmp/x.glb" --format fbx
expect_exit ".json without --format" 2 "say which format" -- "$kx" export "$text" -o "$tmp/x.json"
expect_exit "--shapes vrm" 2 "--shapes takes arkit, oculus" -- "$kx" export "$text" -o "$tmp/x.glb" --shapes vrm
expect_exit "--shapes with a CSV" 2 "--shapes and --armature are for glb and gltf" -- "$kx" export "$text" -o "$tmp/x.csv" --shapes arkit
expect_exit "an unknown armature" 2 "--armature takes rpm" -- "$kx" export "$text" -o "$tmp/x.glb" --armature mixamo
expect_exit "--lipsync for a glb" 2 "--lipsync is for talkinghead" -- "$kx" export "$text" -o "$tmp/x.glb" --lipsync anim
printf 'source: x\narkit: {jawOpen: {pose: {jaw_open: 1}}}\n' >"$tmp/bad_shapes.yaml"
expect_exit "a broken shape table" 2 "bad_shapes.yaml:2:.*needs a reason" -- "$kx" export "$text" -o "$tmp/x.csv" --shape-table "$tmp/bad_shapes.yaml"
expect_exit "no -o" 2 "export needs -o" -- "$kx" export "$text"
expect_exit "text without a syllable" 2 "" -- "$kx" export "hello" -o "$tmp/x.glb"
left=$(ls -A "$tmp" | grep -E '^(x\.|\.x)' || true)
[ -z "$left" ]
check "no output left by a refused run ($left)" $?

echo "export_test: $pass passed, $fail failed"
[ "$fail" = 0 ]
