#!/bin/bash
# Two sessions on one run directory: a second `photomodel run` (with --resume, or without) is
# started while the first is at 10 different moments (after k records, k = 0, 12, ..., 108 of 128;
# the second needs a second or two to reach the lock, so late moments may find the run done);
# it must be refused with exit 2 naming the first session's pid, or, if the first had finished,
# resume a finished run (exit 0) or refuse a non-empty directory (exit 2). Either way the first
# session must end with exit 0 and records identical to an uninterrupted run: none lost, none
# doubled. Usage: concurrent_sessions_test.sh PHOTOMODEL
PM=$1
source "$(dirname "$0")/fault_lib.sh"
cat > spec.json <<'SPEC'
{
  "name": "concurrent_sessions",
  "dataset": {"synthetic": {"cloths": ["No.1", "No.2"], "lux": [400, 700], "image_scale": 0.5}},
  "model": {"reference": {"light_source": "fluorescent", "lux": 700}},
  "optimizer": {"kind": "ga", "population": 40, "max_generations": 240, "stall_generations": 0},
  "trials": 16,
  "seed": 5
}
SPEC
TOTAL=128
"$PM" run spec.json --out full --jobs 1 --quiet >/dev/null
[ "$(wc -l < full/trials.jsonl)" -eq "$TOTAL" ] || { echo "uninterrupted run incomplete"; exit 1; }

records() { if [ -f cut/trials.jsonl ]; then wc -l < cut/trials.jsonl; else echo 0; fi; }
refused=0 after_finish=0
for moment in $(seq 0 9); do
  k=$((moment * 12))
  second_flags=(--resume)
  [ $((moment % 3)) -eq 2 ] && second_flags=()  # every third: a second fresh start
  rm -rf cut
  "$PM" run spec.json --out cut --jobs 1 --quiet >/dev/null 2>first.err &
  first=$!
  # The first must hold the lock (run.lock names its holder while held) and have k records.
  while { [ ! -s cut/run.lock ] || [ "$(records)" -lt "$k" ]; } && kill -0 "$first" 2>/dev/null; do
    sleep 0.002
  done
  set +e
  "$PM" run spec.json --out cut --jobs 1 --quiet "${second_flags[@]}" >/dev/null 2>second.err
  rc=$?
  wait "$first"
  first_rc=$?
  set -e
  [ "$first_rc" -eq 0 ] || { echo "moment $moment: the first session failed ($first_rc):"; cat first.err; exit 1; }
  if grep -q "in use by another session (pid $first on host " second.err; then
    [ "$rc" -eq 2 ] || { echo "moment $moment: refused with exit $rc, expected 2"; exit 1; }
    refused=$((refused + 1))
  elif [ "$rc" -eq 0 ] || grep -q "exists and is not empty" second.err; then
    after_finish=$((after_finish + 1))  # came after the first had released the directory
  else
    echo "moment $moment: unexpected exit $rc of the second session:"; cat second.err; exit 1
  fi
  same_records full/trials.jsonl cut/trials.jsonl
  doubled=$(python3 -c "import json,sys; ids=[json.loads(l)['trial_id'] for l in open('cut/trials.jsonl')]; print(len(ids)-len(set(ids)))")
  [ "$doubled" -eq 0 ] || { echo "moment $moment: $doubled trial(s) recorded twice"; exit 1; }
  echo "moment $moment (second session after >= $k records, ${second_flags[*]:-fresh}): exit $rc; $(records) records, identical"
done
# Enough moments must have met a running first session, or the test tested nothing. How many
# depends on the machine's speed and load (9 of 20 on the loaded 2-core VM when the test had 20
# moments 6 records apart); the earliest moments (k = 0, 12) meet it on any machine, so 2 is the
# bound that cannot flake on a fast idle one.
[ "$refused" -ge 2 ] || { echo "only $refused of 10 second sessions met a running first one"; exit 1; }
echo "concurrent_sessions_test: OK: 10 moments, $refused refused while the first ran, $after_finish after it finished; no record lost or doubled"
