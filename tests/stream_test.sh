#!/usr/bin/env bash
# The streaming API hands over what the whole-file run writes (issue 21): the frames and audio of
# Engine::stream (tests/stream_dump.cpp) equal, byte for byte, the PNG frames and the WAV of
# `kouxing say` for the same sentence and options, and Engine::say's MP4 is `kouxing say`'s.
#   stream_test.sh KOUXING STREAM_DUMP
set -euo pipefail
kouxing=$1 dump=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
text="八百标兵奔北坡，炮兵并排北边跑。"
"$dump" "$text" "$tmp" 4.5 >"$tmp/dump.out"
cat "$tmp/dump.out"
opts=(--rate 4.5 --size 320x240 --frame mouth)
"$kouxing" say "$text" "${opts[@]}" -o "$tmp/frames/" --wav "$tmp/say.wav" 2>/dev/null
"$kouxing" say "$text" "${opts[@]}" -o "$tmp/cli.mp4" 2>/dev/null
ffmpeg -v error -i "$tmp/frames/frame_%05d.png" -f rawvideo -pix_fmt rgba "$tmp/cli.rgba"
ffmpeg -v error -i "$tmp/say.wav" -f s16le -acodec pcm_s16le "$tmp/cli.s16"
frames=$(ls "$tmp/frames" | wc -l)
grep -q "^$frames frames 30 fps 22050 Hz" "$tmp/dump.out" || { echo "FAIL: the stream's shape is not $frames frames"; exit 1; }
[ -s "$tmp/cli.s16" ] || { echo "FAIL: no audio"; exit 1; }
cmp "$tmp/frames.rgba" "$tmp/cli.rgba" || { echo "FAIL: the streamed frames differ from say's"; exit 1; }
cmp "$tmp/audio.s16" "$tmp/cli.s16" || { echo "FAIL: the streamed audio differs from say's WAV"; exit 1; }
cmp "$tmp/say.mp4" "$tmp/cli.mp4" || { echo "FAIL: Engine::say's MP4 differs from kouxing say's"; exit 1; }
echo "stream: $frames frames and $(($(stat -c %s "$tmp/cli.s16") / 2)) samples as say writes them; the MP4s identical"
