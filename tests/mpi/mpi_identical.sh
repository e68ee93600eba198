#!/bin/sh
# MPI runs give the bytes of a single process (issue 15): `efsim experiment`
# and `efsim generate` under `mpirun -np 2` and `-np 3` against `--jobs 1`,
# every output file compared (run.json aside: timings); a rerun under MPI
# reuses the single process's cache; a failing rank fails the run with its
# message. Exit 77 (skipped) when efsim was built without MPI.
#   sh mpi_identical.sh EFSIM SOURCE_DIR MPIEXEC
set -eu
efsim=$1 src=$2 mpiexec=${3:-}
if [ -z "$mpiexec" ]; then
  echo "mpi_identical: efsim was built without MPI (libopenmpi-dev not found when configured): skipped"
  exit 77
fi
flags="--oversubscribe"
[ "$(id -u)" -ne 0 ] || flags="$flags --allow-run-as-root"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "mpi_identical: $*" >&2; exit 1; }

cat >"$tmp/tiny.xml" <<XML
<experiment>
  <world file='$src/worlds/t_intersection.xml'/>
  <training environments='no-low-normal,yes-high-aggressive,no-high-cautious' seeds='0..5'/>
  <evaluation holdout='no-low-normal' efforts='1,2' trials='3'/>
  <statistics bootstrap_samples='200'/>
</experiment>
XML
"$efsim" experiment --quiet --no-report --jobs 1 --config "$tmp/tiny.xml" --out "$tmp/j1" >/dev/null
"$efsim" generate --world "$src/worlds/t_intersection.xml" --env no-low-normal,no-med-aggressive --seeds 0..9 --batch 4 --jobs 1 --out "$tmp/g1" >/dev/null
for np in 2 3; do
  $mpiexec $flags -np $np "$efsim" experiment --quiet --no-report --config "$tmp/tiny.xml" --out "$tmp/e$np" >/dev/null
  for f in table1.csv trials.csv summary.json agreement.csv; do
    [ -s "$tmp/e$np/$f" ] || fail "-np $np: no $f"
  done
  diff -r -x run.json "$tmp/j1" "$tmp/e$np" || fail "experiment -np $np differs from --jobs 1"
  [ "$(grep -c '"mpi_ranks": '$np "$tmp/e$np/run.json")" = 1 ] || fail "-np $np: run.json has no mpi_ranks $np"
  $mpiexec $flags -np $np "$efsim" generate --world "$src/worlds/t_intersection.xml" --env no-low-normal,no-med-aggressive --seeds 0..9 --batch 4 \
    --out "$tmp/g$np" >/dev/null
  diff -r "$tmp/g1" "$tmp/g$np" || fail "generate -np $np differs from --jobs 1"
  [ -s "$tmp/g$np/metrics.csv" ] || fail "generate -np $np: no metrics.csv"
done

# Resume: under MPI, the cache of the single-process run is reused whole.
cp "$tmp/j1/trials.csv" "$tmp/trials.before"
$mpiexec $flags -np 2 "$efsim" experiment --quiet --no-report --config "$tmp/tiny.xml" --out "$tmp/j1" >/dev/null
cmp "$tmp/trials.before" "$tmp/j1/trials.csv" || fail "resumed -np 2 run changed trials.csv"
grep -q '"episodes_run": 0' "$tmp/j1/run.json" || fail "resumed -np 2 run simulated episodes again"
if grep '"episodes_run": [1-9]' "$tmp/j1/run.json"; then fail "resumed -np 2 run simulated episodes again"; fi

# A failure fails the whole run with its message and a nonzero exit.
if $mpiexec $flags -np 2 "$efsim" generate --world "$src/worlds/t_intersection.xml" --env no-such-env --seeds 0..3 --out "$tmp/bad" >"$tmp/out" 2>"$tmp/err"; then
  fail "generate --world "$src/worlds/t_intersection.xml" --env no-such-env under -np 2 succeeded"
fi
grep -q "no-such-env" "$tmp/err" || fail "the failing run's stderr does not name the bad environment: $(cat "$tmp/err")"
echo "mpi_identical: experiment and generate at -np 2 and 3 are byte-identical to --jobs 1; resume and failure ok"
