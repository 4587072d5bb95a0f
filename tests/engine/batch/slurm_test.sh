#!/bin/bash
# `photomodel slurm` on a real Slurm cluster (scripts/slurm_one_node.sh starts one on localhost):
# the sharded run through sbatch (job array + dependent merge) must equal the local run.
# Exits 77 (skipped) when no cluster answers. Usage: slurm_test.sh PHOTOMODEL
set -euo pipefail
PM=$1
if ! command -v sbatch > /dev/null || ! sinfo -h > /dev/null 2>&1; then
  echo "no Slurm cluster (run scripts/slurm_one_node.sh as root): skipped"
  exit 77
fi
WORK=$(mktemp -d /tmp/photomodel_slurm_XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
cat > spec.json <<'SPEC'
{
  "name": "slurm_test",
  "dataset": {"synthetic": {"cloths": ["No.1", "No.2"], "lux": [400, 700], "image_scale": 0.5}},
  "optimizer": {"kind": "ga", "population": 30, "max_generations": 40},
  "trials": 5,
  "seed": 99,
  "distributions": {"cloths": ["No.2"], "light_sources": ["led"], "lux": [700],
                    "xy": {"x_mm": [-10, 10, 5], "y_mm": [-10, 10, 5]}, "angle": {"axes": ["z"], "angle_deg": [-20, 20, 10]}}
}
SPEC
"$PM" run spec.json --out local --jobs 2 --quiet
"$PM" slurm spec.json --array 3 --cpus-per-task 1 --out "$WORK/cluster"
"$WORK/cluster.slurm/submit.sh"
for _ in $(seq 1 300); do
  if [ -f cluster/status.json ] && grep -q '"done"' cluster/status.json; then break; fi
  sleep 1
done
[ -f cluster/status.json ] || { echo "the merge job did not finish"; cat "$WORK"/cluster.slurm/logs/* || true; exit 1; }
python3 - local/trials.jsonl cluster/trials.jsonl <<'PY'
import json, sys
def load(p):
    out = []
    for line in open(p):
        r = json.loads(line); r.pop("wall_seconds"); r.pop("cpu_seconds"); out.append(r)
    return out
a, b = load(sys.argv[1]), load(sys.argv[2])
if a != b: sys.exit("the Slurm run differs from the local run (%d vs %d records)" % (len(a), len(b)))
print("slurm run equals local run: %d records" % len(a))
PY
diff -r local/distributions cluster/distributions
echo "slurm_test: OK"
