#!/usr/bin/env bash
# Runs every case of catalog.tsv: each must exit 2 and print its message fragment. Each runs with
# its scratch directory as the working directory; afterwards that directory may hold nothing but
# the run directory W/run (a `run` that fails mid-way keeps it, resumable), and no file may have
# appeared or changed among the inputs. Usage: run_catalog.sh PHOTOMODEL
set -u
pm="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"  # absolute: cases run in their own directory
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/../cli/cli_lib.sh"
scene="$work/scene"
bad="$work/datasets"
"$pm" render --out-dir "$scene" >/dev/null
"$pm" model --background "$scene/model_background.png" --cloth "$scene/model_cloth.png" \
  --model-camera "$scene/model_camera.json" --out "$scene/model.json" >/dev/null
"$here/make_bad_datasets.sh" "$pm" "$bad" "$here/files" || fail "make_bad_datasets.sh"
inputs_state() {  # the session locks (run.lock) are the runner's, not inputs
  find "$here/files" "$scene" "$bad" ! -name run.lock -printf '%p %s %T@\n' | sort; }
before=$(inputs_state)
# Bad input gets the project's message, not a decoder's or capture library's own lines (issue 14).
FORBIDDEN_OUTPUT='^(libpng (error|warning)|\[ *(WARN|ERROR):|.*GStreamer-(WARNING|CRITICAL))'
cases=0
while IFS=$'\t' read -r name command fragment; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  cases=$((cases + 1))
  scratch="$work/case_$name"
  mkdir -p "$scratch"
  # Placeholders only at the start of a word: a random temporary path may contain "B/" or "PM".
  read -r -a words <<<"$command"
  argv=()
  for w in "${words[@]}"; do
    case "$w" in
      PM) w=$pm ;;
      F/*) w=$here/files/${w#F/} ;;
      S/*) w=$scene/${w#S/} ;;
      B/*) w=$bad/${w#B/} ;;
      W/*) w=$scratch/${w#W/} ;;
    esac
    argv+=("$w")
  done
  cd "$scratch"
  expect_exit 2 "$fragment" "$name" "${argv[@]}"
  cd "$work"
  stray=$(find "$scratch" -mindepth 1 -maxdepth 1 ! -name run)
  if [ -n "$stray" ]; then fail "$name: wrote $stray outside the run directory"; fi
  if [ "$(inputs_state)" != "$before" ]; then
    fail "$name: changed the input files"
    before=$(inputs_state)
  fi
done < "$here/catalog.tsv"
echo "$cases bad inputs tried, $failures failed"
[ "$failures" -eq 0 ]
