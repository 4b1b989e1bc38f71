#!/usr/bin/env bash
# Hostile inputs and honest failures (issue 12), one block per group: crafted heads, write
# errors, outputs that must not be replaced, leftovers after signals, user mistakes that must be
# exit 2 before the work, checks that must not pass what they do not understand, data that must
# be refused, and messages that must be safe to print. Each case asserts the exit status, the
# message and the files left behind.
#   hostile_test.sh KOUXING CRAFT_GLB SOURCE_DIR [sanitized]
kx=$1
craft=$2
src=$3
sanitized=${4:-}  # (kept: a block below sets the positional parameters)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep_mode=-F  # the patterns below are fixed strings (escapes, brackets)
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
no_temporaries() {  # no_temporaries DIR: nothing of kouxing's half-written output left in DIR
  [ -z "$(find "$1" -maxdepth 2 -name '.kouxing-*' -o -maxdepth 2 -name '*.tmp[0-9]*' | head -1)" ]
}

# -- 1. crafted heads: refused with their reason, never a crash or a hang ----------------------
mkdir -p "$tmp/heads"
"$craft" "$tmp/heads" || { echo "FAIL: craft_glb"; exit 1; }
while IFS=$'\t' read -r name reason; do
  expect_exit "head $name" 2 "$reason" -- timeout 20 "$kx" rig "$tmp/heads/$name" -o "$tmp/heads/rig.yaml"
  expect_exit "pose --head $name" 2 "$name: " -- timeout 20 "$kx" pose --head "$tmp/heads/$name" -o "$tmp/heads/p.png"
done <"$tmp/heads/crafted.tsv"
[ ! -e "$tmp/heads/rig.yaml" ] && [ ! -e "$tmp/heads/p.png" ] && no_temporaries "$tmp/heads"
check "crafted heads: no output, no temporaries" $?
expect_exit "tinygltf's std::out_of_range is an error, exit 2" 2 "tinygltf could not read it" -- \
  "$kx" rig "$src/tests/hostile/tinygltf-out-of-range.glb" -o "$tmp/heads/rig.yaml"
# a .gltf's buffer: a FIFO (must not hang), a symbolic link (not followed), a good file (read)
mkfifo "$tmp/heads/fifo"
sed 's/triangle.bin/fifo/' "$tmp/heads/triangle.gltf" >"$tmp/heads/fifo.gltf"
expect_exit "a FIFO as a buffer" 2 "'fifo': not a regular file" -- timeout 20 "$kx" rig "$tmp/heads/fifo.gltf" -o "$tmp/r.yaml"
ln -s /etc/passwd "$tmp/heads/link.bin"
sed 's/triangle.bin/link.bin/' "$tmp/heads/triangle.gltf" >"$tmp/heads/link.gltf"
expect_exit "a symbolic link as a buffer" 2 "a symbolic link (not followed)" -- "$kx" rig "$tmp/heads/link.gltf" -o "$tmp/r.yaml"
mkdir -p "$tmp/heads/sub" && ln -s .. "$tmp/heads/sub/up"
sed 's#triangle.bin#sub/up/triangle.bin#' "$tmp/heads/triangle.gltf" >"$tmp/heads/updir.gltf"
expect_exit "a linked folder on the way" 2 "a symbolic link (not followed)" -- "$kx" rig "$tmp/heads/updir.gltf" -o "$tmp/r.yaml"
# the triangle is read (its buffer beside it): what stops it is that it has no mouth
expect_exit "a .gltf with its buffer beside it is read" 2 "no mouth opening" -- "$kx" rig "$tmp/heads/triangle.gltf" -o "$tmp/r.yaml"

# -- 2. write errors are errors ----------------------------------------------------------------
if [ -c /dev/full ]; then
  expect_exit "standard output on a full disk" 2 "standard output: cannot write (No space left on device)" -- \
    sh -c "'$kx' phones 中国科大 >/dev/full"
  expect_exit "-o /dev/full" 2 "/dev/full: cannot write (No space left on device)" -- "$kx" phones 中国科大 -o /dev/full
else
  echo "note: no /dev/full here: its cases did not run"
