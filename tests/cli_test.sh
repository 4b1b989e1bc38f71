#!/usr/bin/env bash
# End-to-end runs of the kouxing executable: outputs, exit codes, messages, whole-or-nothing files.
# usage: cli_test.sh PATH/TO/kouxing SOURCE/tests
set -u
kx=$1
here=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# The main job's golden output.
"$kx" phones 中国科大 >"$tmp/zgkd.tsv"
diff -u "$here/golden/zhongguokeda.tsv" "$tmp/zgkd.tsv"
check "phones 中国科大 matches tests/golden/zhongguokeda.tsv" $?
cut -f4,5 "$tmp/zgkd.tsv" | tail -n +2 | uniq | tr '\t\n' '  ' | grep -q "zh ong g uo k e d a"
check "initials and finals zh ong g uo k e d a" $?

# Same input, same bytes.
"$kx" phones --format json 我们在银行门口等了一会儿 >"$tmp/a.json"
"$kx" phones --format json 我们在银行门口等了一会儿 >"$tmp/b.json"
cmp -s "$tmp/a.json" "$tmp/b.json"
check "deterministic json" $?

# stdin, pinyin, tones
[ "$(printf '你好\n中国\n' | "$kx" pinyin -)" = "$(printf 'ni3 hao3\nzhong1 guo2')" ]
check "pinyin from stdin, one line per line" $?
[ "$(printf '你好\n\n中国\n' | "$kx" pinyin -)" = "$(printf 'ni3 hao3\n\nzhong1 guo2')" ]
check "empty lines stay" $?
[ "$("$kx" pinyin --tones surface 你好)" = "ni2 hao3" ]
check "--tones surface" $?
[ "$("$kx" pinyin --tones citation 一个)" = "yi1 ge4" ]
check "--tones citation" $?
[ "$("$kx" pinyin 他们回来了)" = "ta1 men5 hui2 lai2 le5" ] && [ "$("$kx" pinyin --tones neutral 他们回来了)" = "ta1 men5 hui2 lai5 le5" ]
check "--tones written keeps a light syllable's tone, --tones neutral says it light" $?
[ "$("$kx" pinyin --latin spell 买了PS5吗 2>/dev/null)" = "mai3 le5 pi4 ai2 si5 wu3 ma5" ] &&
  [ "$("$kx" pinyin 买了PS5吗 2>/dev/null)" = "mai3 le5 ma5" ] &&
  "$kx" phones --latin spell 买了PS5吗 | grep -q "$(printf '\tai2\t')"
check "--latin spell spells a Latin word letter by letter (pinyin, phones); skip drops it" $?
expect_exit "--latin with another value" 2 "--latin must be skip or spell" -- "$kx" pinyin --latin read 你好

# Formats round-trip through the CLI.
"$kx" phones --format textgrid 银行行长 -o "$tmp/x.TextGrid"
"$kx" phones --textgrid "$tmp/x.TextGrid" >"$tmp/from-grid.tsv"
"$kx" phones 银行行长 >"$tmp/direct.tsv"
cmp -s "$tmp/from-grid.tsv" "$tmp/direct.tsv"
check "textgrid round trip" $?
"$kx" phones --format syllables 银行行长 | "$kx" phones --syllables - >"$tmp/from-table.tsv"
cmp -s "$tmp/from-table.tsv" "$tmp/direct.tsv"
check "syllable table round trip" $?
"$kx" phones --rate 2 中国科大 | awk -F'\t' 'NR > 1 && $3 != "sil" {if (!first) first = $1; last = $2}
  END {exit !(first == 200 && last - first > 1900 && last - first < 2100)}'
check "--rate 2 gives about 2 s for four syllables, after the 200 ms lead" $?
"$kx" phones 中国科大 | sed -n '2p;$p' | awk -F'\t' '$3 != "sil" {exit 1} NR == 1 && $2 != 200 {exit 1} NR == 2 && $2 - $1 != 300 {exit 1}'
check "phones start and end with silence: 200 ms before the first sound, 300 ms after the last" $?
"$kx" curves 八 --still | sed -n '2p;$p' | awk -F, '{for (i = 2; i <= NF; ++i) if ($i != 0) exit 1}'
check "curves start and end at rest" $?
# the face beyond speech: its columns after speech's, the speech's the same with and without them
"$kx" curves 八 >"$tmp/alive8.csv" && "$kx" curves 八 --still >"$tmp/still8.csv" &&
  head -1 "$tmp/alive8.csv" | grep -q ',tongue_out,blink_l,blink_r,eye_yaw,eye_pitch,brow_raise_l,brow_raise_r,head_pitch,head_yaw,head_roll$' &&
  [ "$(cut -d, -f1-23 "$tmp/alive8.csv")" = "$(cat "$tmp/still8.csv")" ]
check "curves: the alive layer's columns follow speech's, which --still leaves alone" $?
"$kx" curves 你好，我们是中国科大的学生。 --still | cmp -s - "$here/golden/still_curves.csv" &&
  "$kx" measure 你好，我们是中国科大的学生。 | cmp -s - "$here/golden/still_measure.csv"
check "curves --still and measure are what they were before the alive layer (tests/golden/still_*.csv)" $?
"$kx" curves 你好，我们是中国科大的学生。 --seed 5 >"$tmp/seed5a.csv" && "$kx" curves 你好，我们是中国科大的学生。 --seed 5 >"$tmp/seed5b.csv" &&
  "$kx" curves 你好，我们是中国科大的学生。 --seed 6 >"$tmp/seed6.csv" && cmp -s "$tmp/seed5a.csv" "$tmp/seed5b.csv" &&
  ! cmp -s "$tmp/seed5a.csv" "$tmp/seed6.csv"
