#!/usr/bin/env bash
# Installs Skate to a temporary prefix, moves the prefix (it must be relocatable), builds an
# out-of-tree plugin against it with find_package(Skate), and loads that plugin with the
# installed `skate` through SKATE_PLUGIN_PATH.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
mv "$work/prefix" "$work/moved"
prefix="$work/moved"
test -f "$prefix/lib/cmake/Skate/SkateConfig.cmake"
test -f "$prefix/lib/cmake/Skate/SkateConfigVersion.cmake"
test -f "$prefix/lib/pkgconfig/skate.pc"
test -f "$prefix/include/skate/version.h"

cmake -S "$source_dir/tests/install/out_of_tree" -B "$work/oot" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/oot" >"$work/build.log" || { cat "$work/build.log"; exit 1; }

# The moved install finds its own plugins, and the third-party one through SKATE_PLUGIN_PATH.
out=$(SKATE_PLUGIN_PATH="$work/oot" "$prefix/bin/skate" plugins)
echo "$out"
grep -q "oot::TinyFoot .*skate::SkateModel v3" <<<"$out"
grep -q "$prefix/lib/skate/plugins/libskate_skates.so" <<<"$out"
# pkg-config works from the moved prefix too.
includedir=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --variable=includedir skate)
test -f "$includedir/skate/version.h"
echo "out-of-tree plugin built against the relocated install and loaded"
