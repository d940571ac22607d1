#!/usr/bin/env bash
# Copies the results git tracks under SOURCE_DIR/results into DEST/results, so that a results
# page is made of the committed runs only: a run still going in the checkout (untracked) is left
# out. Outside a git checkout every file under results/ is copied.
# Usage: committed_runs.sh SOURCE_DIR DEST
set -euo pipefail
src=$1 dest=$2
mkdir -p "$dest"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  (cd "$src" && git ls-files -z results | xargs -0 -r cp --parents -t "$dest")
else
  cp -a "$src/results" "$dest/"
fi
