#!/usr/bin/env bash
# The narrow-product kernel keeps its tiles in vector registers on the ISA
# level it was built for: no tile function of small_matmul.cc's object moves
# an xmm/ymm/zmm register to or from the stack. The tile shapes are sized by
# register_file.h (a static_assert checks the count); this checks that the
# compiler kept them there (GCC 12 at -O2 did not, without the unrolling).
#   tests/doda/kernel_spills_test.sh BUILD_TYPE OBJECT_FILES...   (skipped, 77, unless optimised)
set -u
case "${1:-}" in
  Release|RelWithDebInfo|MinSizeRel) ;;
  *) echo "skipped: build type '${1:-}' is not optimised; registers are kept only with optimisation"; exit 77 ;;
esac
shift
obj=""
for f in "$@"; do case "$f" in *small_matmul.cc.o) obj=$f ;; esac; done
[ -n "$obj" ] || { echo "FAIL: no small_matmul.cc.o among the objects given"; exit 1; }
command -v objdump >/dev/null || { echo "skipped: objdump (binutils) not installed"; exit 77; }
out=$(objdump -d --no-show-raw-insn -C "$obj" | awk '
  /^[0-9a-f]+ <.*>:$/ { match($0, /tile<[0-9, ]+>/); name = RSTART ? substr($0, RSTART, RLENGTH) : ""; next }
  name != "" && /[xyz]mm[0-9]+/ && /\(%rsp\)|\(%rbp\)/ { n[name]++ }
  name != "" { seen[name] = 1 }
  END { for (t in seen) print t, n[t] + 0 }')
[ -n "$out" ] || { echo "FAIL: no tile<> functions in $obj"; exit 1; }
spilling=$(echo "$out" | awk '$NF > 0')
if [ -n "$spilling" ]; then
  echo "FAIL: tiles that move vector registers through the stack (function, moves):"
  echo "$spilling" | sed 's/^/  /'
  exit 1
fi
echo "ok   $(echo "$out" | wc -l) tile functions, no vector register on the stack"
