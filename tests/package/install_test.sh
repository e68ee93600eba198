#!/bin/sh
# The installed package works from outside the tree: install the build to a
# temporary prefix, configure + build tests/package/consumer against it with
# find_package(efsim REQUIRED), run it, and compare its episode with what the
# installed `efsim run` writes for the same env and seed. Also checks the
# Python module imports from the prefix.
#   sh install_test.sh BUILD_DIR SOURCE_DIR CMAKE PYTHON with-python|no-python
set -eu
build=$1 src=$2 cmake=$3 python=$4 module=$5
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmake" --install "$build" --prefix "$tmp/prefix" >/dev/null
for f in bin/efsim share/efsim/worlds/t_intersection.xml include/efsim/agents/episode.h \
         lib/cmake/efsim/efsimConfig.cmake lib/cmake/efsim/efsimConfigVersion.cmake; do
  [ -e "$tmp/prefix/$f" ] || { echo "install_test: $f not installed" >&2; exit 1; }
done
# A consumer that only sees the prefix: no source tree, no build tree.
"$cmake" -S "$src/tests/package/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; exit 1; }
"$cmake" --build "$tmp/consumer" -j2 >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; exit 1; }
got=$("$tmp/consumer/app" no-high-aggressive 4)
"$tmp/prefix/bin/efsim" run --world "$tmp/prefix/share/efsim/worlds/t_intersection.xml" --env no-high-aggressive \
  --seed 4 --out "$tmp/run" >/dev/null
rows=$(($(wc -l <"$tmp/run/trace.csv") - 1))
# Exact equality: %.17g round-trips the doubles that episode.json holds.
"$python" - "$tmp/run/episode.json" "$rows" "$got" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
outcome, min_distance, total_time, rows = sys.argv[3].split()
want = (j["outcome"], j["metrics"]["min_distance"], j["metrics"]["total_time"], int(sys.argv[2]))
got = (outcome, float(min_distance), float(total_time), int(rows))
if got != want:
    sys.exit(f"install_test: the consumer's episode {got} differs from efsim run's {want}")
PY
# The installed binary finds its worlds next to itself, not at the
# configure-time prefix: move the prefix, run from an empty folder without
# --world; the default world must be the moved tree's (episode.json names it)
# and give the same episode.
mv "$tmp/prefix" "$tmp/moved"
mkdir "$tmp/elsewhere"
(cd "$tmp/elsewhere" && "$tmp/moved/bin/efsim" run --env no-high-aggressive --seed 4 --out run >/dev/null)
"$python" - "$tmp/elsewhere/run/episode.json" "$tmp/moved/share/efsim/worlds/t_intersection.xml" <<'PY'
import json, sys
world = json.load(open(sys.argv[1]))["world"]
if world != sys.argv[2]:
    sys.exit(f"install_test: the installed efsim's default world is {world}, want {sys.argv[2]}")
PY
cmp "$tmp/run/trace.csv" "$tmp/elsewhere/run/trace.csv" || { echo "install_test: the moved tree's run differs" >&2; exit 1; }
mv "$tmp/moved" "$tmp/prefix"
if [ "$module" = with-python ]; then
py=$(find "$tmp/prefix" -name "_efsim*.so" | head -n 1)
[ -n "$py" ] || { echo "install_test: the Python module is not installed" >&2; exit 1; }
PYTHONPATH=$(dirname "$(dirname "$py")") "$python" -c "import efsim; assert 'no-low-normal' in efsim.load_world('$tmp/prefix/share/efsim/worlds/t_intersection.xml').environments()"
fi
echo "install_test: consumer and efsim run agree: $got"