fi
# A small full disk (a 16 kB tmpfs in a mount namespace of its own; needs root, as CI has): the
# video ffmpeg cannot finish is found out, and the earlier file is kept.
mkdir -p "$tmp/small"
if unshare -m sh -c "mount -t tmpfs -o size=16k kouxing-test '$tmp/small'" 2>/dev/null; then
  unshare -m sh -c "mount -t tmpfs -o size=16k kouxing-test '$tmp/small' &&
    echo earlier >'$tmp/small/v.mp4' && echo earlier >'$tmp/small/p.tsv' &&
    { '$kx' say 你好，我们是中国科大的学生。 --voice none -o '$tmp/small/v.mp4' 2>'$tmp/small-say.err'; echo \$? >'$tmp/small-say.rc'; } ;
    { yes 中国科大 | head -c 30000 | '$kx' phones - -o '$tmp/small/p.tsv' 2>'$tmp/small-phones.err'; echo \$? >'$tmp/small-phones.rc'; } ;
    cat '$tmp/small/v.mp4' '$tmp/small/p.tsv' >'$tmp/small-kept'; ls -A '$tmp/small' >'$tmp/small-ls'"
  [ "$(cat "$tmp/small-say.rc")" = 2 ] && grep -qE "not whole|cannot write|ffmpeg failed" "$tmp/small-say.err"
  check "say on a full disk: exit 2 with the reason" $?
  [ "$(cat "$tmp/small-phones.rc")" = 2 ] && grep -q "No space left on device" "$tmp/small-phones.err"
  check "phones -o on a full disk: exit 2 with the reason" $?
  [ "$(cat "$tmp/small-kept")" = "$(printf 'earlier\nearlier')" ] && [ "$(cat "$tmp/small-ls")" = "$(printf 'p.tsv\nv.mp4')" ]
  check "full disk: the earlier files kept, no temporaries" $?
else
  echo "note: no tmpfs in a mount namespace here (not root?): the full-disk cases did not run"
fi

# -- 3. outputs replace only what they should ---------------------------------------------------
"$kx" phones 中国科大 -o /dev/null && [ -c /dev/null ]
check "-o /dev/null is written through and stays a device" $?
echo earlier >"$tmp/target.tsv" && chmod 600 "$tmp/target.tsv" && ln -s target.tsv "$tmp/link.tsv"
"$kx" phones 中国科大 -o "$tmp/link.tsv" && [ -L "$tmp/link.tsv" ] && grep -q zh "$tmp/target.tsv" &&
  [ "$(stat -c %a "$tmp/target.tsv")" = 600 ]
check "a link is followed (the link stays, its file replaced), the mode 600 kept" $?
ln -s missing.tsv "$tmp/dangling.tsv"
expect_exit "a link to nothing" 2 "a symbolic link to a missing file" -- "$kx" phones 中国科大 -o "$tmp/dangling.tsv"
echo earlier >"$tmp/A.svg"
expect_exit "two outputs, the second impossible" 2 "no such folder" -- \
  "$kx" curves 中国 --plot "$tmp/A.svg" -o "$tmp/missing/dir/c.csv"
[ "$(cat "$tmp/A.svg")" = earlier ] && no_temporaries "$tmp"
check "two outputs: the first is not replaced when the second fails" $?
long="$tmp/$(printf 'a%.0s' $(seq 250)).tsv"
"$kx" phones 中国 -o "$long" && [ -s "$long" ]
check "a 254-character output name" $?
mkdir -p "$tmp/x.mp4"
expect_exit "an existing folder named x.mp4, found before the work" 2 "x.mp4: is a folder" -- \
  "$kx" say 你好 --voice none -o "$tmp/x.mp4"

# -- 4. no leftovers -----------------------------------------------------------------------------
mkdir -p "$tmp/sig"
# Long enough (about 20 s of speech) that no run is done before its signal: a finished video
# is not something left behind, and with the frame workers a short sentence can be done in 2 s.
long_text="$(printf '你好，我们是中国科大的学生。我们在银行门口等了一会儿，然后一起去长城。%.0s' 1 2 3)"
for delay in 0 0.05 0.1 0.2 0.3 0.5 1 2; do
  "$kx" say "$long_text" -o "$tmp/sig/v.mp4" 2>/dev/null &
  pid=$!
  sleep "$delay"
  kill -TERM "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
