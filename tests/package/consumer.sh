#!/usr/bin/env bash
# The SDK from outside the tree: install this build into a prefix inside the build folder, build
# examples/consumer/ against it with find_package(contimo 0.2), and run it against a contimod from that prefix.
#   consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
prefix=$build/sdk-prefix
out=$build/consumer-build
source "$(dirname "${BASH_SOURCE[0]}")/consumer_checks.sh"
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
test -f "$prefix/share/contimo/idl/contimo.idl"
test -f "$prefix/lib/cmake/contimo/contimoConfigVersion.cmake"
test -f "$prefix/include/contimo_client/client.hpp"

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Only the prefix: the consumer must not find anything of the source tree.
cmake -S "$src/examples/consumer" -B "$out" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "${launcher[@]}" >/dev/null
cmake --build "$out" -j2 >/dev/null
# The version file accepts 0.2 and refuses 0.1 and 0.3 (0.x: the same minor release only).
printf 'include("%s")\nmessage("${PACKAGE_VERSION_COMPATIBLE}")\n' \
       "$prefix/lib/cmake/contimo/contimoConfigVersion.cmake" >"$out/version-check.cmake"
compatible() {
  local major=${1%%.*} minor=${1#*.}
  cmake -DPACKAGE_FIND_VERSION="$1" -DPACKAGE_FIND_VERSION_MAJOR="$major" -DPACKAGE_FIND_VERSION_MINOR="$minor" \
        -DPACKAGE_FIND_VERSION_COUNT=2 -DCMAKE_SIZEOF_VOID_P=8 -P "$out/version-check.cmake" 2>&1
}
[ "$(compatible 0.2)" = TRUE ]
[ "$(compatible 0.1)" = FALSE ]
[ "$(compatible 0.3)" = FALSE ]

# A daemon from the installed prefix on a feature-test domain (160..229, chosen by pid like the C++ tests).
domain=$((160 + $$ % 70))
"$prefix/bin/contimod" --domain "$domain" --log-level warn &
daemon=$!
trap 'kill -KILL $daemon 2>/dev/null || true' EXIT
output=$("$out/contimo-consumer" "$domain")
echo "$output"
check_consumer_output "$output" "$src"
kill -TERM $daemon
wait $daemon
