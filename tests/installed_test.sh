#!/usr/bin/env bash
# The installed package as its users meet it (issue 21): `cmake --install` into a fresh prefix;
# examples/ configured and built against it with find_package(kouxing) in a build folder of its
# own, run with nothing of the build tree in reach, writing a PNG of a posed head and an MP4 with
# speech; a program built with pkg-config's flags alone; and the Python module imported from the
# prefix, its curves equal to the installed `kouxing curves` to the last printed digit.
#   installed_test.sh BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
build=$1 source=$2 python=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
unset KOUXING_DATA KOUXING_SPEAK
export PATH=/usr/bin:/bin  # the installed programs by their paths; ffmpeg from the system
fail() { echo "FAIL: $*"; exit 1; }
for f in bin/kouxing include/kouxing/kouxing.h include/kouxing/error.h include/kouxing/version.h \
  lib/cmake/kouxing/kouxingConfig.cmake lib/pkgconfig/kouxing.pc share/kouxing/visemes.yaml \
  share/kouxing/lexicon.bin share/kouxing/head.glb share/kouxing/head.rig.yaml; do
  [ -e "$prefix/$f" ] || fail "the installation lacks $f"
done
ls "$prefix"/lib/libkouxing.so* >/dev/null || fail "no libkouxing.so"

# 1. the example, built against the installed package alone
cmake -S "$source/examples" -B "$tmp/examples" -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; fail "examples/ does not configure against the installed package"; }
cmake --build "$tmp/examples" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "examples/ does not build"; }
mkdir "$tmp/out"
(cd "$tmp/out" && "$tmp/examples/hello" "中国科大" "$tmp/out") >"$tmp/hello.log" 2>&1 ||
  { cat "$tmp/hello.log"; fail "hello failed"; }
cat "$tmp/hello.log"
[ "$(head -c 8 "$tmp/out/hello.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "hello.png is not a PNG"
streams=$(ffprobe -v error -show_entries stream=codec_type -of csv=p=0 "$tmp/out/hello.mp4" | sort | tr '\n' ' ')
[ "$streams" = "audio video " ] || fail "hello.mp4 has streams '$streams', not audio and video"
! ldd "$tmp/examples/hello" | grep -q "$build" || fail "hello links something in the build tree"

# 2. pkg-config's flags alone
cat >"$tmp/pc.cpp" <<'CPP'
#include <kouxing/kouxing.h>
#include <cstdio>
int main() {
  const kouxing::Assets assets;
  std::printf("%s %zu\n", kouxing::version().c_str(), kouxing::curves(assets, "你好").frames());
}
CPP
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs kouxing)
g++ "$tmp/pc.cpp" -o "$tmp/pc" $flags -Wl,-rpath,"$prefix/lib" || fail "a program does not build with pkg-config's flags"
out=$("$tmp/pc")
[ "${out%% *}" = "$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --modversion kouxing)" ] || fail "version '$out'"
echo "pkg-config: $out"

# 3. Python, from the prefix
if [ -n "$python" ]; then
  site=$(ls -d "$prefix"/lib/python3*/dist-packages 2>/dev/null | head -1)
  [ -n "$site" ] || fail "no Python module installed"
  shape=$(cd "$tmp" && PYTHONPATH=$site "$python" -c "import kouxing; print(kouxing.curves('中国科大').shape)")
  echo "python: kouxing.curves('中国科大').shape = $shape"
  "$prefix/bin/kouxing" curves 中国科大 -o "$tmp/curves.csv"
  "$prefix/bin/kouxing" curves 中国科大 --still -o "$tmp/still.csv"
  "$prefix/bin/kouxing" curves 中国科大 --seed 7 -o "$tmp/seed7.csv"
  "$prefix/bin/kouxing" phones 一起你好 -o "$tmp/phones.tsv"
  (cd "$tmp" && PYTHONPATH=$site "$python" - "$tmp/curves.csv" "$tmp/still.csv" "$tmp/seed7.csv" "$tmp/phones.tsv") <<'PY' || fail "Python's curves or phones differ from kouxing's"
import sys, numpy as np, kouxing
def printed(path):
    rows = [line.strip().split(",") for line in open(path, encoding="utf-8")]
    return np.array([[np.float32(v) for v in r[1:]] for r in rows[1:]], dtype=np.float32)
rows = [line.strip().split(",") for line in open(sys.argv[1], encoding="utf-8")]
names, body = rows[0], rows[1:]
cli = np.array([[np.float32(v) for v in r[1:]] for r in body], dtype=np.float32)
times = np.array([int(r[0]) for r in body])
c = kouxing.curves("中国科大")
assert names[1:] == c.names, (names[1:], c.names)
assert c.shape == cli.shape, (c.shape, cli.shape)
assert (np.asarray(c.times_ms) == times).all()
# every printed value reads back as the module's float32: equal to its last printed digit
assert np.array_equal(np.asarray(c), cli), np.abs(np.asarray(c) - cli).max()
assert np.array_equal(c["jaw_open"], cli[:, 0])
# the face beyond speech: still as --still (speech's columns only), another seed as --seed
still = kouxing.curves("中国科大", still=True)
assert np.array_equal(np.asarray(still)[:, : printed(sys.argv[2]).shape[1]], printed(sys.argv[2]))
assert not np.asarray(still)[:, printed(sys.argv[2]).shape[1]:].any()
assert np.array_equal(np.asarray(kouxing.curves("中国科大", seed=7)), printed(sys.argv[3]))
assert not np.array_equal(printed(sys.argv[3]), cli)
# the phones with their times and the tones as spoken, as kouxing phones prints them (ni2, not ni3)
rows = [line.rstrip("\n").split("\t") for line in open(sys.argv[4], encoding="utf-8")][1:]
own = [(int(r[0]), int(r[1]), r[5]) for r in rows if r[5] != "-"]
ours = [(p[1], p[2], p[4]) for p in kouxing.phones("一起你好") if p[0]]
assert ours == own, (ours, own)
m = kouxing.measure("中国科大")
assert m.shape == (cli.shape[0], 5) and m.names[0] == "aperture_mm"
img = kouxing.render("中国科大", width=64, height=48)
assert img.shape == (48, 64, 4) and img.dtype == np.uint8
try:
    kouxing.curves("中国", fps=0)
    raise SystemExit("fps=0 accepted")
except kouxing.Error as e:
    assert e.kind == "argument", e.kind
print("python: %d frames × %d controls equal to kouxing curves; measure %s; render %s" % (cli.shape + (m.shape, img.shape)))
PY
fi
# 4. the installed service finds its page (and three.js with it, when the build had it: npm's
# packages are not there where the npm registry could not be reached) and serves it
"$prefix/bin/kouxing" serve --port 0 --port-file "$tmp/port" 2>"$tmp/serve.log" &
server=$!
for _ in $(seq 100); do [ -s "$tmp/port" ] && break; sleep 0.1; done
client=$build/tests/serve-client
page=$("$client" "$(cat "$tmp/port")" --http GET / --out "$tmp/index.html")
three=$("$client" "$(cat "$tmp/port")" --http GET /three/build/three.module.js --out "$tmp/three.js")
kill -TERM "$server" && wait "$server"
wanted_three=404
[ -f "$build/assets/web/three/build/three.module.js" ] && wanted_three=200
[ "$page" = 200 ] && grep -q importmap "$tmp/index.html" && [ "$three" = "$wanted_three" ] ||
  { cat "$tmp/serve.log"; fail "the installed serve does not serve its page ($page) and three.js ($three, not $wanted_three)"; }
echo "installed: the example, pkg-config, Python and serve's page work from $prefix alone"