done
sleep 1  # an ffmpeg left running would write now
[ -z "$(ls -A "$tmp/sig")" ]
check "SIGTERM at 0…2 s into say: nothing left behind" $?
"$kx" say 你好，我们是中国科大的学生。 --voice none -o "$tmp/frames/" 2>/dev/null &
pid=$!
sleep 3
kill -INT "$pid"
wait "$pid" 2>/dev/null
[ ! -e "$tmp/frames" ]
check "SIGINT while writing frames: no frames, no folder it made" $?
mkdir -p "$tmp/used" && echo mine >"$tmp/used/notes.txt"
"$kx" say 你好，我们是中国科大的学生。 --voice none -o "$tmp/used/" 2>"$tmp/used-long.err" &&
  "$kx" say 你好 --voice none -o "$tmp/used/" 2>"$tmp/used-short.err" &&
  [ "$(ls "$tmp/used" | grep -c '^frame_')" = 30 ] && [ -e "$tmp/used/frame_00029.png" ] &&
  [ ! -e "$tmp/used/frame_00030.png" ] && [ -e "$tmp/used/notes.txt" ] && no_temporaries "$tmp/used"
if ! check "a shorter run into a used folder: its own 30 frames, the other files kept" $?; then
  cat "$tmp/used-long.err" "$tmp/used-short.err"  # what the two runs said, and what they left
  ls -A "$tmp/used" | sed -n '1p;29,32p;$p'
fi
mkdir -p "$tmp/t"
expect_exit "no ffmpeg: exit 2 before the work" 2 "ffmpeg: not found on PATH" -- \
  env PATH=/nonexistent TMPDIR="$tmp/t" "$kx" say 你好 --voice none -o "$tmp/noff.mp4"
[ -z "$(ls -A "$tmp/t")" ] && [ ! -e "$tmp/noff.mp4" ] && no_temporaries "$tmp"
check "no ffmpeg: no log, no output" $?

# -- 5. the user's mistakes are exit 2, found before the work --------------------------------------
printf 'cases:\n  - name: x\n    text: 你好\n    options: {rate: .nan}\n    expect: [{visemes: [a]}]\n' >"$tmp/nan-rate.yaml"
expect_exit "check: rate .nan" 2 "nan-rate.yaml:4:" -- "$kx" check "$tmp/nan-rate.yaml"
sed 's/rate: .nan/rate: 100/' "$tmp/nan-rate.yaml" >"$tmp/rate100.yaml"
expect_exit "check: rate 100" 2 "rate100.yaml:4:21: x: options rate must be a number from 0.5 to 20" -- \
  "$kx" check "$tmp/rate100.yaml"
sed 's/rate: .nan/fps: 0/' "$tmp/nan-rate.yaml" >"$tmp/fps0.yaml"
expect_exit "check: fps 0" 2 "fps0.yaml:4:20: x: options fps must be a whole number from 1 to 1000" -- \
  "$kx" check "$tmp/fps0.yaml"
expect_exit "an output under a file" 2 "no such folder" -- "$kx" pose -o "$tmp/target.tsv/x.png"
expect_exit "a huge --fps times a long text" 2 "frames at 1000 fps" -- \
  sh -c "yes 中国科大 | head -n 1200 | '$kx' curves - --fps 1000"

