#!/usr/bin/env bash
# clang-format over every *.cpp / *.hpp tracked by git (build directories excluded).
# Usage: scripts/format.sh check   — report unformatted files, exit 1 if any (make format-check)
#        scripts/format.sh fix     — rewrite them in place (make format)
# CLANG_FORMAT overrides the binary (default: clang-format).
set -euo pipefail

mode=${1:-check}
clang_format=${CLANG_FORMAT:-clang-format}
cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "format.sh: $clang_format not found; run scripts/install-deps.sh (Debian package clang-format)" >&2
  exit 1
fi

files=()
while IFS= read -r -d '' f; do
  # tracked but deleted in the working tree: nothing to format
  [[ -f "$f" ]] && files+=("$f")
done < <(git ls-files -z -- '*.cpp' '*.hpp' ':(exclude)build*/*')

if [[ ${#files[@]} -eq 0 ]]; then
  exit 0
fi

case "$mode" in
  check)
    if ! printf '%s\0' "${files[@]}" | xargs -0 "$clang_format" --dry-run --Werror; then
      echo "format.sh: some files are not clang-formatted; run 'make format' (or $clang_format -i FILE)" >&2
      exit 1
    fi
    ;;
  fix)
    printf '%s\0' "${files[@]}" | xargs -0 "$clang_format" -i
    ;;
  *)
    echo "usage: $0 check|fix" >&2
    exit 2
    ;;
esac