check "the same seed gives the same curves, another seed others" $?
expect_exit "curves --seed not a whole number" 2 "--seed must be" -- "$kx" curves 中国 --seed 1.5
printf 'source: x\nblink: 3\n' >"$tmp/bad-alive.yaml"
expect_exit "curves: a broken alive table" 2 "bad-alive.yaml:2:8: 'blink' must be a map" -- "$kx" curves 中国 --alive "$tmp/bad-alive.yaml"

# The looks (issue 37): the tables refused at their place, a name the table lacks, and a look
# that shows: another hair colour and the fast look draw other pixels, the same options the same.
printf 'source: x\neyes: {mrd1_mm: 99}\n' >"$tmp/bad-face.yaml"
expect_exit "pose: a broken face table" 2 "bad-face.yaml:2:7: eyes.source must say" -- "$kx" pose -o "$tmp/f.png" --face "$tmp/bad-face.yaml"
sed 's/^  eye_colour: dark-brown/  eye_colour: violet/' "$here/../assets/looks.yaml" >"$tmp/bad-looks.yaml"
expect_exit "pose: a looks table whose default names nothing" 2 "bad-looks.yaml:8:15: defaults.eye_colour names 'violet'" -- "$kx" pose -o "$tmp/f.png" --looks "$tmp/bad-looks.yaml"
expect_exit "pose --hair the table lacks" 2 "must be one of buzz, crop, none, short" -- "$kx" pose -o "$tmp/f.png" --hair mohawk
expect_exit "pose --look neither full nor fast" 2 "--look must be full or fast" -- "$kx" pose -o "$tmp/f.png" --look slow
"$kx" pose -o "$tmp/look1.png" --size 160x120 --frame portrait && "$kx" pose -o "$tmp/look2.png" --size 160x120 --frame portrait &&
  "$kx" pose -o "$tmp/look3.png" --size 160x120 --frame portrait --hair-colour blonde &&
  "$kx" pose -o "$tmp/look4.png" --size 160x120 --frame portrait --look fast &&
  cmp -s "$tmp/look1.png" "$tmp/look2.png" && ! cmp -s "$tmp/look1.png" "$tmp/look3.png" && ! cmp -s "$tmp/look1.png" "$tmp/look4.png"
check "the same look gives the same pixels; another hair colour and the fast look, others" $?
"$kx" pose -o "$tmp/eyes.png" --frame eyes --size 200x100 && [ -s "$tmp/eyes.png" ]
check "pose --frame eyes" $?

# Help and version for every subcommand.
for sub in phones pinyin; do "$kx" "$sub" --help | grep -q "usage: kouxing $sub"; check "$sub --help" $?; done
# say --wav without -o: the speech alone, no picture drawn (issue 39: it needed a whole video),
# the same bytes as the WAV beside a video
"$kx" say 你好世界 --wav "$tmp/alone.wav" 2>"$tmp/alone.err" && "$kx" say 你好世界 -o "$tmp/beside.mp4" --wav "$tmp/beside.wav" 2>/dev/null &&
  cmp -s "$tmp/alone.wav" "$tmp/beside.wav" && grep -q "no picture" "$tmp/alone.err" && [ ! -e "$tmp/beside.mp4.wav" ]
check "say --wav without -o writes the WAV alone, the same as beside a video" $?
# every command the program takes is in the main help (issue 39: view was missing), and has its own
commands=$(grep -o 'cmd == "[a-z]*"' "$(dirname "$0")/../cli/main.cpp" | sed 's/.*"\(.*\)"/\1/' | sort -u | grep -v '^help$')
listed=1
for sub in $commands; do
  "$kx" --help | grep -Eq "^  $sub( |\$)" || { echo "kouxing --help does not list $sub"; listed=0; }
done
[ "$listed" = 1 ] && [ "$(echo "$commands" | wc -w)" -ge 15 ]
check "kouxing --help lists every command ($(echo $commands | wc -w))" $?
"$kx" --version | grep -q '^kouxing '; check "--version" $?

