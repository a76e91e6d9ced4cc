#!/usr/bin/env bash
# The library archive built for the Cortex-M4F must not reference the heap,
# the exception runtime, thread-safe static guards or atexit: a firmware
# linking it would otherwise drag in malloc and friends. Checks the ARCHIVE
# (every object, linked or not), not an image.
#   check_archive.sh <arm-none-eabi-nm> <libnasdqn.a>
set -euo pipefail
nm_tool=$1 lib=$2
# Undefined in some object and defined in none: what the archive needs from
# the outside world.
defined=$("$nm_tool" --defined-only "$lib" | awk 'NF == 3 {print $3}' | sort -u)
undefined=$("$nm_tool" -u "$lib" | awk 'NF && $NF !~ /:$/ {print $NF}' | sort -u | comm -23 - <(printf '%s\n' "$defined"))
forbidden='^(malloc|calloc|realloc|free|_sbrk|_malloc_r|_free_r|_calloc_r|_realloc_r|aligned_alloc|posix_memalign|memalign|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_end_catch|__cxa_rethrow|__gxx_personality_v0|__aeabi_unwind_cpp_pr[0-9]|_Unwind_.*|__cxa_guard_acquire|__cxa_guard_release|__cxa_guard_abort|__cxa_atexit|__aeabi_atexit|atexit|__cxa_pure_virtual|abort|exit|_exit|printf|fprintf|sprintf|snprintf|puts|_write|_write_r)$'
bad=$(printf '%s\n' "$undefined" | grep -E "$forbidden" || true)
echo "external symbols $lib needs:"
printf '  %s\n' $undefined
if [ -n "$bad" ]; then
  echo "FAIL: forbidden undefined symbols:"
  printf '  %s\n' $bad
  exit 1
fi
echo "ok: none of them is an allocator, exception, guard, atexit or stdio symbol"
