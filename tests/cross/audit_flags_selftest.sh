#!/usr/bin/env bash
# Feeds audit_flags.sh small hand-written databases: a clean one must pass,
# each broken one must fail. Usage: audit_flags_selftest.sh audit_flags.sh workdir
set -euo pipefail
audit=$1
work=$2
rm -rf "$work"
mkdir -p "$work/src/lib/src"
lib="$work/src/lib"
db() {  # db <name> <flags of the lib/ entry>
  cat > "$work/$1.json" <<JSON
[
{
  "directory": "$work/build/lib",
  "command": "/usr/bin/c++ -I$lib/include -O2 $2 -o x.o -c $lib/src/a.cpp",
  "file": "$lib/src/a.cpp"
},
{
  "directory": "$work/build/tests",
  "command": "/usr/bin/c++ -O2 -ffast-math -DNAME=\\"x y\\" -o t.o -c $work/src/tests/t.cpp",
  "file": "$work/src/tests/t.cpp"
}
]
JSON
}
expect() {  # expect pass|fail <name> <flags>
  db "$2" "$3"
  if "$audit" "$work/$2.json" "$lib" > "$work/$2.log" 2>&1; then got=pass; else got=fail; fi
  if [ "$got" != "$1" ]; then
    echo "selftest $2: expected $1, got $got"; cat "$work/$2.log"; exit 1
  fi
  echo "selftest $2: $got as expected: $(tail -n 1 "$work/$2.log")"
}
expect pass clean "-ffp-contract=off -fno-exceptions"
expect pass math_errno_allowed "-ffp-contract=off -fno-math-errno -march=native"
expect fail no_contract "-fno-exceptions"
expect fail contract_overridden "-ffp-contract=off -ffp-contract=fast"
expect fail fast_math "-ffp-contract=off -ffast-math"
expect fail ofast "-Ofast -ffp-contract=off"
expect fail reciprocal "-ffp-contract=off -freciprocal-math"
expect fail signed_zeros "-ffp-contract=off -fno-signed-zeros"
expect fail fp_model "-ffp-contract=off -ffp-model=precise"
mkdir -p "$work/build/lib"
printf '%s\n' '-ffp-contract=off -fassociative-math' > "$work/build/lib/flags.rsp"
expect fail response_file "@flags.rsp"
printf '[\n]\n' > "$work/empty.json"
if "$audit" "$work/empty.json" "$lib" >/dev/null 2>&1; then echo "selftest empty: expected fail"; exit 1; fi
echo "selftest empty: fail as expected"
