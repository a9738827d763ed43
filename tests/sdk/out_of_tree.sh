#!/usr/bin/env bash
# Out of tree, as a third party would (issue 9): install mimic into a temporary prefix,
# configure a separate CMake project with find_package(mimic), build the README's C++ SDK
# controller (copied from README.md's "Writing a plugin") and a plain-C plugin, build the C
# plugin again through pkg-config alone, and run a pipeline with each through --plugin-dir with
# the installed mimic, which must not see the build tree it came from.
# Usage: out_of_tree.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d /tmp/mimic_sdk_XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail() { echo "out_of_tree: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || { cat "$work/install.log"; fail "install failed"; }
for f in include/mimic/abi.h include/mimic/ext/state_space.h include/mimic/core/sdk/controller.hpp \
         lib/cmake/mimic/mimicConfig.cmake lib/cmake/mimic/mimicConfigVersion.cmake \
         lib/pkgconfig/mimic.pc bin/mimic lib/mimic/plugins/mimic_encoder_hmm.so; do
  [ -e "$prefix/$f" ] || fail "the install lacks $f"
done

# The README's C++ example, verbatim: the first ```cpp block after "### Writing a plugin".
awk '/^### Writing a plugin/{s=1} s&&/^```cpp/{c=1;next} c&&/^```/{exit} c{print}' \
  "$source/README.md" > "$work/damper.cpp"
grep -q MIMIC_EXPORT_CONTROLLER "$work/damper.cpp" || fail "no C++ example found in README.md"

cmake -S "$source/tests/sdk/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DDAMPER_SOURCE="$work/damper.cpp" \
  -DCMAKE_CXX_FLAGS="-Wall -Wextra -Wpedantic -Werror" -DCMAKE_C_FLAGS="-Wall -Wextra -Wpedantic -Werror" \
  > "$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure against the install failed"; }
cmake --build "$work/build" > "$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build against the install failed"; }
[ -f "$work/build/mimic_controller_damper.so" ] || fail "no mimic_controller_damper.so"
[ -f "$work/build/mimic_controller_damper_c.so" ] || fail "no mimic_controller_damper_c.so"

# The C plugin once more, through pkg-config and a C11 compiler alone.
mkdir -p "$work/pc"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
cflags=$(pkg-config --cflags mimic) || fail "pkg-config knows no mimic"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror -fPIC -shared -fvisibility=hidden $cflags \
  "$source/tests/sdk/damper_c.c" -o "$work/pc/mimic_controller_damper_c.so" || fail "cc with pkg-config failed"
[ "$(realpath "$(pkg-config --variable=plugindir mimic)")" = "$(realpath "$prefix/lib/mimic/plugins")" ] || fail "pkg-config plugindir"

mimic="$prefix/bin/mimic"
"$mimic" --version | grep -q "plugin ABI 2" || fail "mimic --version"
# The installed host sees its prefix, never the build tree, and warns of no shadowing.
plugins=$("$mimic" plugins 2>&1)
echo "$plugins" | grep -q "$prefix/lib/mimic/plugins/mimic_encoder_hmm.so" || { echo "$plugins"; fail "installed plugins not found"; }
if echo "$plugins" | grep -q "$build"; then echo "$plugins"; fail "the installed mimic searched the build tree"; fi
if echo "$plugins" | grep -qi "shadowed"; then echo "$plugins"; fail "shadowing warnings"; fi

for case in "damper:$work/build" "damper_c:$work/build" "damper_c:$work/pc"; do
  id=${case%%:*}
  dir=${case#*:}
  out="$work/run_${id}_$(basename "$dir")"
  log=$("$mimic" run --plugin-dir "$dir" --set controller.plugin="$id" --out "$out" 2>&1) \
    || { echo "$log"; fail "run with $id from $dir failed"; }
  grep -q "\"controller\": \"$id\"" "$out/metrics.json" || fail "$id did not run"
  if echo "$log" | grep -qi "shadowed"; then echo "$log"; fail "shadowing warnings"; fi
done
echo "out_of_tree: the SDK builds and runs plugins against the installed prefix"
