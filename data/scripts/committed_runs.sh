#!/usr/bin/env bash
# Copies the results of the checkout's last commit under SOURCE_DIR/results into DEST/results, so
# that a results page is made of the committed runs only: a run still going in the checkout, new
# (untracked) or made anew over a committed one (modified), is left out. Outside a git checkout
# every file under results/ is copied.
# Usage: committed_runs.sh SOURCE_DIR DEST
set -euo pipefail
src=$1 dest=$2
mkdir -p "$dest"
if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git -C "$src" archive --format=tar HEAD -- results | tar -x -C "$dest"
else
  cp -a "$src/results" "$dest/"
fi