# Bad input: exit 2, a message with the place, and no output file left behind.
# The viewer without a display: exit 2, naming what to do instead (xvfb-run, say, pose), no window.
expect_exit "view without a display" 2 "xvfb-run -a kouxing view" -- env -u DISPLAY -u WAYLAND_DISPLAY "$kx" view 你好
check "and it names say and pose" "$(grep -q "kouxing say TEXT -o OUT.mp4" "$tmp/err" && grep -q "kouxing pose" "$tmp/err"; echo $?)"
expect_exit "view with two views" 2 "one view at a time" -- "$kx" view 你好 --view both
expect_exit "view --screenshot without --frames" 2 "need --frames N" -- "$kx" view 你好 --screenshot "$tmp/v.png"
expect_exit "view --speed out of range" 2 "--speed must be from 0.25 to 2" -- "$kx" view 你好 --speed 3
printf "classes: [\n" >"$tmp/view-table.yaml"
expect_exit "view with a broken table" 2 "view-table.yaml:2:" -- "$kx" view 你好 --table "$tmp/view-table.yaml"
expect_exit "invalid UTF-8" 2 "<text>:1:3: invalid UTF-8" -- "$kx" phones "$(printf 'ab\xff')"
expect_exit "illegal syllable" 2 "<text>:1:8: unknown syllable 'ja'" -- "$kx" phones "zhong1 ja3"
expect_exit "empty input" 2 "nothing to say" -- "$kx" phones ""
printf '' >"$tmp/empty"
expect_exit "empty stdin" 2 "nothing to say" -- sh -c "\"$kx\" phones - < \"$tmp/empty\""
expect_exit "only symbols" 2 "nothing to say" -- "$kx" phones "★★"
expect_exit "unknown option" 2 "unknown option" -- "$kx" phones --speed 3 中国
expect_exit "bad rate" 2 "--rate" -- "$kx" phones --rate fast 中国
expect_exit "bad format" 2 "--format" -- "$kx" phones --format xml 中国
expect_exit "unknown command" 2 "unknown command" -- "$kx" frobnicate
printf 'zhong1 200 0\nguo2 abc 0\n' >"$tmp/bad.tsv"
expect_exit "bad syllable table" 2 "bad.tsv:2:6:" -- "$kx" phones --syllables "$tmp/bad.tsv" -o "$tmp/never.tsv"
[ ! -e "$tmp/never.tsv" ] && [ -z "$(ls "$tmp" | grep -F never)" ]
check "no half-written output" $?
printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n0\n1\n<exists>\n1\n"IntervalTier"\n"phones"\n0\n1\n1\n0\n1\n"qqq"\n' >"$tmp/bad.TextGrid"
expect_exit "bad TextGrid label" 2 "bad.TextGrid:12:1: unknown phone label 'qqq'" -- "$kx" phones --textgrid "$tmp/bad.TextGrid"
head -c 3000 /dev/urandom >"$tmp/noise.TextGrid"
expect_exit "noise as TextGrid" 2 "noise.TextGrid" -- "$kx" phones --textgrid "$tmp/noise.TextGrid"
expect_exit "missing file" 2 "cannot open" -- "$kx" phones --syllables "$tmp/nope"
printf 'source: x\n' >"$tmp/d.yaml"
expect_exit "bad duration table" 2 "d.yaml:" -- "$kx" phones --durations "$tmp/d.yaml" 中国
expect_exit "emoji warns" 0 "warning: skipped '😀'" -- "$kx" phones "😀中国"

# Visemes and curves.
[ "$("$kx" visemes 八 | tail -n +2 | cut -f3 | tr '\n' ' ')" = "SIL BPM A SIL " ]
check "visemes of 八" $?
[ "$("$kx" visemes --format oculus 八 | tail -n +2 | cut -f3 | tr '\n' ' ')" = "sil PP aa sil " ]
check "visemes as Oculus" $?
[ "$("$kx" visemes --format azure 八 | tail -n +2 | cut -f2 | tr '\n' ' ')" = "0 21 2 0 " ]
check "visemes as Azure ids" $?
[ "$("$kx" visemes --format arkit 八 | head -1 | tr ',' '\n' | wc -l)" = 54 ]
check "visemes as ARKit weights (52 shapes)" $?
"$kx" curves 中国科大 --plot "$tmp/plot.svg" >"$tmp/curves.csv"
head -1 "$tmp/curves.csv" | grep -q '^time_ms,jaw_open,lip_radial,lip_close' && grep -q '<svg' "$tmp/plot.svg" && grep -q 'zhong1' "$tmp/plot.svg"
check "curves CSV and SVG plot" $?
[ "$("$kx" curves --fps 60 中国科大 | sed -n 3p | cut -d, -f1)" = 16 ]
check "curves --fps 60" $?
"$kx" curves --coart linear --format json 中国科大 | grep -q '"fps": 30'
check "curves --coart linear --format json" $?
cmp -s <("$kx" curves 我们在银行门口等了一会儿) <("$kx" curves 我们在银行门口等了一会儿)
check "curves are deterministic" $?
expect_exit "curves bad method" 2 "--coart" -- "$kx" curves --coart spline 中国
# what an edit changes: the same phones through another table, differences on stderr, both in the plot
sed -e 's/target: {jaw_open: 0.16, lip_protrude: 1, lip_radial: 1}/target: {jaw_open: 0.16, lip_protrude: 0.5, lip_radial: 1}/' \
    "$(dirname "$kx")/assets/visemes.yaml" >"$tmp/less-round.yaml"
"$kx" curves 不怕 --compare-table "$tmp/less-round.yaml" --plot "$tmp/cmp.svg" >"$tmp/cmp.csv" 2>"$tmp/cmp.err" &&
  grep -q "lip_protrude differs by up to" "$tmp/cmp.err" && grep -q "21 of 22 unchanged" "$tmp/cmp.err" &&
  grep -q "stroke-dasharray" "$tmp/cmp.svg" && cmp -s "$tmp/cmp.csv" <("$kx" curves 不怕)
check "curves --compare-table" $?
"$kx" measure 不怕 --compare-table "$tmp/less-round.yaml" 2>"$tmp/mcmp.err" | cmp -s - <("$kx" measure 不怕) &&
  grep -q "protrusion_upper_mm differs by up to [0-9.]* mm" "$tmp/mcmp.err"
check "measure --compare-table: lip geometry in mm" $?
"$kx" curves 不怕 --compare-coart linear 2>&1 >/dev/null | grep -q "against default table, linear: lip_close differs"
check "curves --compare-coart" $?
# the figures in docs/ are what the plot draws now
"$kx" curves 中国科大 --still --plot "$tmp/fig1.svg" >/dev/null && cmp -s "$tmp/fig1.svg" "$here/../docs/figures/zhongguokeda.svg" &&
  "$kx" curves 不怕麻烦，慢慢来 --still --plot "$tmp/fig2.svg" >/dev/null && cmp -s "$tmp/fig2.svg" "$here/../docs/figures/bupamafan.svg" &&
  "$kx" curves 中国科大 --still --compare-coart linear --plot "$tmp/fig3.svg" >/dev/null 2>&1 &&
  cmp -s "$tmp/fig3.svg" "$here/../docs/figures/zhongguokeda-linear.svg"
