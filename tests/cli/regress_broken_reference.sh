#!/usr/bin/env bash
# `skate regress` on broken reference tables (configs/reference): each is refused before any run,
# exit non-zero, naming the file, the line and what was expected; the shipped tables load (a
# gait without paper numbers, ice, leaves its cells empty).
#   regress_broken_reference.sh SKATE SOURCE_DIR
set -euo pipefail
skate=$1 source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
check() {  # check NAME FILE SED_EXPR EXPECTED: FILE edited by SED_EXPR must be refused naming EXPECTED
  local name=$1 file=$2 expr=$3 expected=$4 rc=0
  rm -rf "$work/configs" && cp -r "$source_dir/configs" "$work/configs"
  sed -i "$expr" "$work/configs/reference/$file"
  "$skate" regress --configs "$work/configs" --report "$work/$name" --only no_such_scenario \
    >"$work/$name.out" 2>&1 || rc=$?
  if [[ $rc -eq 0 ]]; then
    echo "FAILED: $name: accepted"
    status=1
  elif ! grep -qF -- "$expected" "$work/$name.out" || [[ -d "$work/$name/runs" ]]; then
    echo "FAILED: $name: expected '$expected' and no run: $(cat "$work/$name.out")"
    status=1
  else
    echo "ok: $name: exit $rc, $(head -c 200 "$work/$name.out")"
  fi
}
check bad_number paper_table1.csv '2s/,13.68,/,13.6x8,/' \
  "paper_table1.csv:2: field 3 (power_mean): expected a number or nothing, got '13.6x8'"
check gait_with_underscore paper_table1.csv '3s/^static,/static_walk,/' \
  "paper_table1.csv:3: expected a gait name without '_', got 'static_walk'"
check empty_band cot_bands.csv '2s/^cot_skating,0,/cot_skating,,/' \
  "cot_bands.csv:2: field 2 (min): expected a number, got ''"
check short_row cot_bands.csv '3s/.*/cot_ice,0/' "cot_bands.csv:3: expected 4 fields"
# The shipped tables load: the run stops only at the missing scenario.
rc=0
"$skate" regress --configs "$source_dir/configs" --report "$work/shipped" --only no_such_scenario \
  >"$work/shipped.out" 2>&1 || rc=$?
if [[ $rc -eq 0 ]] || ! grep -q "no scenarios in" "$work/shipped.out"; then
  echo "FAILED: shipped tables: $(cat "$work/shipped.out")"
  status=1
else
  echo "ok: shipped tables load ($(head -c 160 "$work/shipped.out"))"
fi
exit $status