# -- 6. checks check something ----------------------------------------------------------------------
case_file() {  # case_file NAME EXPECT-YAML [OPTIONS-YAML]
  printf 'cases:\n  - name: "%s"\n    text: 八\n%s    expect: %s\n' "$1" "${3:+    options: $3
}" "$2" >"$tmp/case.yaml"
}
case_file a "hello"
expect_exit "check: expect: hello" 2 "'expect' must be a non-empty list" -- "$kx" check "$tmp/case.yaml"
case_file a "[{range: {control: lip_close, phone: p, min: .nan}}]"
expect_exit "check: a NaN bound" 2 "must be a finite number" -- "$kx" check "$tmp/case.yaml"
case_file a "[{golden: {file: g.csv, tolerance: .nan}}]"
expect_exit "check: a NaN tolerance" 2 "tolerance must be a finite number" -- "$kx" check "$tmp/case.yaml"
case_file a "[{ordered: {quantity: width, order: []}}]"
expect_exit "check: an empty ordering" 2 "order is a list of at least two groups of phones" -- "$kx" check "$tmp/case.yaml"
case_file a "[{ordered: {quantity: width, order: [[a], []]}}]"
expect_exit "check: an empty group in an ordering" 2 "a group of the order must be a non-empty list" -- "$kx" check "$tmp/case.yaml"
case_file a "[{golden: {file: g.csv, tolerance: -1}}]"
expect_exit "check: a negative tolerance" 2 "tolerance must be 0 or more" -- "$kx" check "$tmp/case.yaml"
case_file a "[{visemes: [BPM, A]}]" "{rate: 4, speed: 9}"
expect_exit "check: an unknown option key" 2 "unknown key 'speed'" -- "$kx" check "$tmp/case.yaml"
case_file a "[{visemes: [BPM, A]}, {range: {control: lip_close, phone: p, mni: 1}}]"
expect_exit "check: an unknown field" 2 "unknown key 'mni'" -- "$kx" check "$tmp/case.yaml"
case_file 'bell\a esc\e[2J nul-ish\x01 \"quoted\" <tag>' "[{visemes: [BPM, A]}]"
"$kx" check "$tmp/case.yaml" --json "$tmp/r.json" --junit "$tmp/r.xml" >/dev/null
! LC_ALL=C grep -q "$(printf '[\001-\010\013\014\016-\037]')" "$tmp/r.json" "$tmp/r.xml" &&
  grep -qF '\u001b' "$tmp/r.json" && grep -qF '\"quoted\"' "$tmp/r.json" && grep -qF '&lt;tag&gt;' "$tmp/r.xml"
check "control characters in a case name: valid JSON and XML reports" $?

# -- 7. data that must be refused -------------------------------------------------------------------
grid() {  # grid XMIN2: a phones tier of two intervals, the second starting at XMIN2
  printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n0\n1\n<exists>\n1\n"IntervalTier"\n"phones"\n0\n1\n2\n0\n0.5\n"p"\n%s\n1\n"a"\n' "$1"
}
grid 0.5 >"$tmp/ok.TextGrid" && grid 0.6 >"$tmp/gap.TextGrid"
"$kx" phones --textgrid "$tmp/ok.TextGrid" >/dev/null
check "a tiling TextGrid is read" $?
expect_exit "a TextGrid with a gap" 2 "leave no gaps" -- "$kx" phones --textgrid "$tmp/gap.TextGrid"
printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n0\n1\n<exists>\n2\n"IntervalTier"\n"phones"\n0\n1\n2\n0\n0.5\n"p"\n0.5\n1\n"a"\n"IntervalTier"\n"syllables"\n0\n1\n1\n0\n1\n"ma1"\n' >"$tmp/contra.TextGrid"
expect_exit "a syllable tier that contradicts the phones" 2 "the syllables tier says 'ma1' (m a) where the phones tier has p a" -- \
  "$kx" phones --textgrid "$tmp/contra.TextGrid"
sed 's/^exponent:/exponent: 2\nexponent:/' "$src/assets/visemes.yaml" >"$tmp/twice.yaml"
expect_exit "a viseme table with a key twice" 2 "'exponent' given twice" -- "$kx" visemes 八 --table "$tmp/twice.yaml"
sed 's/^tone_factor: {1: /tone_factor: {7: 1.0, 1: /' "$src/assets/durations.yaml" >"$tmp/tone7.yaml"
expect_exit "an unknown tone in tone_factor" 2 "unknown tone '7'" -- "$kx" phones 八 --durations "$tmp/tone7.yaml"
rig="$(dirname "$kx")/assets/head.rig.yaml"
sed 's/^mouth_width_m: .*/mouth_width_m: .nan/' "$rig" >"$tmp/nan.rig.yaml"
expect_exit "a rig's mouth_width_m: .nan" 2 "mouth_width_m must be a finite number" -- \
  "$kx" pose --rig "$tmp/nan.rig.yaml" -o "$tmp/n.png"
