#!/usr/bin/env bash
# Issue 15's targets on the main job's spec under other seeds (docs/lab_fit.md, "How sure the
# targets are"): for each GA_SEED:SIMULATOR_SEED pair, the spec with that GA seed and that
# dataset.simulate seed (its fitness distributions left out), run and reported, then one line per
# pair with the seven targets and a line with each target's mean and spread over the pairs.
#   bench/lab_twin_seeds.sh [SPEC] [OUT_DIR] [PAIRS...]     (about 1 min per pair on 2 cores)
# A probe of one change to the lab or the fitness, without editing a file: SIMULATE='{JSON}' is
# merged into the spec's dataset.simulate and FITNESS='{JSON}' into its fitness, objects key by key
# (over a preset, as the simulator merges a spec's keys over it), e.g.
#   SIMULATE='{"camera": {"white_balance": {"mode": "auto"}}}' bench/lab_twin_seeds.sh "" OUT 2019:1
set -euo pipefail
cd "$(dirname "$0")/.."
spec=${1:-experiments/paper_illumination.json}
[ -n "$spec" ] || spec=experiments/paper_illumination.json
out=${2:-$(mktemp -d)}
shift $(( $# > 2 ? 2 : $# ))
pairs=("$@")
[ ${#pairs[@]} -gt 0 ] || pairs=(2019:1 7:2 2022:3 2023:4 2024:5)
pm=${BUILD_DIR:-build/release}/apps/photomodel/photomodel
mkdir -p "$out"
for pair in "${pairs[@]}"; do
  ga=${pair%%:*} sim=${pair##*:}
  dir="$out/ga${ga}_sim${sim}"
  SIMULATE=${SIMULATE:-} FITNESS=${FITNESS:-} python3 - "$spec" "$ga" "$sim" "$out/ga${ga}_sim${sim}.json" <<'PY'
import json, os, sys
spec, ga, sim, path = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]

def merge(base, extra):
    for key, value in extra.items():
        if isinstance(value, dict) and isinstance(base.get(key), dict):
            merge(base[key], value)
        else:
            base[key] = value

def overrides(name):
    text = os.environ.get(name, "")
    try:
        value = json.loads(text) if text else {}
    except json.JSONDecodeError as e:
        sys.exit(f"lab_twin_seeds.sh: {name}: not JSON: {e}")
    if not isinstance(value, dict):
        sys.exit(f"lab_twin_seeds.sh: {name}: expected a JSON object, got {text}")
    return value

d = json.load(open(spec))
d["$schema"] = os.path.abspath(os.path.join(os.path.dirname(spec), d.get("$schema", "schema.json")))
d.pop("distributions", None)
d["seed"] = ga
simulate = d.setdefault("dataset", {}).setdefault("simulate", {})
merge(simulate, overrides("SIMULATE"))
merge(d.setdefault("fitness", {}), overrides("FITNESS"))
simulate["seed"] = sim
json.dump(d, open(path, "w"), indent=1)
PY
  # An existing run directory is resumed; photomodel run refuses one made from another spec.
  resume=()
  [ -d "$dir" ] && resume=(--resume)
  "$pm" run "$out/ga${ga}_sim${sim}.json" --out "$dir" --jobs 2 --quiet "${resume[@]}" > /dev/null
  "$pm" report "$dir" --sections lab_twin > /dev/null
done
python3 - "$out" "${pairs[@]}" <<'PY'
import csv, os, statistics, sys
out, pairs = sys.argv[1], sys.argv[2:]
names = ["C1", "mean fl", "mean LED", "fl - LED", "Spearman", "RMS fl", "RMS LED"]
values = {n: [] for n in names}
print("| GA seed : simulator seed | " + " | ".join(names) + " | met |")
print("|---" * (len(names) + 2) + "|")
for pair in pairs:
    ga, sim = pair.split(":")
    rows = list(csv.DictReader(open(os.path.join(out, f"ga{ga}_sim{sim}", "report", "tables", "lab_twin_targets.csv"))))
    cells = []
    for n, r in zip(names, rows):
        v = float(r["value"])
        values[n].append(v)
        text = f"{v:.0f}" if n == "C1" else f"{v:+.3f}" if n in ("fl - LED", "Spearman") else f"{v:.3f}"
        cells.append(text if r["met"] == "yes" else text + " (no)")
    print(f"| {pair} | " + " | ".join(cells) + f" | {sum(r['met'] == 'yes' for r in rows)} of {len(rows)} |")
if len(pairs) > 1:
    print("| mean (sd) | " + " | ".join(
        f"{statistics.mean(v):.3f} ({statistics.stdev(v):.3f})" for v in values.values()) + " | |")
PY
