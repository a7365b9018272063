#!/usr/bin/env bash
# The dispatched binary on CPUs without AVX and without AVX-512 (qemu-user, Debian's qemu-user):
#   - natively, every supported set gives the same battery hash (the scalar bits);
#   - under qemu-x86_64 -cpu Nehalem (SSE4.2, no AVX): auto picks sse4, runs, and scalar and sse4
#     give this machine's hash; FOLAR_ISA=avx2 is refused naming AVX2;
#   - under -cpu Haswell (AVX2, no AVX-512; qemu 7.2's TCG runs AVX2 but not AVX-512): auto picks
#     avx2, and scalar, sse4 and avx2 give this machine's hash; FOLAR_ISA=avx512 is refused.
# A weak symbol of an ISA unit taken for the whole program would die there with SIGILL.
# Usage: qemu_isa_test.sh <folar_isa_probe>
set -uo pipefail
probe="$1"
fail() { echo "FAIL: $*"; exit 1; }
command -v qemu-x86_64 > /dev/null || { echo "qemu-x86_64 not installed (apt-get install qemu-user)"; exit 1; }

native=$("$probe") || fail "native run"
echo "native:"; echo "$native" | sed 's/^/  /'
reference=$(echo "$native" | awk '$1 == "hash" && $2 == "scalar" { print $3 }')
[ -n "$reference" ] || fail "no scalar hash"
echo "$native" | awk -v r="$reference" '$1 == "hash" && $3 != r { bad = 1; print "  " $2 " differs from scalar" } END { exit bad }' ||
  fail "native sets differ"

run_cpu() {  # cpu expected-best refused-isa refused-text
  local cpu="$1" best="$2" refused="$3" text="$4" out status
  out=$(qemu-x86_64 -cpu "$cpu" "$probe" 2> /dev/null)
  status=$?
  echo "qemu -cpu $cpu:"; echo "$out" | sed 's/^/  /'
  [ $status -eq 0 ] || fail "-cpu $cpu: exit status $status (139/132 = a fault or an illegal instruction)"
  echo "$out" | grep -qx "best $best" || fail "-cpu $cpu: best is not $best"
  echo "$out" | grep -q "^active $best $reference$" || fail "-cpu $cpu: auto did not run $best with the native bits"
  echo "$out" | awk -v r="$reference" '$1 == "hash" && $3 != r { bad = 1 } END { exit bad }' ||
    fail "-cpu $cpu: a set gives other bits than natively"
  echo "$out" | grep -q "^hash $best " || fail "-cpu $cpu: $best not run"
  local err
  err=$(FOLAR_ISA="$refused" qemu-x86_64 -cpu "$cpu" "$probe" 2>&1 > /dev/null)
  status=$?
  err=$(echo "$err" | grep -v "^qemu-x86_64: warning")
  echo "  FOLAR_ISA=$refused: exit $status, $err"
  [ $status -eq 2 ] || fail "-cpu $cpu: FOLAR_ISA=$refused not refused"
  echo "$err" | grep -q "$text" || fail "-cpu $cpu: the refusal does not name $text"
}
run_cpu Nehalem sse4 avx2 "lacks AVX2"
run_cpu Haswell avx2 avx512 "lacks AVX-512"
echo "ok"