expect_exit "a control given twice" 2 "'jaw_open' given twice" -- "$kx" pose jaw_open=1 jaw_open=0 -o "$tmp/n.png"
expect_exit "an option given twice" 2 "option '--rate' given twice" -- "$kx" phones --rate 2 --rate 3 八
printf 'ba1 200\n' >"$tmp/s.txt"
expect_exit "text with --syllables" 2 "not both" -- "$kx" phones 你好 --syllables "$tmp/s.txt"
expect_exit "pose -o x.jpg" 2 "name the file .png" -- "$kx" pose -o "$tmp/x.jpg"
[ "$("$kx" pinyin -- -5度)" = "fu4 wu3 du4" ]
check "-- before text that starts with '-'; the minus read" $?
[ "$("$kx" pinyin 3.14159265358979323846)" = \
  "san1 dian3 yi1 si4 yi1 wu3 jiu3 er4 liu4 wu3 san1 wu3 ba1 jiu3 qi1 jiu3 san1 er4 san1 ba1 si4 liu4" ]
check "decimals beyond double precision read digit by digit" $?

# -- 8. messages are safe to print -------------------------------------------------------------------
printf 'ba\033[2J\a1 200\n' >"$tmp/esc.txt"
expect_exit "ESC and BEL in a bad syllable" 2 'ba\x1b[2J\x07' -- "$kx" phones --syllables "$tmp/esc.txt"
! grep -q "$(printf '\033')" "$tmp/err"
check "no raw ESC on the terminal" $?
printf '%s 200\n' "$(head -c 20000 /dev/zero | tr '\0' b)" >"$tmp/long.txt"
"$kx" phones --syllables "$tmp/long.txt" 2>"$tmp/err" >/dev/null
[ "$(wc -c <"$tmp/err")" -lt 600 ]
check "a 20,000-character token is cut in the message" $?
expect_exit "a folder read as a file" 2 "is a folder, not a file" -- "$kx" phones --syllables "$tmp"
printf '\357\273\277ba1 200\n' >"$tmp/bom.txt"
"$kx" phones --syllables "$tmp/bom.txt" | grep -q "	p	"
check "a syllable table with a BOM" $?

# -- 9. issue 20: text, tables and limits (the speech, recording and TextGrid rows are in
#    hostile_speech_test.sh) ------------------------------------------------------------------
"$kx" pinyin --latin spell 中café国 >"$tmp/spell.out" 2>"$tmp/spell.err" &&
  [ "$(cat "$tmp/spell.out")" = "zhong1 xi1 ei1 ai2 fu5 yi4 guo2" ] && grep -qF "1:5: warning: spelled 'é' as 'e'" "$tmp/spell.err"
check "--latin spell 中café国: é spelled as e, with a warning" $?
"$kx" pinyin --latin spell 中ß国 2>"$tmp/spell.err" | grep -qx "zhong1 ai2 si5 ai2 si5 guo2" && grep -qF "spelled 'ß' as 'ss'" "$tmp/spell.err"
check "--latin spell 中ß国: ß spelled as ss, with a warning" $?
expect_exit "keyframes of 10,000 characters: refused before the work" 2 \
  "keyframes: a sheet holds at most 100 syllables and 16384 px across; the input has" -- \
  timeout 20 sh -c "yes 中国科大 | head -c 30000 | '$kx' keyframes - -o '$tmp/k.png'"
expect_exit "keyframes wider than 16384 px" 2 "split the text or make --size smaller" -- \
  "$kx" keyframes 中国科大中国科大 --size 4096x64 -o "$tmp/k.png"
[ ! -e "$tmp/k.png" ]
check "refused key frames: no sheet" $?
b=$(dirname "$kx")/assets
sed 's/syllable: o1/syllable: qo9/' "$src/assets/lip_targets.yaml" >"$tmp/lt-syllable.yaml"
expect_exit "lip targets naming an unknown syllable" 2 "lt-syllable.yaml:30:15: target O: syllable 'qo9': unknown syllable" -- \
  "$kx" rig "$b/head.glb" --rig "$b/head.uncalibrated.rig.yaml" --calibrate --targets "$tmp/lt-syllable.yaml" -o "$tmp/r.yaml"
sed '0,/phone: o$/s//phone: ʘ/' "$src/assets/lip_targets.yaml" >"$tmp/lt-phone.yaml"
expect_exit "lip targets naming a phone the syllable lacks" 2 "lt-phone.yaml:31:12: target O: 'o1' has no phone 'ʘ' (its phones: o)" -- \
  "$kx" rig "$b/head.glb" --rig "$b/head.uncalibrated.rig.yaml" --calibrate --targets "$tmp/lt-phone.yaml" -o "$tmp/r.yaml"
