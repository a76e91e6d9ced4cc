# Worst-case stack of a firmware from GCC's call-graph files.
#
#   awk -f stack_usage.awk -v roots="Reset_Handler" -v handlers="Fault_Handler Default_Handler" \
#       -v indirect="caller-regex=>target-regex;..." -v library=64 file.ci...
#
# Every object is compiled with -fstack-usage -fcallgraph-info=su, so each
# .ci file lists the functions defined in it with their frame size ("N bytes
# (static)", from the same data as the .su file) and the calls they make.
# The worst case of a function is its own frame plus the worst of its
# callees; the script fails on recursion (a cycle in the graph), on a frame
# of dynamic size and on an indirect call it cannot resolve.
#
# Things the .ci graph cannot see, and how they are bounded:
#  * library code (newlib-nano memcpy/memset/sqrtf/__errno, libgcc's
#    __aeabi_uldivmod/__udivmoddi4) has no .ci file, and libgcc helpers are
#    called from code the compiler generates after the call graph is built.
#    Every function is therefore charged `library` bytes on top of its frame
#    whenever that exceeds its deepest known callee. 64 bytes bounds the
#    deepest such chain in this toolchain (__aeabi_uldivmod 16 +
#    __udivmoddi4 32 = 48; sqrtf 16; memset 12; memcpy 0, read from the
#    disassembly of arm-none-eabi 12.2.rel1).
#  * indirect calls resolve through `indirect`: for a caller matching the
#    left regex, every defined function whose name matches the right regex.
#  * exceptions: a fault handler can run on top of the deepest point, after
#    the hardware stacked an FP-extended frame (26 words + alignment = 108
#    bytes); the worst handler is added to the worst root.
BEGIN {
  if (library == "") library = 64
  exception_frame = 108
  nrules = split(indirect, rules, ";")
}
{
  line = $0
  if (line ~ /^node: /) {
    title = line; sub(/^node: \{ title: "/, "", title); sub(/".*$/, "", title)
    if (match(line, /\\n[0-9]+ bytes \([a-z,]+\)"/)) {
      info = substr(line, RSTART + 2, RLENGTH - 3)
      split(info, parts, " ")
      frame[title] = parts[1] + 0
      kind[title] = parts[3]
      defined[title] = 1
      label = line; sub(/^.*label: "/, "", label); sub(/\\n.*$/, "", label)
      # GCC labels clones (.part.N, .constprop.N) "0(args)"; show the symbol.
      if (label ~ /^0\(/) { label = title; sub(/^.*\//, "", label) }
      pretty[title] = label
    }
  } else if (line ~ /^edge: /) {
    src = line; sub(/^edge: \{ sourcename: "/, "", src); sub(/".*$/, "", src)
    dst = line; sub(/^.*targetname: "/, "", dst); sub(/".*$/, "", dst)
    key = src SUBSEP dst
    if (!(key in seen_edge)) {
      seen_edge[key] = 1
      ncallees[src]++
      callee[src, ncallees[src]] = dst
    }
  }
}
function name_of(f) { return (f in pretty) ? pretty[f] : f }
function fail(msg) { print "stack_usage: " msg > "/dev/stderr"; failed = 1; exit 1 }
# Adds the resolved targets of an indirect call from `f` to list `out`.
function resolve_indirect(f,   r, pair, n, g, count) {
  delete resolved
  count = 0
  for (r = 1; r <= nrules; ++r) {
    n = split(rules[r], pair, "=>")
    if (n != 2) continue
    if (f ~ pair[1]) {
      for (g in defined) if (g ~ pair[2]) resolved[++count] = g
      return count
    }
  }
  fail("unresolved indirect call in " name_of(f) " (" f "): add a rule to the indirect-call list")
}
function worst(f,   best, k, c, w, n, i, targets, tcount) {
  if (f in memo) return memo[f]
  if (f in on_path) fail("recursion through " name_of(f))
  if (!(f in defined)) { memo[f] = library; via[f] = ""; return library }
  if (kind[f] == "dynamic") fail("dynamic stack frame in " name_of(f))
  on_path[f] = 1
  best = library
  via[f] = ""
  for (k = 1; k <= ncallees[f]; ++k) {
    c = callee[f, k]
    if (c == "__indirect_call") {
      tcount = resolve_indirect(f)
      for (i = 1; i <= tcount; ++i) targets[i] = resolved[i]
      for (i = 1; i <= tcount; ++i) {
        w = worst(targets[i])
        if (w > best) { best = w; via[f] = targets[i] }
      }
    } else {
      w = worst(c)
      if (w > best) { best = w; via[f] = c }
    }
  }
  delete on_path[f]
  memo[f] = frame[f] + best
  return memo[f]
}
function chain(f,   s) {
  s = ""
  while (f != "") {
    s = s sprintf("#   %6d  %s\n", (f in defined) ? frame[f] : library, (f in defined) ? name_of(f) : f " (library)")
    if ((f in defined) && via[f] == "") s = s sprintf("#   %6d  (library allowance)\n", library)
    f = (f in via) ? via[f] : ""
  }
  return s
}
END {
  if (failed) exit 1
  nroots = split(roots, root_list, " ")
  top = 0; top_root = ""
  for (i = 1; i <= nroots; ++i) {
    if (!(root_list[i] in defined)) fail("root " root_list[i] " not found in the call graph")
    w = worst(root_list[i])
    if (w > top) { top = w; top_root = root_list[i] }
  }
  nh = split(handlers, handler_list, " ")
  hw = 0; hroot = ""
  for (i = 1; i <= nh; ++i) {
    if (!(handler_list[i] in defined)) continue
    w = worst(handler_list[i])
    if (w > hw) { hw = w; hroot = handler_list[i] }
  }
  total = top + (hw > 0 ? exception_frame + hw : 0)
  printf "stack %d\n", total
  printf "# deepest chain from %s: %d bytes (frame, function; library calls charged %d)\n", top_root, top, library
  printf "%s", chain(top_root)
  if (hw > 0) printf "# plus an exception frame of %d bytes and %s: %d bytes\n", exception_frame, hroot, hw
}