check "docs/figures match the plots" $?
ok=0
for pair in "中国科学技术大学是一所以理工科为主的综合性全国重点大学 zhongguokeji" \
  "我们在银行门口等了一会儿他才慢慢地走过来跟我们打招呼 yinhang" "今天天气很好我们一起去公园散步吧然后再去图书馆看书 gongyuan"; do
  set -- $pair
  "$kx" measure "$1" --plot "$tmp/ap-$2.svg" >/dev/null 2>&1 && cmp -s "$tmp/ap-$2.svg" "$here/../docs/figures/aperture-$2.svg" || ok=1
done
[ $ok = 0 ]
check "docs/figures: the aperture tracks of three sentences match the plots" $?
# --times: rows at the given times, sorted; the same values as the frames at those times
[ "$("$kx" curves 中国科大 --times 100,0,33 | cut -d, -f1 | tr '\n' ' ')" = "time_ms 0 33 100 " ] &&
  [ "$("$kx" curves 中国科大 --times 33 | sed -n 2p)" = "$("$kx" curves 中国科大 --still | sed -n 3p)" ]
check "curves --times" $?
expect_exit "curves --times not a number" 2 "--times" -- "$kx" curves 中国 --times 5,x
expect_exit "curves --times with --fps" 2 "--fps or --times" -- "$kx" curves 中国 --times 5 --fps 30
printf 'source: x\n' >"$tmp/t.yaml"
expect_exit "broken viseme table" 2 "t.yaml:" -- "$kx" visemes --table "$tmp/t.yaml" 中国
expect_exit "curves --compare-table broken" 2 "t.yaml:1:1" -- "$kx" curves 中国 --compare-table "$tmp/t.yaml"
"$kx" measure 不怕 | awk -F, 'NR > 1 && $2 <= 0 {closed = 1} END {exit !closed}'
check "measure a sentence: the lips close for b and p" $?

# The check runner catches a deliberately broken viseme table: p mapped to a vowel (so it never
# closes) and u that does not round.
sed -e 's/^  p: BPM$/  p: A/' \
    -e 's/target: {jaw_open: 0.16, lip_protrude: 1, lip_radial: 1}/target: {jaw_open: 0.16}/' \
    "$(dirname "$kx")/assets/visemes.yaml" >"$tmp/broken.yaml"
"$kx" check "$here/cases/regression.yaml" --table "$tmp/broken.yaml" --json "$tmp/report.json" --junit "$tmp/report.xml" >"$tmp/check.out"
rc=$?
[ $rc = 1 ] && grep -q "^FAIL  closure: 爸爸" "$tmp/check.out" && grep -q "^FAIL  rounding leads: 苦" "$tmp/check.out" \
  && grep -q '"pass": false' "$tmp/report.json" && grep -q '<failure message=' "$tmp/report.xml"
check "check catches a broken table (exit 1, reasons, JSON and JUnit reports)" $?
"$kx" check "$here/cases/regression.yaml" >"$tmp/check-good.out"
check "check passes with the real table" $?
# ... and a rig that does not press the lips together, or that cannot round them, fails the lips cases.
sed -e 's/^  press_depth_w: .*/  press_depth_w: 0/' -e 's/^  radial_contraction_w: .*/  radial_contraction_w: 0/' \
  "$(dirname "$kx")/assets/head.rig.yaml" >"$tmp/weak.rig.yaml"
"$kx" check "$here/cases/regression.yaml" --rig "$tmp/weak.rig.yaml" >"$tmp/check-weak.out"
rc=$?
[ $rc = 1 ] && grep -q "^FAIL  sealed: 爸爸 at 2 syll/s" "$tmp/check-weak.out" &&
  grep -q "the lips seal on 0 frames in p" "$tmp/check-weak.out" && grep -q "^FAIL  lips: U 五" "$tmp/check-weak.out"
check "check fails a rig that does not seal or round (exit 1, which cases and why)" $?
printf 'cases:\n  - name: x\n    text: 八\n    expect: [{bogus: 1}]\n' >"$tmp/badcases.yaml"
expect_exit "check: unknown expectation" 2 "badcases.yaml:4:" -- "$kx" check "$tmp/badcases.yaml"

# Rendering the rest pose headless.
"$kx" pose -o "$tmp/rest.png" --size 160x120
[ "$(head -c 4 "$tmp/rest.png" | od -An -c | tr -d ' ')" = "211PNG" ]
check "pose writes a PNG" $?
"$kx" pose --view both --size 100x100 -o "$tmp/both.png"
check "pose --view both" $?
"$kx" pose --help | grep -q "usage: kouxing pose"; check "pose --help" $?
expect_exit "pose without -o" 2 "needs -o" -- "$kx" pose
expect_exit "pose unknown control" 2 "not CONTROL=VALUE" -- "$kx" pose jaw_opne=1 -o "$tmp/x.png"
expect_exit "pose bad size" 2 "--size" -- "$kx" pose --size 5x5 -o "$tmp/x.png"
expect_exit "pose bad view" 2 "--view" -- "$kx" pose --view top -o "$tmp/x.png"
# --view all: front, three-quarter and side, three views wide
"$kx" pose --view all --size 100x80 -o "$tmp/all.png" &&
  [ "$(od -An -tu1 -j16 -N8 "$tmp/all.png" | tr -s ' ')" = " 0 0 1 44 0 0 0 80" ]  # PNG width 300, height 80
