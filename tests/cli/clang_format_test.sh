#!/usr/bin/env bash
# Every C++ file of the project is formatted by the repository's .clang-format.
set -eu
clang_format=$1
root=$2
cd "$root"
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find . -name '*.cpp' -o -name '*.h')
"$clang_format" --dry-run --Werror $files
echo "$(echo "$files" | wc -l) files formatted"
