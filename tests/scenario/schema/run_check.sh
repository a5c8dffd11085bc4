#!/usr/bin/env bash
# ctest scenario_schema: every example scenario validates against docs/scenario.schema.json, and a
# scenario with a misspelt key does not. Needs node and the npm packages of this folder (npm ci,
# done by scripts/build.sh); without them the test is skipped (code 77), or fails when CI is set.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
if ! command -v node > /dev/null || [[ ! -d "$here/node_modules/ajv" ]]; then
  echo "node or ajv missing: run 'npm ci' in tests/scenario/schema (scripts/build.sh does)" >&2
  [[ -n "${CI:-}" ]] && exit 1
  exit 77
fi
shopt -s nullglob
# The scenarios among the examples (a study file, hsri3d_study: 1, is another format).
examples=()
for f in "$root"/examples/*.yaml; do
  grep -q '^hsri3d_scenario:' "$f" && examples+=("$f")
done
((${#examples[@]})) || { echo "no examples/*.yaml" >&2; exit 1; }
node "$here/validate.mjs" "$root/docs/scenario.schema.json" "${examples[@]}" || exit 1
node "$here/validate.mjs" --expect-invalid "$root/docs/scenario.schema.json" \
  "$root/tests/fixtures/scenarios/misspelt_key.yaml" || exit 1
