#!/usr/bin/env bash
# Checks the objects of one per-ISA kernel unit (CMake's folar_isa_objects) for what could let its
# instructions run where the CPU lacks them, or change bits:
#   1. every global or weak symbol it defines must carry the ISA's namespace (Highway's target
#      namespace, e.g. N_AVX3) in its mangled name: a lane-typed template instantiation or the
#      unit's kernel table (DW.ref.__gxx_personality_v0, a pointer to the C++ exception
#      personality routine that any object with unwind tables may hold, is data and allowed). Anything else (a float instantiation, a std:: or glm inline function
#      that was not inlined) is a COMDAT/weak definition the linker may pick for the whole
#      program, executing this ISA's instructions on a CPU without it;
#   2. no fused multiply-add and no approximate reciprocal (square root) instruction: the scalar
#      path rounds every product and quotient;
#   3. no instruction beyond the ISA: SSE4 objects use no VEX/EVEX encoding, AVX2 objects no
#      ZMM or mask register;
#   4. AVX2 objects: no gather indexed by ymm4/xmm4, which QEMU 7.2's TCG decodes as "no index"
#      (core/simd/hwy_lanes.h), so that tests/qemu_isa_test.sh can compare bits.
# Usage: check_isa_objects.sh <sse4|avx2|avx512> <object>...   Exit status 1 names each failure.
set -uo pipefail
isa="$1"
shift
case "$isa" in
  sse4) marker=N_SSE4 ;;
  avx2) marker=N_AVX2 ;;
  avx512) marker=N_AVX3 ;;
  *) echo "check_isa_objects: unknown ISA '$isa'" >&2; exit 2 ;;
esac
[ $# -gt 0 ] || { echo "check_isa_objects: no objects given" >&2; exit 2; }

status=0
for obj in "$@"; do
  [ -f "$obj" ] || { echo "FAIL $obj: no such object"; status=1; continue; }
  # 1. Global and weak definitions (nm types in upper case, 'u' unique, 'i' ifunc).
  bad=$(nm --defined-only "$obj" | awk -v m="$marker" '
    { type = $(NF-1); name = $NF }
    type ~ /^[A-Zui]$/ && index(name, m) == 0 && name != "DW.ref.__gxx_personality_v0" { print name }')
  if [ -n "$bad" ]; then
    echo "FAIL $obj: global or weak symbols not specific to $isa (the linker may use them anywhere):"
    echo "$bad" | c++filt | sed 's/^/    /'
    status=1
  fi
  count=$(nm --defined-only "$obj" | awk -v m="$marker" '{ type = $(NF-1) } type ~ /^[A-Zui]$/ { n++ } END { print n + 0 }')

  # 2. and 3. The instructions.
  dis=$(objdump -d --no-show-raw-insn "$obj" | awk -F'\t' 'NF >= 2 { print $2 }')
  fused=$(echo "$dis" | grep -E '^(vf(n)?m(add|sub|addsub|subadd)[0-9]*[a-z]*|v?rcp[a-z0-9]*|v?rsqrt[a-z0-9]*)\b' | sort | uniq -c)
  if [ -n "$fused" ]; then
    echo "FAIL $obj: fused multiply-add or approximate reciprocal instructions:"
    echo "$fused" | sed 's/^/    /'
    status=1
  fi
  case "$isa" in
    sse4) beyond=$(echo "$dis" | grep -E '%[yz]mm|^v[a-z]' | awk '{ print $1 }' | sort | uniq -c) ;;
    avx2) beyond=$(echo "$dis" | grep -E '%zmm|%k[0-7]|\{1to' | awk '{ print $1 }' | sort | uniq -c) ;;
    *) beyond="" ;;
  esac
  if [ -n "$beyond" ]; then
    echo "FAIL $obj: instructions beyond $isa:"
    echo "$beyond" | sed 's/^/    /'
    status=1
  fi
  if [ "$isa" = avx2 ]; then
    vsib4=$(echo "$dis" | grep -E 'gather.*,%[xy]mm4,' | sort | uniq -c)
    if [ -n "$vsib4" ]; then
      echo "FAIL $obj: gathers indexed by ymm4 (wrong under QEMU 7.2, see core/simd/hwy_lanes.h):"
      echo "$vsib4" | sed 's/^/    /'
      status=1
    fi
  fi
  [ $status -eq 0 ] && echo "ok   $obj: $count global/weak symbols, all $marker-specific; no FMA, no approximation, nothing beyond $isa"
done
exit $status
