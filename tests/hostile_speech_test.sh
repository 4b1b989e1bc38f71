#!/usr/bin/env bash
# Hostile helpers, recordings and alignments (issue 20): each row of the issue's table as a case
# that asserts the exit status, the message, the time taken and what is left behind (files,
# processes). Crafted helpers are small shell scripts; crafted recordings are made by the
# test helper craft-audio (tests/craft_audio.cpp).
#   hostile_speech_test.sh KOUXING CRAFT_AUDIO SOURCE_DIR
kx=$1
craft=$2
src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
grep_mode=-F
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# within SECONDS NAME -- command…: the command ends (any status) within SECONDS
within() {
  local limit=$1 name=$2 start end
  shift 3
  start=$(date +%s%N)
  timeout $((limit * 3)) "$@" >/dev/null 2>&1
  end=$(date +%s%N)
  [ $(((end - start) / 1000000)) -le $((limit * 1000)) ]
  check "$name: ends within $limit s ($(((end - start) / 1000000)) ms)" $?
}
gone() {  # gone PID: no such process, or only its zombie (ended, left for init to reap)
  [ ! -e "/proc/$1" ] || grep -q '^[0-9]* (.*) Z' "/proc/$1/stat" 2>/dev/null
}

# -- helpers that misbehave (rows 2, 3, 5, 6): each ends within its deadline ------------------
export KOUXING_SPEAK_TIMEOUT=2
printf '#!/bin/sh\nsleep 600\n' >"$tmp/silent"
printf '#!/bin/sh\ncat >/dev/null\nsleep 600\n' >"$tmp/reads-and-sleeps"
printf '#!/bin/sh\ncat >/dev/null\nsleep 600 &\necho $! >"%s/grandchild.pid"\nexit 0\n' "$tmp" >"$tmp/leaves-a-child"
printf '#!/bin/sh\ncat >/dev/null\nhead -c 300000 /dev/zero | tr "\\\\0" x >&2\nprintf "kouxing-speak 1\\nrate 22050\\nevent 0 end -\\nsamples 0\\n"\n' >"$tmp/floods-stderr"
printf '#!/bin/sh\ncat >/dev/null\nprintf "kouxing-speak 1\\nrate 22050\\nevent 0 end -\\nsamples 4000000000\\n"\nexec cat /dev/zero\n' >"$tmp/announces-hours"
printf '#!/bin/sh\ncat >/dev/null\nprintf "kouxing-speak 1\\nrate 22050\\nevent 0 end -\\nsamples 10\\n"\nexec cat /dev/zero\n' >"$tmp/writes-too-much"
printf '#!/bin/sh\necho $$ >"%s/helper.pid"\ncat >/dev/null\nsleep 600\n' "$tmp" >"$tmp/records-its-pid"
chmod +x "$tmp"/silent "$tmp"/reads-and-sleeps "$tmp"/leaves-a-child "$tmp"/floods-stderr "$tmp"/announces-hours \
  "$tmp"/writes-too-much "$tmp"/records-its-pid

expect_exit "a helper that never answers" 4 "the voice failed: the speech helper: $tmp/silent did not finish within 2.0 s (ended)" -- \
  env KOUXING_SPEAK="$tmp/silent" "$kx" phones 中国 --voice espeak
within 5 "a helper that never answers" -- env KOUXING_SPEAK="$tmp/silent" "$kx" phones 中国 --voice espeak
expect_exit "a helper that reads its input and sleeps" 4 "did not finish within 2.0 s (ended)" -- \
  env KOUXING_SPEAK="$tmp/reads-and-sleeps" "$kx" say 中国 -o "$tmp/x.mp4"
[ ! -e "$tmp/x.mp4" ]
check "a helper that sleeps: no video" $?
within 5 "a helper that leaves a child holding its output" -- \
  env KOUXING_SPEAK="$tmp/leaves-a-child" "$kx" phones 中国 --voice espeak
expect_exit "a helper that leaves a child: its output is not speech" 4 "the helper's output ends before its header" -- \
  env KOUXING_SPEAK="$tmp/leaves-a-child" "$kx" phones 中国 --voice espeak
sleep 0.2
gone "$(cat "$tmp/grandchild.pid")"
check "the helper's child is ended with it" $?
expect_exit "a helper that floods its standard error (300 kB)" 4 "the voice failed: the voice made no sound" -- \
  env KOUXING_SPEAK="$tmp/floods-stderr" "$kx" phones 中国 --voice espeak