"$kx" say 中国 --voice none --size 64x48 -o "$tmp/same.mp4" 2>/dev/null
expect_exit "--wav and -o naming one file" 2 "-o and --wav name the same file" -- \
  "$kx" say 中国 -o "$tmp/same.mp4" --wav "$tmp/./same.mp4"
expect_exit "--plot and -o naming one file" 2 "-o and --plot name the same file" -- \
  "$kx" curves 中国 --plot "$tmp/c.svg" -o "$tmp/c.svg"
[ "$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$tmp/same.mp4" | head -1)" = video ] && [ ! -e "$tmp/c.svg" ]
check "outputs naming one file: the earlier file kept, nothing written" $?
python3 -c "print('a: ' + '['*5000 + ']'*5000)" >"$tmp/deep.yaml" 2>/dev/null ||
  { printf 'a: '; head -c 5000 /dev/zero | tr '\0' '['; head -c 5000 /dev/zero | tr '\0' ']'; echo; } >"$tmp/deep.yaml"
expect_exit "YAML nested 5000 deep" 2 "deep.yaml:1:68: nested more than 64 levels deep" -- "$kx" visemes 八 --table "$tmp/deep.yaml"
: >"$tmp/empty.yaml"
expect_exit "an empty YAML file" 2 "empty.yaml:1:1: the file is empty" -- "$kx" phones 八 --durations "$tmp/empty.yaml"
{ cat "$src/assets/durations.yaml"; printf -- '---\nfoo: 1\n'; } >"$tmp/two-docs.yaml"
expect_exit "a second YAML document" 2 "two-docs.yaml:" -- "$kx" phones 八 --durations "$tmp/two-docs.yaml"
grep -qF ": a second YAML document (a file holds one)" "$tmp/err"
check "a second YAML document: named as such" $?
expect_exit "pose --size 8192x8192" 2 "--size must be WxH with both between 16 and 4096" -- \
  "$kx" pose --size 8192x8192 -o "$tmp/big.png"
printf '今天天气很好。\nhttps://example.com/a?b=1\n我们去公园。\n' | "$kx" pinyin - >"$tmp/url.out" 2>"$tmp/url.err" &&
  [ "$(sed -n 2p "$tmp/url.out")" = "yi1" ] && grep -qF "2:1: warning: skipped Latin word 'https'" "$tmp/url.err"
check "pinyin - of a document with a URL line: the line read as Latin words, with warnings" $?
expect_exit "--rate 0x10" 2 "--rate must be a decimal number" -- "$kx" phones 八 --rate 0x10
expect_exit "jaw_open=0x1p-1" 2 "'jaw_open=0x1p-1': the value must be a decimal number" -- "$kx" pose jaw_open=0x1p-1 -o "$tmp/p.png"
expect_exit "--jaw inf" 2 "--jaw must be a decimal number from 0 to 1.5" -- "$kx" curves 八 --jaw inf
expect_exit "controls --bogus" 2 "controls takes no arguments" -- "$kx" controls --bogus
"$kx" phones 八 --format textgrid >"$tmp/ba.TextGrid"
expect_exit "--latin with --textgrid" 2 "--latin says how Latin words in text are read" -- \
  "$kx" phones --textgrid "$tmp/ba.TextGrid" --latin spell
"$kx" rig "$b/head.glb" --rig "$b/head.rig.yaml" --calibrate -o "$tmp/again.rig.yaml" 2>/dev/null &&
  cmp -s "$tmp/again.rig.yaml" "$b/head.rig.yaml"
check "rig --calibrate from the shipped, calibrated rig reaches the same rig" $?


