#!/usr/bin/env bash
# Checks that every tracked C++ source is laid out as .clang-format says (clang-format in check
# mode; it changes nothing). Lists the files that differ and exits non-zero if there are any.
#   toolchain/check-format.sh          all tracked sources
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format.sh: clang-format is not installed (toolchain/install-deps.sh)" >&2; exit 2; }
bad=0
while IFS= read -r -d '' file; do
  if ! clang-format --dry-run -Werror "$file" >/dev/null 2>&1; then
    echo "check-format.sh: $file is not formatted (clang-format -i $file)"
    bad=$((bad + 1))
  fi
done < <(git ls-files -z '*.cpp' '*.hpp')
if [ "$bad" -gt 0 ]; then
  echo "check-format.sh: $bad file(s) differ from .clang-format" >&2
  exit 1
fi
echo "check-format.sh: every source follows .clang-format ($(clang-format --version | sed 's/.*version //'))"
