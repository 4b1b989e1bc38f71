#!/usr/bin/env bash
# Sync on the picture: four sentences of running speech (47 b and p) spoken by espeak-ng and
# rendered by `kouxing say` as the mouth close-up seen from the front, at 30 and at 60 fps; for
# every stop, frame-sync (tests/frame_sync.cpp) finds the burst in the MP4's sound and the moment
# the drawn lips part in its decoded frames. Every release must lie within −20…+30 ms of its
# burst, and each frame rate must measure at least 40 stops. The listing of every stop is left
# in LISTING (default: frame-sync.txt in the working directory).
#   frame_sync.sh KOUXING FRAME_SYNC DURATIONS.yaml [LISTING]
set -u
kx=$1 measure=$2 durations=$3 listing=${4:-frame-sync.txt}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! "$kx" phones --voice espeak 八 >/dev/null 2>&1; then
  echo "frame sync: no voice (kouxing was built without the helper kouxing-speak); skipped"
  exit 77
fi
sentences=(
  "爸爸不怕麻烦，每天帮妈妈搬东西，朋友们都夸他是个好宝宝，别人碰到困难他也马上帮忙。"
  "大妈拿着八把伞，慢慢爬上山坡。"
  "北边的白色宝塔旁边，跑步的伯伯抱着一包苹果，爬上半坡，把瓶子放在盆里。"
  "表哥背着书包，跑遍北边的旧报摊，买不到半本漫画。"
)
: >"$listing"
status=0
for fps in 30 60; do
  stops=0
  for i in "${!sentences[@]}"; do
    video=$tmp/s$i-$fps.mp4 grid=$tmp/s$i-$fps.TextGrid
    if ! "$kx" say "${sentences[$i]}" -o "$video" --fps "$fps" --frame mouth --view front --still \
      --textgrid-out "$grid" 2>"$tmp/err"; then
      echo "FAIL: say ${sentences[$i]} at $fps fps: $(cat "$tmp/err")"
      status=1
      continue
    fi
    if ! "$measure" "$video" "$grid" "$durations" >"$tmp/out" 2>&1; then
      grep -v "^#" "$tmp/out" | grep -E "outside|never|no burst|frame-sync:" | sed "s/^/FAIL: $fps fps: /"
      status=1
    fi
    { echo "# ${sentences[$i]}"; cat "$tmp/out"; } >>"$listing"
    stops=$((stops + $(grep -cv "^#" "$tmp/out")))
  done
  echo "frame sync at $fps fps: $stops stops"
  [ "$stops" -ge 40 ] || { echo "FAIL: only $stops stops at $fps fps"; status=1; }
done
# the range of offsets per frame rate, from the listing (one block per sentence and rate)
awk '/ fps, /{fps=$6} !/^#/{print fps, $5}' "$listing" | sort -k1,1n -k2g |
  awk '{if(!($1 in lo)) lo[$1]=$2; hi[$1]=$2; n[$1]++} END{for(k in n) printf "  %s fps: %d releases, %+.1f … %+.1f ms after the burst\n", k, n[k], lo[k], hi[k]}'
exit $status
