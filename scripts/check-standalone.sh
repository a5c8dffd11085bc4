#!/usr/bin/env bash
# Fails when a tracked file refers to the developers' working library beside the checkout: a
# user's clone has nothing beside it, so the build, the tests and a run must not
# read from there. Run by ctest (test `standalone_clone`).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  files=$(git ls-files)
else
  files=$(find . -type f -not -path './build*' -not -path './web/node_modules/*' -not -path './.git/*')
fi
# The pattern is written in two pieces so that this script does not match itself.
pattern='\.\.''/shared'
hits=$(printf '%s\n' "$files" | xargs grep -l "$pattern" || true)
if [[ -n "$hits" ]]; then
  echo "these files refer to the shared library beside the checkout, which a clone does not have:"
  printf '%s\n' "$hits"
  exit 1
fi
echo "no tracked file refers to the shared library beside the checkout"
