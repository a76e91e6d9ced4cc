#!/usr/bin/env bash
# Size of the reference firmware: arm-none-eabi-size text/data/bss and the
# worst-case stack from the call graph (stack_usage.awk), as
#   flash = text + data        RAM = data + bss + stack
#
#   size_report.sh check <size.txt> <size-tool> <fw_reference.elf> <build-dir> [reserve]
#       fails when flash or RAM is more than 3% over the file, or the stack
#       over the reserve
#   size_report.sh write <size.txt> <size-tool> <fw_reference.elf> <build-dir>
#       rewrites the file (tools/update-size)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/stack_config.sh"
mode=$1 file=$2 size_tool=$3 elf=$4 build=$5 reserve=${6:-8192}

read -r text data bss _ < <("$size_tool" -B "$elf" | awk 'NR == 2')
report=$(stack_bound "$here" "$build" fw_reference uart)
stack=$(printf '%s\n' "$report" | awk '$1 == "stack" {print $2}')
flash=$((text + data))
ram=$((data + bss + stack))
compiler=$(arm-none-eabi-gcc -dumpfullversion 2>/dev/null || echo unknown)

current() {
  cat <<TXT
# Reference firmware platform/cortex-m/fw_reference.cpp: the MCU profile's
# NAS-DQN agent training, UART output, no printf, no heap; MinSizeRel.
# Written by tools/update-size. The m4_size test fails when flash
# (text + data) or RAM (data + bss + stack) grows more than 3% over these.
# stack is the worst case from -fstack-usage/-fcallgraph-info (see
# platform/cortex-m/stack_usage.awk); bss includes the storage block
# (nasdqn::kMcuStorageBytes) and the Trainer.
arm-none-eabi-gcc $compiler
text $text
data $data
bss $bss
stack $stack
flash $flash
ram $ram
TXT
  printf '%s\n' "$report" | sed -n '2,$p'
}

case "$mode" in
  write)
    current > "$file"
    echo "wrote $file: flash $flash (text $text + data $data), ram $ram (data $data + bss $bss + stack $stack)"
    ;;
  check)
    [ -f "$file" ] || { echo "missing $file: run tools/update-size"; exit 1; }
    field() { awk -v k="$1" '$1 == k {print $2}' "$file"; }
    want_flash=$(field flash) want_ram=$(field ram) want_compiler=$(field arm-none-eabi-gcc)
    echo "reference firmware: flash $flash (text $text + data $data), ram $ram (data $data + bss $bss + stack $stack)"
    echo "stored ($file): flash $want_flash, ram $want_ram"
    printf '%s\n' "$report" | sed -n '2,$p'
    status=0
    [ "$want_compiler" = "$compiler" ] || echo "note: sizes were recorded with arm-none-eabi-gcc $want_compiler, this is $compiler"
    if [ $((flash * 100)) -gt $((want_flash * 103)) ]; then
      echo "FAIL: flash grew more than 3% ($want_flash -> $flash); if intended, run tools/update-size"; status=1
    fi
    if [ $((ram * 100)) -gt $((want_ram * 103)) ]; then
      echo "FAIL: RAM grew more than 3% ($want_ram -> $ram); if intended, run tools/update-size"; status=1
    fi
    if [ "$stack" -gt "$reserve" ]; then
      echo "FAIL: worst-case stack $stack exceeds the $reserve-byte reserve of the linker script"; status=1
    fi
    if [ $status = 0 ] && { [ $((flash * 103)) -lt $((want_flash * 100)) ] || [ $((ram * 103)) -lt $((want_ram * 100)) ]; }; then
      echo "note: the firmware shrank by more than 3%; record it with tools/update-size"
    fi
    exit $status
    ;;
  *) echo "usage: size_report.sh check|write size.txt size-tool elf build-dir" >&2; exit 2 ;;
esac
