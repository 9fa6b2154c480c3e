#!/usr/bin/env bash
# Every C++ source is as clang-format (.clang-format: Google, 100 columns) writes it.
# usage: test_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
command -v clang-format >/dev/null || { echo "test_format: clang-format is not installed (scripts/install-deps.sh)"; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find core particles continuum coupling app python tests bench examples -name '*.[ch]pp')
clang-format --dry-run -Werror "${files[@]}"
echo "test_format: ${#files[@]} files formatted"
