#!/usr/bin/env bash
# Boots the reference firmware (UART port) under qemu-system-arm and waits
# until its third episode line reaches UART0, then stops qemu. The image
# never exits on its own (a product has nowhere to exit to).
#   run_reference.sh <qemu-system-arm> <fw_reference.elf> [seconds]
set -euo pipefail
qemu=$1 elf=$2 limit=${3:-240}
log=$(mktemp)
trap 'rm -f "$log"' EXIT
timeout "$limit" "$qemu" -M mps2-an386 -display none -monitor none -serial "file:$log" \
  -kernel "$elf" &
pid=$!
status=1
while kill -0 "$pid" 2>/dev/null; do
  if grep -q '^episode 3 ' "$log"; then status=0; break; fi
  if grep -q -E '^(init failed|fault|exit)' "$log"; then break; fi
  sleep 0.5
done
kill "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
cat "$log"
if [ $status = 0 ]; then echo "ok: the reference firmware trains"; else echo "FAIL: no third episode from the reference firmware"; fi
exit $status