within 5 "a helper that floods its standard error" -- env KOUXING_SPEAK="$tmp/floods-stderr" "$kx" phones 中国 --voice espeak
expect_exit "a helper announcing 4·10⁹ samples" 4 "samples at 22050 Hz: more than the hour of speech kouxing takes (ended)" -- \
  env KOUXING_SPEAK="$tmp/announces-hours" "$kx" phones 中国 --voice espeak
within 5 "a helper announcing 4·10⁹ samples" -- env KOUXING_SPEAK="$tmp/announces-hours" "$kx" phones 中国 --voice espeak
expect_exit "a helper writing more than it announced" 4 "wrote more than its header announced" -- \
  env KOUXING_SPEAK="$tmp/writes-too-much" "$kx" phones 中国 --voice espeak
expect_exit "KOUXING_SPEAK_TIMEOUT in hexadecimal" 4 "KOUXING_SPEAK_TIMEOUT must be a number of seconds above 0 (it is '0x10')" -- \
  env KOUXING_SPEAK_TIMEOUT=0x10 "$kx" phones 中国 --voice espeak
# SIGTERM, SIGINT and SIGHUP to kouxing alone while the helper speaks: kouxing ends with the
# signal, the helper (its PID recorded by itself) with it, and no temporary file is left. After
# SIGKILL, which kouxing cannot catch, the helper ends itself (PR_SET_PDEATHSIG).
for signal in TERM INT HUP KILL; do
  rm -f "$tmp/helper.pid"
  mkdir -p "$tmp/sig-$signal"
  KOUXING_SPEAK_TIMEOUT=60 KOUXING_SPEAK="$tmp/records-its-pid" "$kx" say 中国 -o "$tmp/sig-$signal/v.mp4" 2>/dev/null &
  pid=$!
  for _ in $(seq 100); do [ -s "$tmp/helper.pid" ] && break; sleep 0.05; done
  helper=$(cat "$tmp/helper.pid" 2>/dev/null)
  kill -"$signal" "$pid"
  wait "$pid" 2>/dev/null
  rc=$?
  sleep 0.2
  [ -n "$helper" ] && gone "$helper" && [ "$rc" -ge 128 ] && [ ! -e "$tmp/sig-$signal/v.mp4" ] &&
    { [ "$signal" = KILL ] || [ -z "$(ls -A "$tmp/sig-$signal")" ]; }
  check "SIG$signal to kouxing while the helper speaks: exit $rc, helper $helper ended, nothing left" $?
done
unset KOUXING_SPEAK_TIMEOUT

# -- recordings are checked before any work (rows 4, 7, 8, 13) ---------------------------------
mkdir -p "$tmp/rec"
"$craft" "$tmp/rec" || { echo "FAIL: craft-audio"; exit 1; }
mkfifo "$tmp/rec/fifo"
expect_exit "--audio naming a FIFO" 2 "$tmp/rec/fifo: a FIFO, not an audio file (a recording must be a regular file)" -- \
  timeout 20 "$kx" say 中国 --audio "$tmp/rec/fifo" -o "$tmp/rec/x.mp4"
within 5 "--audio naming a FIFO" -- "$kx" say 中国 --audio "$tmp/rec/fifo" -o "$tmp/rec/x.mp4"
expect_exit "--audio naming a folder" 2 "$tmp/rec: a folder, not an audio file" -- "$kx" say 中国 --audio "$tmp/rec" -o "$tmp/rec/x.mp4"
expect_exit "--audio naming a device" 2 "/dev/null: a character device, not an audio file" -- \
  "$kx" say 中国 --audio /dev/null -o "$tmp/rec/x.mp4"
expect_exit "a recording of 0 ms" 2 "empty.wav: only 0 ms long: too short to hold speech (at least 100 ms)" -- \
  "$kx" say 中国 --audio "$tmp/rec/empty.wav" -o "$tmp/rec/x.mp4"
expect_exit "a recording of 1 ms" 2 "one-ms.wav: only 0 ms long: too short to hold speech" -- \
  "$kx" say 中国 --audio "$tmp/rec/one-ms.wav" -o "$tmp/rec/x.mp4"