# -- 10. issue 38: a FIFO, a device or a socket where a file is expected is refused at once (exit
#    2), never waited on; only - reads a stream ----------------------------------------------------
mkdir -p "$tmp/special"
mkfifo "$tmp/special/fifo"
python3 -c "import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])" "$tmp/special/sock"
for special in "$tmp/special/fifo:a FIFO" "/dev/zero:a device" "/dev/null:a device" "$tmp/special/sock:a socket"; do
  file=${special%%:*} kind=${special#*:}
  for use in "phones --syllables" "phones --textgrid" "phones 八 --durations" "curves 八 --table" "measure 八 --table" \
    "pose --looks" "pose --face" "pose --rig" "pose --head" "check"; do
    set -- $use
    out=()
    [ "$1" = pose ] && out=(-o "$tmp/special/p.png")
    expect_exit "$use naming $kind" 2 "is $kind, not a file" -- timeout 10 "$kx" "$@" "$file" "${out[@]}"
  done
done
[ ! -e "$tmp/special/p.png" ]
check "a special file as an input leaves no picture" $?
# a check case whose golden is a FIFO: reported, not waited on
mkdir -p "$tmp/special/golden"
printf 'cases:\n  - name: g\n    text: 八\n    expect:\n      - golden: {file: golden/g.csv}\n' >"$tmp/special/g.yaml"
mkfifo "$tmp/special/golden/g.csv"
expect_exit "a check golden that is a FIFO" 2 "is a FIFO, not a file" -- timeout 10 "$kx" check "$tmp/special/g.yaml"
# numbers that are numbers but no times, and ranges that say what they take (issue 38, item 9)
textgrid() {  # textgrid XMAX: a one-phone TextGrid whose ends are XMAX
  printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\nxmin = 0\nxmax = %s\ntiers? <exists>\nsize = 1\nitem []:\n' "$1"
  printf '    item [1]:\n        class = "IntervalTier"\n        name = "phones"\n        xmin = 0\n        xmax = %s\n' "$1"
  printf '        intervals: size = 1\n        intervals [1]:\n            xmin = 0\n            xmax = %s\n            text = "a"\n' "$1"
}
for xmax in 1e+301 -1e+301 inf -inf nan NaN Infinity; do
  textgrid "$xmax" >"$tmp/special/x.TextGrid"
  expect_exit "a TextGrid time of $xmax" 2 "x.TextGrid:5:8: xmax is '$xmax': a time is a finite number of seconds" -- \
    "$kx" phones --textgrid "$tmp/special/x.TextGrid"
done
for duration in -5 0 -0; do
  expect_exit "a syllable of $duration ms" 2 "the duration must be a whole number of milliseconds (1 to 9999999), not '$duration'" -- \
    sh -c "printf 'ba1 $duration\n' | '$kx' phones --syllables -"
done
expect_exit "a pause of -1 ms" 2 "the pause must be a whole number of milliseconds (0 to 9999999), not '-1'" -- \
  sh -c "printf 'ba1 100 -1\n' | '$kx' phones --syllables -"
printf 'ba1 100 0\n' | "$kx" phones --syllables - >/dev/null
check "a pause of 0 ms is one" $?
expect_exit "measure bogus=1" 2 "unknown control 'bogus' (kouxing controls lists them" -- "$kx" measure bogus=1
expect_exit "measure jaw_open=1 lip_clos=1" 2 "unknown control 'lip_clos'" -- "$kx" measure jaw_open=1 lip_clos=1
"$kx" measure jaw_open=0.5 >/dev/null
check "measure CONTROL=VALUE still measures a pose" $?
# standard input still streams
printf 'ba1 200\n' | "$kx" phones --syllables - | grep -q "	p	"
check "--syllables - reads standard input" $?

# -- 11. issue 38: the system's memory runs out (a picture of 4096x4096 over four views, under a
#    1.5 GB address-space limit): exit 2 with the limit said, not 3 (kouxing's fault), in say's own
#    process and in its frame workers alike, and nothing left behind. (Not under the sanitizers:
#    their shadow memory needs terabytes of address space.)
if [ "$sanitized" != sanitized ]; then
  mkdir -p "$tmp/oom"
  for run in "say 八 --voice none --jobs 1 -o $tmp/oom/a.mp4" "say 八 --voice none --jobs 2 -o $tmp/oom/b.mp4" \
    "pose -o $tmp/oom/c.png" "say 八 --voice none --jobs 1 -o $tmp/oom/frames/"; do
    # shellcheck disable=SC2086
    expect_exit "out of memory: ${run%% -o*} --size 4096x4096 --view all" 2 \
      "out of memory: this run needs more than the system gives it" -- \
      bash -c "ulimit -v 1500000; exec timeout 300 '$kx' $run --size 4096x4096 --view all"
  done
  [ -z "$(ls -A "$tmp/oom")" ]
  check "and no output or temporary file is left" $? || ls -A "$tmp/oom"
fi

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
