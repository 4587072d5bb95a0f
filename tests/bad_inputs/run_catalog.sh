#!/usr/bin/env bash
# Runs every case of catalog.tsv: each must exit 2, print its message fragment, and write nothing
# (no output file or run directory appears). Usage: run_catalog.sh PHOTOMODEL
set -u
pm="$1"
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../cli/cli_lib.sh"
scene="$work/scene"
"$pm" render --out-dir "$scene" >/dev/null
"$pm" model --background "$scene/model_background.png" --cloth "$scene/model_cloth.png" \
  --model-camera "$scene/model_camera.json" --out "$scene/model.json" >/dev/null
cases=0
while IFS=$'\t' read -r name command fragment; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  cases=$((cases + 1))
  scratch="$work/case_$name"
  mkdir -p "$scratch"
  command=${command//PM/$pm}
  command=${command//F\//$here/files/}
  command=${command//S\//$scene/}
  command=${command//W\//$scratch/}
  read -r -a argv <<<"$command"
  expect_exit 2 "$fragment" "$name" "${argv[@]}"
  if [ -n "$(ls -A "$scratch")" ]; then fail "$name: wrote $(ls "$scratch") despite the bad input"; fi
done < "$here/catalog.tsv"
echo "$cases bad inputs tried, $failures failed"
[ "$failures" -eq 0 ]
