#!/usr/bin/env bash
# Flags audit: every compile command of a lib/ source in compile_commands.json
# must end up with -ffp-contract=off (the last -ffp-contract= wins) and carry
# no flag of the fast-math family. Usage:
#   audit_flags.sh <build>/compile_commands.json <source>/lib
#
# Forbidden, because each licenses the compiler to change computed values or
# to flush subnormals (so results would depend on compiler, flags or CPU):
#   -ffast-math -Ofast -funsafe-math-optimizations -fassociative-math
#   -freciprocal-math -fno-signed-zeros -ffinite-math-only -fno-trapping-math
#   -fcx-limited-range -fexcess-precision=fast -ffp-model=* (clang: =precise
#   turns contraction back on, =fast is fast-math) -fapprox-func
#   -fno-honor-nans -fno-honor-infinities -fdenormal-fp-math=* -mdaz-ftz
#   -mrecip* (approximate reciprocals) -mfpmath=387 (x87 excess precision)
#   and -Xclang/-mllvm pass-throughs, which could smuggle any of the above.
# Allowed: -fno-math-errno. It is part of -ffast-math but only lets the
# compiler skip setting errno: lib/'s one libm call is sqrtf, correctly
# rounded with or without it, and no result changes. lib/ does not use it
# today; a port may add it to drop the sqrtf/errno reference.
set -euo pipefail
db=${1:?usage: audit_flags.sh compile_commands.json lib-dir}
libdir=${2:?usage: audit_flags.sh compile_commands.json lib-dir}
# Compare against the path as given and with symlinks resolved.
libdir_real=$(cd "$libdir" && pwd -P)
libdir=$(cd "$libdir" && pwd)
[ -f "$db" ] || { echo "flags audit: $db not found (configure with CMAKE_EXPORT_COMPILE_COMMANDS=ON)"; exit 1; }

awk -v libdir="$libdir/" -v libreal="$libdir_real/" '
function reset() { cmd = ""; file = ""; dir = "" }
function unquote(line,   v) {
  v = line
  sub(/^[^:]*:[ \t]*"/, "", v)
  sub(/",?[ \t]*$/, "", v)
  gsub(/\\"/, "\"", v)
  gsub(/\\\\/, "\\", v)
  return v
}
function forbidden(t) {
  if (t ~ /^-(ffast-math|Ofast|funsafe-math-optimizations|fassociative-math|freciprocal-math|fno-signed-zeros|ffinite-math-only|fno-trapping-math|fcx-limited-range|fapprox-func|fno-honor-nans|fno-honor-infinities|mdaz-ftz|Xclang|mllvm)$/) return 1
  if (t ~ /^-(fexcess-precision=fast|ffp-model=|fdenormal-fp-math|mrecip|mfpmath=387)/) return 1
  return 0
}
# Expands @response-file arguments (relative to the entry directory).
function expand(s,   n, parts, k, out, path, line) {
  n = split(s, parts, /[ \t]+/)
  out = ""
  for (k = 1; k <= n; ++k) {
    if (parts[k] ~ /^@/) {
      path = substr(parts[k], 2)
      if (path !~ /^\//) path = dir "/" path
      while ((getline line < path) > 0) out = out " " line
      close(path)
    } else {
      out = out " " parts[k]
    }
  }
  return out
}
function check(   n, tok, k, contract, bad) {
  checked++
  n = split(expand(cmd), tok, /[ \t]+/)
  contract = ""; bad = ""
  for (k = 1; k <= n; ++k) {
    if (tok[k] ~ /^-ffp-contract=/) contract = tok[k]
    if (forbidden(tok[k])) bad = bad " " tok[k]
  }
  if (contract != "-ffp-contract=off") {
    printf "flags audit: %s: %s\n", file, (contract == "" ? "no -ffp-contract=off" : "last -ffp-contract is " contract)
    failures++
  }
  if (bad != "") {
    printf "flags audit: %s: forbidden flag(s):%s\n", file, bad
    failures++
  }
}
BEGIN { reset(); checked = 0; failures = 0 }
/^[ \t]*"directory"[ \t]*:/ { dir = unquote($0) }
/^[ \t]*"command"[ \t]*:/ { cmd = unquote($0) }
/^[ \t]*"file"[ \t]*:/ { file = unquote($0) }
/^[ \t]*}/ {
  if (file != "" && (substr(file, 1, length(libdir)) == libdir || substr(file, 1, length(libreal)) == libreal)) {
    if (cmd == "") { printf "flags audit: %s: no \"command\" entry\n", file; failures++ }
    else check()
  }
  reset()
}
END {
  if (checked == 0) { print "flags audit: no lib/ compile command found in the database"; exit 1 }
  if (failures > 0) { printf "flags audit: %d problem(s) in %d lib/ compile commands\n", failures, checked; exit 1 }
  printf "flags audit ok: %d lib/ compile commands, each with -ffp-contract=off and no fast-math flag\n", checked
}
' "$db"
