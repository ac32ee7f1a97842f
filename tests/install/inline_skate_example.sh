#!/usr/bin/env bash
# The out-of-tree example examples/inline_skate against an installed, relocated Skate:
#
#   inline_skate_example.sh BUILD_DIR SOURCE_DIR run   builds it, lists it with the installed
#       `skate plugins`, checks its robot config and runs its scenario with the installed
#       `skate run` through SKATE_PLUGIN_PATH; the scenario's pass criteria must hold.
#   inline_skate_example.sh BUILD_DIR SOURCE_DIR abi   builds it "against another SDK" (ABI
#       version 99); `skate plugins` and `skate check` must refuse it naming both versions.
set -euo pipefail
build_dir=$1
source_dir=$2
mode=${3:-run}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" >"$work/install.log"
mv "$work/prefix" "$work/moved"  # relocatable: nothing may remember where it was installed
prefix="$work/moved"

flags=()
[[ $mode == abi ]] && flags=(-DCMAKE_CXX_FLAGS=-DSKATE_SDK_ABI_VERSION_OVERRIDE=99)
cmake -S "$source_dir/examples/inline_skate" -B "$work/example" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "${flags[@]}" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
plugin="$work/example/libinline_skate.so"
test -f "$plugin"
configs="$work/example/configs"
export SKATE_PLUGIN_PATH="$work/example"

# `skate plugins` exits 0 as long as one library is usable (the installed ones are).
out=$("$prefix/bin/skate" plugins)
echo "$out"
# The SDK's own ABI version, from its first line ("Skate 0.1.0, SDK ABI version N").
abi=$(sed -n '1s/.*SDK ABI version \([0-9]*\).*/\1/p' <<<"$out")
[[ -n $abi ]] || { echo "FAIL: skate plugins does not say its SDK ABI version"; exit 1; }

if [[ $mode == abi ]]; then
  grep -A1 -F "$plugin" <<<"$out" | grep -q "unusable: .*built against Skate SDK ABI version 99, but this program uses SDK ABI version $abi" ||
    { echo "FAIL: skate plugins did not refuse the ABI-99 build naming both versions"; exit 1; }
  if check=$("$prefix/bin/skate" check "$configs/anymal_b_inline.xml" 2>&1); then
    echo "$check"; echo "FAIL: skate check accepted a plugin built against ABI version 99"; exit 1
  fi
  echo "$check"
  grep -q "SDK ABI version 99, but this program uses SDK ABI version $abi" <<<"$check" ||
    { echo "FAIL: skate check's message does not name both ABI versions"; exit 1; }
  grep -q "no plugin class 'inline::InlineSkate'" <<<"$check"
  echo "the ABI-99 build of the example is refused, naming both versions"
  exit 0
fi

grep -q "^$plugin (inline_skate, SDK .*, ABI $abi)" <<<"$out"
grep -q "inline::InlineSkate .*skate::SkateModel v3" <<<"$out"
grep -q "$prefix/lib/skate/plugins/libskate_skates.so" <<<"$out"
"$prefix/bin/skate" check "$configs/anymal_b_inline.xml"

# The scenario through the installed front end: skate-sim and skate-host from the moved prefix
# (they find their DDS profiles and built-in plugins relative to themselves), the skate model
# from SKATE_PLUGIN_PATH. Exit 0 only when every pass criterion holds and nothing fell.
cd "$work"
status=0
"$prefix/bin/skate" run "$configs/inline_straight.xml" --quiet --report "$work/report" \
  >"$work/summary.json" || status=$?
cat "$work/summary.json"
if [[ $status -ne 0 ]]; then
  echo "FAIL: skate run exited $status"
  [[ -n ${SKATE_TEST_KEEP_REPORT:-} ]] && cp -r "$work/report" "$SKATE_TEST_KEEP_REPORT"
  exit 1
fi
jq -e '.pass and .fell == 0' "$work/summary.json" >/dev/null
echo "the inline skate skated its scenario from a relocated install"
