#!/usr/bin/env bash
# Every committed results page is what `aerl report` makes of its committed runs: for each
# results/<name>/report/, the report of results/<name>'s committed runs is made again (a run
# still going in the checkout is left out: data/scripts/committed_runs.sh) and its report.md and
# data/figures.json (what the figures are drawn from) compared with the committed ones.
# Usage: results_pages_test.sh SOURCE_DIR AERL_BINARY
set -euo pipefail
src=$(realpath "$1") aerl=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$src/data/scripts/committed_runs.sh" "$src" "$tmp/tree"
cd "$tmp/tree"
export AERL_DATA_DIR=$src/data
pages=0 stale=()
for page in results/*/report/report.md; do
  [ -e "$page" ] || continue
  name=${page%/report/report.md}
  "$aerl" report "$name" --out "$tmp/$pages" >/dev/null 2>"$tmp/$pages.err" || {
    cat "$tmp/$pages.err" >&2
    stale+=("$name (aerl report failed)")
    continue
  }
  for file in report.md data/figures.json; do
    if ! cmp -s "$tmp/$pages/$file" "$src/$name/report/$file"; then
      diff -u "$src/$name/report/$file" "$tmp/$pages/$file" | head -20 >&2 || true
      stale+=("$name/report/$file")
    fi
  done
  pages=$((pages + 1))
done
if [ "$pages" -eq 0 ]; then
  echo "results_pages_test: no results page under $src/results" >&2
  exit 1
fi
if [ ${#stale[@]} -gt 0 ]; then
  printf 'results_pages_test: not what aerl report makes of the committed runs (./run.sh results remakes them): %s\n' "${stale[@]}" >&2
  exit 1
fi
echo "results_pages_test: $pages results pages match their runs"
