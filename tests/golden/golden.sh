#!/bin/sh
# Golden traces: `efsim run` on the shipped world (worlds/t_intersection.xml,
# the paper's T-intersection) for three environments x two seeds, each
# ENV/seedN/{trace.csv,episode.json}, committed under tests/golden/.
#   sh tests/golden/golden.sh check  EFSIM SOURCE_DIR   diff a fresh run byte for byte (CTest "golden")
#   sh tests/golden/golden.sh update EFSIM SOURCE_DIR   rewrite the committed files (an intended change)
# After an intended behaviour change: cmake --build build --target golden_update,
# then review `git diff tests/golden` and commit it.
set -eu
[ $# -eq 3 ] || { echo "usage: golden.sh check|update EFSIM SOURCE_DIR" >&2; exit 2; }
mode=$1 efsim=$2 src=$3
case "$mode" in check|update) ;; *) echo "golden.sh: unknown mode '$mode' (want check or update)" >&2; exit 2 ;; esac
ENVS="no-low-normal no-high-aggressive yes-med-cautious"
SEEDS="0 1"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Run from the source folder so episode.json names the world as
# worlds/t_intersection.xml on every machine.
cd "$src"
for env in $ENVS; do
  for seed in $SEEDS; do
    "$efsim" run --world worlds/t_intersection.xml --env "$env" --seed "$seed" --out "$out/$env/seed$seed" >/dev/null
  done
done
if [ "$mode" = update ]; then
  for env in $ENVS; do rm -rf "tests/golden/$env"; cp -r "$out/$env" "tests/golden/$env"; done
  echo "golden.sh: rewrote tests/golden ($ENVS; seeds $SEEDS); review with git diff tests/golden" >&2
  exit 0
fi
status=0
for env in $ENVS; do
  for seed in $SEEDS; do
    for f in trace.csv episode.json; do
      if ! cmp -s "$out/$env/seed$seed/$f" "tests/golden/$env/seed$seed/$f"; then
        echo "golden.sh: $env/seed$seed/$f differs from tests/golden (intended? cmake --build build --target golden_update):" >&2
        diff "tests/golden/$env/seed$seed/$f" "$out/$env/seed$seed/$f" | head -n 10 >&2 || true
        status=1
      fi
    done
  done
done
exit $status
