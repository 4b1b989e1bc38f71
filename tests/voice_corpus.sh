#!/usr/bin/env bash
# The voice speaks every sentence: COUNT sentences of Debian's fortunes-zh (prose with its
# punctuation, digits and Latin words; verse; a quarter in traditional characters; made by
# tests/corpus_sentences.cpp at test time) are each spoken by espeak-ng and aligned to kouxing's
# syllables through `phones --voice espeak`, and SAYS of them through `say`, each video with an
# audio stream. Any sentence that fails is listed with what kouxing said.
#   voice_corpus.sh KOUXING CORPUS_SENTENCES FORTUNES_DIR COUNT SAYS
set -u
kx=$1 corpus=$2 fortunes=$3 count=$4 says=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$corpus" "$fortunes" "$count" >"$tmp/sentences" || exit 1

speak_share() {  # speak_share K: the sentences whose line number is K modulo 2
  local n=0 line
  while IFS= read -r line; do
    n=$((n + 1))
    [ $((n % 2)) = "$1" ] || continue
    if ! "$kx" phones --voice espeak -- "$line" >/dev/null 2>"$tmp/err.$1"; then
      echo "FAIL: sentence $n: $line: $(grep -v warning "$tmp/err.$1" | head -1)"
    elif grep -q "note: the voice did not sound" "$tmp/err.$1"; then
      echo "$line: $(grep "note: the voice" "$tmp/err.$1")" >>"$tmp/merged.$1"
    fi
  done <"$tmp/sentences"
}
speak_share 0 >"$tmp/fail.0" &
speak_share 1 >"$tmp/fail.1"
wait
cat "$tmp/fail.0" "$tmp/fail.1"
failed=$(cat "$tmp/fail.0" "$tmp/fail.1" | wc -l)
touch "$tmp/merged.0" "$tmp/merged.1"
merged=$(cat "$tmp/merged.0" "$tmp/merged.1" | wc -l)
head -5 "$tmp/merged.0"
echo "voice corpus: $((count - failed)) of $count sentences spoken and aligned, $failed failed;" \
  "in $merged the voice ran syllables together (aligned locally)"

silent=0
n=0
while IFS= read -r line && [ "$n" -lt "$says" ]; do
  n=$((n + 1))
  if ! "$kx" say -o "$tmp/say.mp4" --size 96x64 -- "$line" 2>"$tmp/say.err" ||
    [ "$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$tmp/say.mp4" | tr '\n' ' ')" != "h264 aac " ]; then
    echo "FAIL: say $line: streams '$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$tmp/say.mp4" 2>&1 | tr '\n' ' ')'; it said:"
    sed 's/^/  /' "$tmp/say.err"
    silent=$((silent + 1))
  fi
done < <([ "$says" -gt 0 ] && awk -v k="$count" -v s="$says" 'NR % int(k / s) == 1' "$tmp/sentences")
echo "voice corpus: $((n - silent)) of $n videos with speech"
echo "$((count - failed + n - silent)) passed, $((failed + silent)) failed"
[ "$failed" = 0 ] && [ "$silent" = 0 ]
