#!/usr/bin/env bash
# Validates every shipped XML under configs/ (and examples/, if present) with xmllint against
# the schema its root element maps to in configs/schema/schemas.txt.
set -u
root=${1:?usage: validate_configs.sh SOURCE_DIR}
schema_dir="$root/configs/schema"
declare -A schema_of
while read -r element xsd; do
  [[ -z "$element" || "$element" == \#* ]] && continue
  schema_of[$element]=$xsd
done <"$schema_dir/schemas.txt"

checked=0
failed=0
while IFS= read -r -d '' file; do
  element=$(xmllint --xpath 'local-name(/*)' "$file" 2>/dev/null)
  if [[ -z "$element" ]]; then
    echo "FAIL $file: not well-formed XML" >&2
    xmllint --noout "$file" >&2
    failed=$((failed + 1))
    continue
  fi
  xsd=${schema_of[$element]:-}
  if [[ -z "$xsd" ]]; then
    echo "FAIL $file: no schema for root element <$element> in configs/schema/schemas.txt" >&2
    failed=$((failed + 1))
    continue
  fi
  if ! out=$(xmllint --noout --schema "$schema_dir/$xsd" "$file" 2>&1); then
    echo "FAIL $file:" >&2
    echo "$out" >&2
    failed=$((failed + 1))
  fi
  checked=$((checked + 1))
done < <(find "$root/configs" "$root/examples" -type f \( -name '*.xml' -o -name '*.urdf' \) \
           -not -path '*/schema/*' -print0 2>/dev/null)

echo "validated $checked files against configs/schema, $failed failed"
[[ $checked -gt 0 && $failed -eq 0 ]]
