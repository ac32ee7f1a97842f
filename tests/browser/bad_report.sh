#!/usr/bin/env bash
# skate view on a folder that is no report: exit 2 and a message naming the missing file.
set -uo pipefail
bin=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
out=$("$bin/skate" view "$dir" 2>&1); code=$?
echo "$out"
[[ $code -eq 2 ]] || { echo "FAIL expected exit 2, got $code"; exit 1; }
[[ "$out" == *"provenance.json"* ]] || { echo "FAIL the message does not name provenance.json"; exit 1; }
echo "ok"
