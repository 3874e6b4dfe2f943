#!/usr/bin/env bash
# The standard each part needs, as a consumer meets it: a generated header
# (with the support header of runtime/include) compiles warning-free as
# C++17; the runtime (concepts) stops a C++17 build
# with a message that states C++20.
set -euo pipefail
cxx=$1
generated=$2
runtime=$3
eigen=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
for header in "$generated"/*.hpp; do
  printf '#include "%s"\nint main() { return 0; }\n' "$(basename "$header")" > consumer.cpp
  "$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I"$generated" -I"$runtime" consumer.cpp
done
printf '#include "kinsynth/runtime/runtime.hpp"\nint main() { return 0; }\n' > runtime_consumer.cpp
if "$cxx" -std=c++17 -fsyntax-only -I"$runtime" -I"$eigen" runtime_consumer.cpp 2> error.txt; then
  echo "the runtime compiled as C++17 without stating its requirement"; exit 1
fi
grep -q "kinsynth runtime needs C++20" error.txt