expect_exit "a recording of 1 h 1 s at 8 kHz" 2 "hour-and-a-second.wav: 1 h 0 min 1 s long; kouxing takes at most 60 minutes" -- \
  "$kx" say 中国 --audio "$tmp/rec/hour-and-a-second.wav" -o "$tmp/rec/x.mp4"
expect_exit "a recording of 2 h at 8 kHz" 2 "two-hours.wav: 2 h 0 min 0 s long" -- \
  "$kx" say 中国 --audio "$tmp/rec/two-hours.wav" -o "$tmp/rec/x.mp4"
expect_exit "a WAV with sample rate 0" 2 "rate-zero.wav: its header does not describe audio" -- \
  "$kx" say 中国 --audio "$tmp/rec/rate-zero.wav" -o "$tmp/rec/x.mp4"
[ ! -e "$tmp/rec/x.mp4" ] && [ -z "$(find "$tmp/rec" -name '.kouxing-*')" ]
check "refused recordings: no video, no temporaries" $?

# -- alignments: every label a known phone or pause, tiers that agree and hold phones (rows 1, 14)
grid() {  # grid LABEL: zhong1 guo2 with LABEL as zhong1's vowel
  printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n1\n<exists>\n2\n"IntervalTier"\n"syllables"\n0\n1\n4\n0\n0.2\n""\n0.2\n0.5\n"zhong1"\n0.5\n0.8\n"guo2"\n0.8\n1\n""\n"IntervalTier"\n"phones"\n0\n1\n8\n0\n0.2\n""\n0.2\n0.3\n"ʈʂ"\n0.3\n0.4\n"%s"\n0.4\n0.5\n"ŋ"\n0.5\n0.6\n"k"\n0.6\n0.7\n"w"\n0.7\n0.8\n"o"\n0.8\n1\n""\n' "$1"
}
mkdir -p "$tmp/tg"
grid ʊ >"$tmp/tg/good.TextGrid"
grid x >"$tmp/tg/x.TextGrid"
grid '""' >"$tmp/tg/quote.TextGrid"
grid ʘ >"$tmp/tg/click.TextGrid"
grid "$(printf 'a\001b')" >"$tmp/tg/control.TextGrid"  # (a NUL: tests/frontend_io_test.cpp)
"$kx" phones --textgrid "$tmp/tg/good.TextGrid" >/dev/null
check "a TextGrid of known labels whose tiers agree is read" $?
expect_exit "a phone the syllables tier does not have (x in zhong1)" 2 \
  "x.TextGrid:16:1: the syllables tier says 'zhong1' (ʈʂ ʊ ŋ) where the phones tier has ʈʂ x ŋ (200–500 ms)" -- \
  "$kx" phones --textgrid "$tmp/tg/x.TextGrid"
expect_exit 'a label "' 2 "quote.TextGrid:36:1: unknown phone label '\"'" -- "$kx" phones --textgrid "$tmp/tg/quote.TextGrid"
expect_exit "a label ʘ" 2 "click.TextGrid:36:1: unknown phone label 'ʘ'" -- "$kx" say --textgrid "$tmp/tg/click.TextGrid" -o "$tmp/tg/x.mp4"
expect_exit "a label with a control character" 2 "control.TextGrid:36:1: unknown phone label 'a\x01b'" -- \
  "$kx" phones --textgrid "$tmp/tg/control.TextGrid"
printf 'File type = "ooTextFile"\nObject class = "TextGrid"\n\n0\n1\n<exists>\n1\n"IntervalTier"\n"phones"\n0\n1\n1\n0\n1\n""\n' >"$tmp/tg/empty.TextGrid"
expect_exit "an empty phones tier" 2 "empty.TextGrid:1:1: the phones tier 'phones' has no phone" -- \
  "$kx" say --textgrid "$tmp/tg/empty.TextGrid" -o "$tmp/tg/x.mp4"
printf '\377\376F\000i\000l\000e\000 ' >"$tmp/tg/odd.TextGrid"
expect_exit "an odd-length UTF-16 TextGrid" 2 "odd.TextGrid:1:1: invalid UTF-16 (an odd number of bytes" -- \
  "$kx" phones --textgrid "$tmp/tg/odd.TextGrid"
[ ! -e "$tmp/tg/x.mp4" ]
check "refused TextGrids: no video" $?

echo "hostile speech: $pass passed, $fail failed"
[ "$fail" = 0 ]