check "pose --view all: three views side by side" $?
# --subdivision: 0 (the cage) and 2 differ from the default 1; anything else is refused
"$kx" pose --size 96x96 --frame mouth -o "$tmp/s0.png" --subdivision 0 &&
  "$kx" pose --size 96x96 --frame mouth -o "$tmp/s1.png" && "$kx" pose --size 96x96 --frame mouth -o "$tmp/s2.png" --subdivision 2 &&
  ! cmp -s "$tmp/s0.png" "$tmp/s1.png" && ! cmp -s "$tmp/s1.png" "$tmp/s2.png"
check "pose --subdivision changes the surface drawn" $?
expect_exit "pose bad subdivision" 2 "--subdivision must be" -- "$kx" pose --subdivision 5 -o "$tmp/x.png"
expect_exit "pose bad background" 2 "--background" -- "$kx" pose --background red -o "$tmp/x.png"
"$kx" pose --background '#ffffff' --size 64x64 -o "$tmp/white.png"
check "pose --background" $?
"$kx" pose jaw_open=0.4 lip_protrude=1 --size 64x64 -o "$tmp/posed.png"
check "pose with controls" $?
"$kx" pose jaw_open=1.5 --size 32x32 -o "$tmp/clamped.png" 2>"$tmp/err"
grep -q "clamped" "$tmp/err"
check "out-of-range controls are clamped with a warning" $?
expect_exit "pose bad value" 2 "must be a decimal number" -- "$kx" pose jaw_open=wide -o "$tmp/x.png"
printf 'glTF-not-really' >"$tmp/bad.glb"
expect_exit "pose with a broken head" 2 "bad.glb: " -- "$kx" pose --head "$tmp/bad.glb" -o "$tmp/x.png"
[ ! -e "$tmp/x.png" ]
check "no image written on failure" $?

# Key frames: one column per syllable, front above side, labelled; deterministic.
"$kx" keyframes 中国科大 --rate 2 -o "$tmp/kf.png" 2>"$tmp/kf.err" && grep -q "4 key frames" "$tmp/kf.err" &&
  [ "$(od -An -tu1 -j16 -N8 "$tmp/kf.png" | tr -s ' ')" = " 0 0 3 192 0 0 1 149" ] &&
  "$kx" keyframes 中国科大 --rate 2 -o "$tmp/kf2.png" 2>/dev/null && cmp -s "$tmp/kf.png" "$tmp/kf2.png"
check "keyframes 中国科大: a 960x405 sheet of four columns, the same bytes twice" $?
expect_exit "keyframes without -o" 2 "needs -o" -- "$kx" keyframes 中国
expect_exit "keyframes with --view" 2 "front view above the side view" -- "$kx" keyframes 中国 --view side -o "$tmp/x.png"
# The aperture of a sentence, plotted, with the share of syllables that have their own peak.
"$kx" measure 中国科大 --plot "$tmp/ap.svg" >/dev/null 2>"$tmp/ap.err" && grep -q "<svg" "$tmp/ap.svg" &&
  grep -q "of 4 syllables with their own aperture peak" "$tmp/ap.err"
check "measure --plot: aperture track and syllable peaks" $?

"$kx" measure wu3 --rate 2 --centres >"$tmp/centres.csv" &&
  [ "$(head -1 "$tmp/centres.csv")" = "time_ms,phone,viseme,aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm,share" ] &&
  [ "$(cut -d, -f2,3 "$tmp/centres.csv" | tail -n +2 | tr '\n' ' ')" = "sil,SIL u,U sil,SIL " ] &&
  awk -F, '$2 == "u" {exit !($5 < 0.8 * 43 && $6 > 0.12 * 43 && $9 == "1.000")}' "$tmp/centres.csv"
check "measure --centres: u at 2 syll/s narrows and protrudes (LIPS.md), all of its sustained target" $?
# At the pace of speech (LIPS.md §3), with the voice's timing: every /a/ of a sentence keeps at
# least 75 % of its sustained opening, and every bilabial is pressed shut at its centre
"$kx" measure 大妈拿着八把伞，慢慢爬上山坡。 --voice espeak --centres >"$tmp/paced.csv" &&
  awk -F, '$3 == "A" { n++; if ($9 < 0.75) bad = 1 } $3 == "BPM" { b++; if ($4 > 0) bad = 1 } END { exit bad || n < 9 || b < 5 }' "$tmp/paced.csv"
check "measure --voice espeak --centres: running speech reaches its targets and seals" $?
expect_exit "measure --centres of a pose" 2 "not one pose" -- "$kx" measure jaw_open=1 --centres

# Measuring lip geometry.
"$kx" measure >"$tmp/rest.csv"
[ "$(head -1 "$tmp/rest.csv")" = "time_ms,aperture_mm,width_mm,protrusion_upper_mm,protrusion_lower_mm,jaw_mm" ]
check "measure header" $?
"$kx" measure lip_close=1 jaw_open=1 | tail -1 | awk -F, '{exit !($2 <= 0)}'
check "closure closes with the jaw open" $?
"$kx" measure jaw_open=1 | tail -1 | awk -F, '{exit !($2 > 5 && $6 > 10)}'
check "the jaw opens the mouth" $?
"$kx" controls | grep -q "^lip_close"; check "controls lists the schema" $?

# The main job: a sentence in, a video out (one frame per curves row: no voice, whose timing
# curves does not follow), the same bytes twice.
"$kx" say 八宝粥 -o "$tmp/say.mp4" --size 160x120 --voice none 2>"$tmp/say.err" &&
  [ "$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height,codec_name \
      -of csv=p=0 "$tmp/say.mp4")" = "h264,160,120,$(("$("$kx" curves 八宝粥 | wc -l)" - 1))" ] &&
  grep -q "say.mp4: .* frames at 30 fps" "$tmp/say.err"
