#!/usr/bin/env bash
# Fails, naming each file, where a C++ source of the tree differs from what clang-format makes of
# it with the committed .clang-format (the style file matches the tree's style).
#   tests/style/check_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
fmt=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$fmt" ] || { echo "check_format: clang-format not found (scripts/deps.sh --test installs it)"; exit 1; }
mapfile -t files < <(find core plugins sdk tests -name '*.cpp' -o -name '*.hpp' | sort)
# One process for all files; --dry-run prints "FILE:LINE:COL: error: code should be clang-formatted".
report=$("$fmt" --style=file --dry-run "${files[@]}" 2>&1 | grep -o '^[^:]*:[0-9]*:[0-9]*: ' || true)
bad=$(printf '%s' "$report" | cut -d: -f1 | sort -u)
if [ -n "$bad" ]; then
  printf '%s\n' "$bad" | sed "s|^|check_format: differs from clang-format's layout: |"
  echo "check_format: fix with $fmt -i --style=file FILE"
fi
n=$(printf '%s' "$bad" | grep -c . || true)
echo "check_format: ${#files[@]} files, $n differ"
[ "$n" -eq 0 ]
