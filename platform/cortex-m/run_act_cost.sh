#!/usr/bin/env bash
# Runs the act-cost image (fw_act_cost.cpp) under qemu-system-arm (MPS2
# AN386) with -icount shift=0, so that virtual time counts instructions,
# and checks what it prints:
#   - every shape's Q-value hash and the combined `golden:` hash equal the
#     host's (tests/golden/m4_act_cost.txt: `act <shape> weights <n> q <hex>`
#     lines and a last `golden <hex>` line);
#   - the instruction counts are plausible: more than one instruction per
#     weight, fewer than 100, and growing with the weights among shapes of
#     the same depth; every shape has an `act-checked` line (the same call
#     through policy_act_checked) within 1,000 instructions of the unchecked
#     count, since the check is a few comparisons. The counts themselves
#     depend on the compiler and are not compared with stored values.
#
#   run_act_cost.sh <qemu-system-arm> <fw_act_cost.elf> <golden-file>
#
# Prints the firmware's output, `firmware golden: <hex>   stored (...): <hex>`
# (the line tools/crosscheck reads) and `act-cost: ok ...` on success.
set -euo pipefail
qemu=$1 elf=$2 golden=$3

want=$(awk '$1 == "golden" {h = $2} END {print h}' "$golden")
[ -n "$want" ] || { echo "no 'golden <hex>' line in $golden"; exit 1; }

# Semihosting console output goes to qemu's stderr; keep both streams.
set +e
out=$(timeout 300 "$qemu" -M mps2-an386 -icount shift=0 -display none -monitor none -serial none \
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

# One awk pass over the golden file, then the firmware's lines.
status=0
printf '%s\n' "$out" | awk -v golden="$golden" '
  BEGIN {
    while ((getline line < golden) > 0) {
      n = split(line, f, " ")
      if (f[1] == "act" && f[3] == "weights" && f[5] == "q") {
        want_w[f[2]] = f[4]; want_q[f[2]] = f[6]; shapes++
      }
    }
    if (shapes == 0) { print "FAIL: no act lines in " golden; bad = 1 }
  }
  $1 == "act" && $3 == "weights" && $5 == "instructions" && $7 == "q" {
    shape = $2; w = $4 + 0; ins = $6 + 0; q = $8; seen++
    if (!(shape in want_q)) { print "FAIL: " shape " is not in " golden; bad = 1; next }
    if ($4 != want_w[shape]) { print "FAIL: " shape " has " $4 " weights, stored " want_w[shape]; bad = 1 }
    if (q != want_q[shape]) { print "FAIL: " shape " Q-value hash " q " != host " want_q[shape]; bad = 1 }
    if (!(ins > w && ins < 100 * w)) {
      print "FAIL: " shape ": " ins " instructions for " w " weights is implausible"; bad = 1
    }
    split(shape, lu, "x")
    if ((lu[1] in last_w) && !(w > last_w[lu[1]] && ins > last_i[lu[1]])) {
      print "FAIL: " shape ": " ins " instructions, not more than the smaller " lu[1] "-layer shape (" last_i[lu[1]] ")"
      bad = 1
    }
    last_w[lu[1]] = w; last_i[lu[1]] = ins; unchecked[shape] = ins
  }
  $1 == "act-checked" && $3 == "instructions" { checked[$2] = $4 + 0 }
  END {
    if (seen != shapes) { print "FAIL: the firmware reported " seen + 0 " shapes, " golden " has " shapes + 0; bad = 1 }
    for (shape in unchecked) {
      if (!(shape in checked)) { print "FAIL: " shape " has no act-checked line"; bad = 1; continue }
      d = checked[shape] - unchecked[shape]
      if (d < -1000 || d > 1000) {
        print "FAIL: " shape ": checked " checked[shape] " vs unchecked " unchecked[shape] " instructions is implausible"
        bad = 1
      }
    }
    exit bad
  }' || status=1
if [ "$got" != "$want" ]; then
  echo "FAIL: the Cortex-M4F Q-values differ from the host's (combined hash)"
  status=1
fi
[ $status = 0 ] || exit 1
echo "act-cost: ok, Q-value hashes equal the host's for every shape, instruction counts plausible"