check "say: an H.264 video with a frame per curves row" $?
# Speech: espeak-ng's voice through the helper, as long as the video; none with --voice none;
# a silent video only when kouxing was installed without the helper; a voice that fails: exit 4.
streams() { ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$1" | tr '\n' ' '; }
"$kx" say 中国科大 -o "$tmp/voiced.mp4" --size 160x120 2>/dev/null && [ "$(streams "$tmp/voiced.mp4")" = "h264 aac " ] &&
  video=$(ffprobe -v error -select_streams v -show_entries stream=duration -of csv=p=0 "$tmp/voiced.mp4") &&
  audio=$(ffprobe -v error -select_streams a -show_entries stream=duration -of csv=p=0 "$tmp/voiced.mp4") &&
  awk -v v="$video" -v a="$audio" 'BEGIN { d = v - a; exit !(d < 0.05 && d > -0.05) }'
check "say: H.264 and AAC, the audio as long as the video" $?
"$kx" say 中国科大 -o "$tmp/voiced2.mp4" --size 160x120 2>/dev/null && cmp -s "$tmp/voiced.mp4" "$tmp/voiced2.mp4"
check "say with speech is deterministic" $?
"$kx" say 中国科大 -o "$tmp/mute.mp4" --size 160x120 --voice none 2>/dev/null && [ "$(streams "$tmp/mute.mp4")" = "h264 " ]
check "say --voice none: no audio" $?
# Sentences whose clauses made espeak-ng send a word event with no sound (once counted as a
# syllable: the video came out silent).
for text in 然后回家吃饭，晚上看书 今天天气很好，我们一起去公园散步吧。然后回家吃饭，晚上看书，写一封长信给远方的朋友。; do
  "$kx" say "$text" -o "$tmp/clauses.mp4" --size 96x64 2>"$tmp/clauses.err" &&
    [ "$(streams "$tmp/clauses.mp4")" = "h264 aac " ] && ! grep -q warning "$tmp/clauses.err"
  check "say $text: spoken, with an audio stream" $?
done
# kouxing installed without the helper: the executable alone in a folder, its data elsewhere
mkdir -p "$tmp/alone" && cp "$kx" "$tmp/alone/kouxing"
KOUXING_DATA=$(dirname "$kx")/assets "$tmp/alone/kouxing" say 中国科大 -o "$tmp/nohelper.mp4" --size 160x120 2>"$tmp/nohelper.err" &&
  [ "$(streams "$tmp/nohelper.mp4")" = "h264 " ] && [ "$(grep -c "warning: no speech" "$tmp/nohelper.err")" = 1 ]
check "say installed without the speech helper: a silent video, one warning, exit 0" $?
expect_exit "phones --voice espeak installed without the helper" 2 "no speech helper" -- \
  env KOUXING_DATA="$(dirname "$kx")/assets" "$tmp/alone/kouxing" phones 中国 --voice espeak
expect_exit "say with KOUXING_SPEAK naming no program" 4 "KOUXING_SPEAK names /nonexistent" -- \
  env KOUXING_SPEAK=/nonexistent "$kx" say 中国 -o "$tmp/misconfigured.mp4"
[ ! -e "$tmp/misconfigured.mp4" ]
check "a failed voice leaves no video" $?
# A broken voice: a helper that speaks only the first syllable, and one that fails
printf '#!/bin/sh\ncat >/dev/null\nprintf "kouxing-speak 1\\nrate 22050\\nevent 0 word 1\\nevent 5 phoneme ts.\\nevent 80 phoneme ong\\nevent 200 phoneme _|\\nevent 200 end -\\nsamples 0\\n"\n' >"$tmp/mumble"
printf '#!/bin/sh\necho "espeak-ng fell over" >&2\nexit 2\n' >"$tmp/broken"
chmod +x "$tmp/mumble" "$tmp/broken"
expect_exit "say: a voice that stops after one syllable" 4 "<text>:1:2: the voice failed: the voice did not speak 3 of the text's 4 syllables (from '国', read guo2)" -- \
  env KOUXING_SPEAK="$tmp/mumble" "$kx" say 中国科大 -o "$tmp/x.mp4"
expect_exit "phones --voice espeak: a voice that fails" 4 "the voice failed: espeak-ng fell over" -- \
  env KOUXING_SPEAK="$tmp/broken" "$kx" phones 中国 --voice espeak
"$kx" say 中国 --voice none -o "$tmp/none.mp4" --size 96x64 2>"$tmp/none.err" && ! grep -q warning "$tmp/none.err"
check "say --voice none: silent without a word" $?
[ "$("$kx" phones 中国科大 --voice espeak | sed -n 3p | cut -f1)" != "$("$kx" phones 中国科大 | sed -n 3p | cut -f1)" ] &&
  "$kx" phones 中国科大 --voice espeak --format textgrid | grep -q 'name = "phones"'
check "phones --voice espeak: the phones as espeak-ng speaks them, also as a TextGrid" $?
expect_exit "say bad voice" 2 "--voice must be" -- "$kx" say 中国 --voice robot -o "$tmp/x.mp4"
expect_exit "say: a voice variant espeak-ng lacks" 2 "espeak-ng has no voice 'cmn-latn-pinyin+nope'" -- "$kx" say 中国 --voice espeak+nope -o "$tmp/x.mp4"
expect_exit "say: a pitch out of range" 2 "--pitch must be" -- "$kx" say 中国 --pitch 101 -o "$tmp/x.mp4"
# The voice as an option: a variant and a pitch, written in the video's metadata; --rate sets its pace
"$kx" say 然后回家吃饭 --voice espeak+f2 --pitch 70 -o "$tmp/f2.mp4" --size 96x64 2>/dev/null &&
  ffprobe -v error -show_entries format_tags=comment -of default=nw=1:nk=1 "$tmp/f2.mp4" | grep -qx "kouxing voice: espeak-ng cmn-latn-pinyin+f2, pitch 70" &&
  ffprobe -v error -show_entries format_tags=comment -of default=nw=1:nk=1 "$tmp/voiced.mp4" | grep -qx "kouxing voice: espeak-ng cmn-latn-pinyin"
check "say --voice espeak+f2 --pitch 70: the voice named in the MP4" $?
slow=$("$kx" phones 然后回家吃饭，晚上看书 --voice espeak --rate 2 | tail -1 | cut -f2)
fast=$("$kx" phones 然后回家吃饭，晚上看书 --voice espeak --rate 6 | tail -1 | cut -f2)
# 10 syllables and a comma's pause, 200 + 300 ms of silence around them: about 5.5 s and 2.4 s
[ "$slow" -gt 4500 ] && [ "$slow" -lt 7000 ] && [ "$fast" -gt 1800 ] && [ "$fast" -lt 3000 ]
check "phones --voice espeak --rate: the voice's pace follows (2 syll/s: $slow ms, 6: $fast ms)" $?
"$kx" say 中国科大 -o "$tmp/spoken.mp4" --size 96x64 --textgrid-out "$tmp/spoken.TextGrid" 2>/dev/null &&
  "$kx" phones 中国科大 --voice espeak --format textgrid | cmp -s - "$tmp/spoken.TextGrid"
check "say --textgrid-out: what was spoken, as phones --voice espeak times it" $?
# --wav: the speech alone; --audio with its alignment: a speaker's recording drives the face
"$kx" say 中国科大 -o "$tmp/v.mp4" --wav "$tmp/v.wav" --size 160x120 2>/dev/null &&
  "$kx" phones 中国科大 --voice espeak --format textgrid -o "$tmp/v.TextGrid" &&
  "$kx" say --audio "$tmp/v.wav" --textgrid "$tmp/v.TextGrid" -o "$tmp/rec.mp4" --size 160x120 2>/dev/null &&
  [ "$(streams "$tmp/rec.mp4")" = "h264 aac " ] && [ "$(head -c 4 "$tmp/v.wav")" = RIFF ]
check "say --wav writes the speech; --audio with --textgrid muxes a recording" $?
"$kx" say 中国科大 --audio "$tmp/v.wav" -o "$tmp/rec2.mp4" --size 160x120 --textgrid-out "$tmp/rec2.TextGrid" 2>"$tmp/rec2.err" &&
  grep -q "aligned to the text by warping the voice's reading onto it" "$tmp/rec2.err" && grep -q "approximate" "$tmp/rec2.err" &&
  [ "$(streams "$tmp/rec2.mp4")" = "h264 aac " ]
check "say --audio with text alone: warped onto the recording, and says it is approximate" $?
# The recording was the voice itself, placed after the lead: the warped phones are the voice's
"$kx" phones 中国科大 --voice espeak --format syllables >"$tmp/voice.syl" &&
  "$kx" phones --textgrid "$tmp/rec2.TextGrid" --format syllables >"$tmp/warped.syl" &&
  paste "$tmp/voice.syl" "$tmp/warped.syl" | awk -F'\t' 'NR > 1 { d = $2 - $5; if (d < -30 || d > 30) bad = 1 } END { exit bad }'
check "say --audio: the warped syllables last as the voice's (within 30 ms)" $?
KOUXING_DATA=$(dirname "$kx")/assets "$tmp/alone/kouxing" say 中国科大 --audio "$tmp/v.wav" -o "$tmp/rec4.mp4" --size 96x64 2>"$tmp/rec4.err" &&
  grep -q "stretched to the recording" "$tmp/rec4.err"
check "say --audio with text alone, installed without the voice: stretched, approximate" $?
head -c 1000 "$tmp/v.wav" >"$tmp/cut.wav"
expect_exit "say --audio: a WAV cut short" 2 "cut.wav: cut short" -- "$kx" say 中国 --audio "$tmp/cut.wav" -o "$tmp/x.mp4"
echo "not audio" >"$tmp/text.wav"
expect_exit "say --audio: not audio" 2 "text.wav: not an audio file libsndfile can read" -- "$kx" say 中国 --audio "$tmp/text.wav" -o "$tmp/x.mp4"
ffmpeg -loglevel error -y -i "$tmp/v.wav" -ar 4000 "$tmp/low.wav"
expect_exit "say --audio: a rate AAC cannot take" 2 "4000 Hz" -- "$kx" say 中国 --audio "$tmp/low.wav" -o "$tmp/x.mp4"
"$kx" say 中国科大 --audio "$tmp/v.wav" --textgrid "$tmp/v.TextGrid" -o "$tmp/rec3.mp4" --size 160x120 2>/dev/null
check "say TEXT --audio --textgrid: the text and its alignment agree" $?
expect_exit "say --audio: a TextGrid of another text" 2 "not those of the text" -- "$kx" say 中国大学 --audio "$tmp/v.wav" --textgrid "$tmp/v.TextGrid" -o "$tmp/x.mp4"
"$kx" phones 中国科大科大 --voice espeak --format textgrid -o "$tmp/long.TextGrid"
expect_exit "say --audio: a TextGrid of another length" 2 "not its alignment" -- "$kx" say --audio "$tmp/v.wav" --textgrid "$tmp/long.TextGrid" -o "$tmp/x.mp4"
[ ! -e "$tmp/x.mp4" ] && [ -z "$(ls "$tmp" | grep -c 'tmp[0-9]' | grep -v '^0$')" ]
check "say: bad audio leaves no output and no partial file" $?
"$kx" say 八 -o "$tmp/timed.mp4" --size 160x120 --timings 2>"$tmp/timed.err" &&
  grep -q "x real time" "$tmp/timed.err" && grep -q "^  draw (upload, render, resolve) " "$tmp/timed.err" &&
  grep -q "^  subdivide " "$tmp/timed.err" && grep -q "^  encode " "$tmp/timed.err"
check "say --timings: the split by stage" $?
"$kx" say 八宝粥 -o "$tmp/say2.mp4" --size 160x120 --voice none 2>/dev/null && cmp -s "$tmp/say.mp4" "$tmp/say2.mp4"
check "say is deterministic" $?
"$kx" say 八 -o "$tmp/frames/" --size 96x64 --view both --fps 24 2>/dev/null &&
  [ "$(ls "$tmp/frames" | grep -c '^frame_[0-9]*\.png$')" = "$(("$("$kx" curves 八 --fps 24 | wc -l)" - 1))" ]
check "say into a folder of PNG frames" $?
expect_exit "say: odd video size" 2 "even" -- "$kx" say 八 -o "$tmp/odd.mp4" --size 161x120
expect_exit "say: no such folder" 2 "no such folder" -- "$kx" say 八 -o "$tmp/nowhere/x.mp4"
expect_exit "say: not a video name" 2 ".mp4" -- "$kx" say 八 -o "$tmp/x.avi"
[ ! -e "$tmp/odd.mp4" ] && [ ! -e "$tmp/x.avi" ] && ! ls -A "$tmp" | grep -q '^\.kouxing-'
check "say leaves no partial files" $?

# The frames drawn by worker processes (cli/frame_workers.h, say --jobs N)
# and in say's own process: the same bytes.
"$kx" say 中国科大 -o "$tmp/jobs1.mp4" --size 96x64 --jobs 1 2>/dev/null &&
  "$kx" say 中国科大 -o "$tmp/jobs3.mp4" --size 96x64 --jobs 3 2>/dev/null && cmp -s "$tmp/jobs1.mp4" "$tmp/jobs3.mp4" &&
  "$kx" say 中国科大 -o "$tmp/jobs-frames/" --size 96x64 --jobs 2 2>/dev/null &&
  "$kx" say 中国科大 -o "$tmp/jobs1-frames/" --size 96x64 --jobs 1 2>/dev/null &&
  diff -r "$tmp/jobs-frames" "$tmp/jobs1-frames" >/dev/null
check "say --jobs 3, 2 and 1: the same video bytes, the same frames" $?
expect_exit "say --jobs 0" 2 "--jobs must be a whole number from 1 to 64" -- "$kx" say 中国 -o "$tmp/x.mp4" --jobs 0
# A frame worker killed half-way: say fails (exit 2: the environment, not kouxing) and names it;
# the other worker goes with it, and no video is left.
"$kx" say "$(printf '我们在银行门口等了一会儿，然后一起去长城。%.0s' 1 2 3 4 5 6)" -o "$tmp/workerdied.mp4" --jobs 2 \
  2>"$tmp/workerdied.err" &
sayPid=$!
workers=()
for _ in $(seq 600); do
  read -ra workers <<<"$(pgrep -P $sayPid -x kouxing | tr '\n' ' ')"
  [ ${#workers[@]} = 2 ] && break
  sleep 0.1
done
kill -KILL "${workers[0]}" 2>/dev/null
wait $sayPid
rc=$?
sleep 0.2
[ ${#workers[@]} = 2 ] && [ $rc = 2 ] && grep -q "a frame worker stopped (killed by signal 9)" "$tmp/workerdied.err" &&
  [ ! -e "$tmp/workerdied.mp4" ] && ! ls -A "$tmp" | grep -q '^\.kouxing-' && ! kill -0 "${workers[1]}" 2>/dev/null
check "say: a frame worker killed half-way: exit 2 (not kouxing's fault), named, no video, no worker left" $?

# Stopped half-way (kill, Ctrl-C), say leaves nothing behind.
"$kx" say "$(printf '我们在银行门口等了一会儿，然后一起去长城。%.0s' 1 2 3 4 5 6)" -o "$tmp/stopped.mp4" 2>/dev/null &
sayPid=$!
# the output's temporary (cli/output.cpp: .kouxing-XXXXXX beside it) shows the video has begun
for _ in $(seq 100); do ls -A "$tmp" | grep -q '^\.kouxing-' && break; sleep 0.1; done
kill -TERM $sayPid 2>/dev/null
wait $sayPid
[ $? = 143 ] && ! ls "$tmp"/stopped.mp4* >/dev/null 2>&1 && ! ls -A "$tmp" | grep -q '^\.kouxing-'
check "say stopped half-way leaves no partial video" $?

# A megabyte of text (about 20 hours of speech): refused at once, before any sampling, with
# the limit named; 30 kB (about 40 minutes) gives a full track.
yes '我们在银行门口等了一会儿，然后一起去长城。' | head -c 1000000 >"$tmp/big.txt"
expect_exit "1 MB of text is over the hour" 2 "at most 60 minutes in one run" -- "$kx" curves - -o "$tmp/big.csv" <"$tmp/big.txt"
[ ! -e "$tmp/big.csv" ]
check "1 MB of text: no output" $?
head -c 30000 "$tmp/big.txt" >"$tmp/mid.txt"
"$kx" phones - <"$tmp/mid.txt" >"$tmp/big.tsv" 2>"$tmp/big.err"
rc=$?
[ $rc = 0 ] && [ "$(wc -l <"$tmp/big.tsv")" -gt 15000 ]
check "30 kB of text" $?

echo "$pass passed, $fail failed"
[ "$fail" = 0 ]
