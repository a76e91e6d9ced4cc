#!/usr/bin/env bash
# Runs a semihosting test image under qemu-system-arm (MPS2 AN386) and
# compares the `golden: <hex>` it prints with the last line
# (`golden <hex>`) of a golden file.
#
#   run_firmware.sh <qemu-system-arm> <image.elf> <golden-file>
#       [--stack <reserve> <build-dir> <image-name>]
#
# With --stack, the image's "stack high water: N bytes" line must be below
# the reserve and not above the static worst case stack_usage.awk computes
# for the image (a check of the analysis the size report relies on).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
qemu=$1 elf=$2 golden=$3
shift 3
reserve="" build="" image=""
if [ "${1:-}" = "--stack" ]; then reserve=$2 build=$3 image=$4; fi

want=$(awk '$1 == "golden" {h = $2} END {print h}' "$golden")
[ -n "$want" ] || { echo "no 'golden <hex>' line in $golden"; exit 1; }

# Semihosting console output goes to qemu's stderr; keep both streams.
set +e
out=$(timeout 540 "$qemu" -M mps2-an386 -display none -monitor none -serial none \
        -semihosting-config enable=on,target=native -kernel "$elf" 2>&1)
rc=$?
set -e
printf '%s\n' "$out"
if [ $rc -ne 0 ]; then
  echo "FAIL: $elf exited with status $rc (124: timed out)"
  exit 1
fi
got=$(printf '%s\n' "$out" | awk '$1 == "golden:" {h = $2} END {print h}')
echo "firmware golden: ${got:-none}   stored ($golden): $want"
if [ "$got" != "$want" ]; then
  echo "FAIL: the Cortex-M4F result differs from the stored golden hash"
  exit 1
fi
if [ -n "$reserve" ]; then
  . "$here/stack_config.sh"
  used=$(printf '%s\n' "$out" | awk '/^stack high water:/ {print $4}')
  bound=$(stack_bound "$here" "$build" "$image" semihosting | awk '$1 == "stack" {print $2}')
  echo "stack: measured high water $used bytes, static worst case $bound bytes, reserve $reserve bytes"
  if [ -z "$used" ] || [ "$used" -ge "$reserve" ]; then
    echo "FAIL: the stack reached the end of its reserve (the run may have overwritten .bss)"
    exit 1
  fi
  if [ "$used" -gt "$bound" ]; then
    echo "FAIL: measured stack exceeds the static worst case: stack_usage.awk misses a path"
    exit 1
  fi
fi
echo "ok"
