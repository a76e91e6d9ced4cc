#!/usr/bin/env bash
# Fails when the static library references an allocator, an exception
# runtime or a libm transcendental. Usage: check_symbols.sh libnasdqn.a [nm]
set -euo pipefail
lib=$1
nm_tool=${2:-nm}
[ -n "$nm_tool" ] || nm_tool=nm
undefined=$("$nm_tool" -u "$lib" | awk '{print $NF}' | sort -u)
forbidden='^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality_v0|(sin|cos|tan|exp|expm1|log|log1p|tanh|pow|fma|floor|ceil|round|lround|exp2|log2|atan2|atan|asin|acos|sinh|cosh)f?)$'
bad=$(printf '%s\n' "$undefined" | grep -E "$forbidden" || true)
if [ -n "$bad" ]; then
  echo "forbidden undefined symbols in $lib:"
  printf '  %s\n' $bad
  exit 1
fi
count=$(printf '%s\n' "$undefined" | grep -c . || true)
echo "symbols ok: $count undefined symbols in $lib, none forbidden"
