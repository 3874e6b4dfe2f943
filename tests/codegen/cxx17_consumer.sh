#!/usr/bin/env bash
# The standard each part needs, as a consumer meets it: a generated header
# (with the support header of runtime/include) compiles warning-free as
# C++17, its entry points instantiated in float and double, with the
# compiler of the build and with Clang where there is one (a fifth
# argument); the runtime (concepts) stops a C++17 build with a message that
# states C++20.
set -euo pipefail
cxx=$1
generated=$2
runtime=$3
eigen=$4
compilers=("$cxx")
if [ $# -ge 5 ] && [ -n "$5" ]; then compilers+=("$5"); fi
here=$(cd "$(dirname "$0")" && pwd)  # instantiate_entry_points.hpp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
for header in "$generated"/*.hpp; do
  name=$(basename "$header" .hpp)
  cat > consumer.cpp <<CONSUMER
#include "$name.hpp"
#include "instantiate_entry_points.hpp"
int main() {
  instantiate_entry_points<kinsynth::generated::$name::Kinematics, double>();
  instantiate_entry_points<kinsynth::generated::$name::Kinematics, float>();
}
CONSUMER
  for compiler in "${compilers[@]}"; do
    "$compiler" -std=c++17 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I"$generated" -I"$runtime" -I"$here" consumer.cpp
  done
done
printf '#include "kinsynth/runtime/runtime.hpp"\nint main() { return 0; }\n' > runtime_consumer.cpp
if "$cxx" -std=c++17 -fsyntax-only -I"$runtime" -I"$eigen" runtime_consumer.cpp 2> error.txt; then
  echo "the runtime compiled as C++17 without stating its requirement"; exit 1
fi
grep -q "kinsynth runtime needs C++20" error.txt
