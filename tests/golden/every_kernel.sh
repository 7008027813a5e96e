#!/usr/bin/env bash
# The golden files through every sensing kernel this machine runs (MEDEA_SENSING_KERNEL=4, avx2,
# avx512): each kernel must write the very logs the default one writes, and verify them.
#   tests/golden/every_kernel.sh PATH/TO/medea
set -uo pipefail
medea=$(realpath "$1")
cd "$(dirname "$0")/../.."
ran=0
failed=0
for kernel in 4 avx2 avx512; do
  if ! MEDEA_SENSING_KERNEL=$kernel "$medea" --version > /dev/null 2> /tmp/medea-kernel.$$; then
    echo "kernel $kernel: skipped ($(cat /tmp/medea-kernel.$$))"
    continue
  fi
  ran=$((ran + 1))
  version=$(MEDEA_SENSING_KERNEL=$kernel "$medea" --version)
  case "$kernel:$version" in
    "4:"*"(sensing kernel: 4 lanes)" | "avx2:"*"(AVX2))" | "avx512:"*"(AVX-512, 256-bit))") ;;
    *) failed=$((failed + 1)); echo "kernel $kernel: medea says it runs another: $version" ;;
  esac
  if MEDEA_SENSING_KERNEL=$kernel tests/golden/run_golden.sh "$medea" > /tmp/medea-kernel.$$ 2>&1; then
    echo "kernel $kernel: $(tail -n 1 /tmp/medea-kernel.$$)"
  else
    failed=$((failed + 1))
    echo "kernel $kernel: FAILED"
    cat /tmp/medea-kernel.$$
  fi
done
rm -f /tmp/medea-kernel.$$
echo "every kernel: $ran kernels ran the golden files, $failed failed"
[ "$ran" -ge 1 ] && [ "$failed" -eq 0 ]
