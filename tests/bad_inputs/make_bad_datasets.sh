#!/usr/bin/env bash
# Writes damaged copies of one tiny simulated dataset for the catalog (B/<case> in catalog.tsv):
# each copy has one fault, and a spec.json next to its manifest that runs an experiment on it.
# Usage: make_bad_datasets.sh PHOTOMODEL OUT_DIR BAD_FILES_DIR
set -euo pipefail
pm=$1 out=$2 files=$3
mkdir -p "$out"
cat > "$out/simulate.json" <<'JSON'
{"seed": 4, "cloths": ["No.3"], "light_sources": ["led"], "lux": [300],
 "model_conditions": [{"light_source": "led", "lux": 300}]}
JSON
"$pm" simulate "$out/simulate.json" --out "$out/good" --quiet >/dev/null
right=frames/No.3/led_300lx_r0_right.png
background=model/No.3/led_300lx_background.png
[ -f "$out/good/$right" ] && [ -f "$out/good/$background" ] \
  || { echo "make_bad_datasets: the simulator's file names changed" >&2; exit 1; }

damage() {  # damage NAME COMMAND...: a copy of the good dataset, then COMMAND run inside it
  local name=$1
  shift
  cp -r "$out/good" "$out/$name"
  (cd "$out/$name" && "$@")
  cat > "$out/$name/spec.json" <<'JSON'
{"name": "bad_dataset", "dataset": {"path": "."}, "model": {"reference": {"light_source": "led", "lux": 300}},
 "optimizer": {"kind": "ga", "population": 10, "max_generations": 2}, "trials": 1}
JSON
}
edit_manifest() {  # edit_manifest PYTHON_STATEMENT: applied to the parsed manifest `m`
  python3 -c "import json; m = json.load(open('manifest.json')); $1; json.dump(m, open('manifest.json', 'w'))"
}
damage manifest_malformed sh -c 'head -c 40 manifest.json > m && mv m manifest.json'
damage manifest_wrong_type edit_manifest 'm["frames"][0]["lux"] = "bright"'
damage manifest_unknown_key edit_manifest 'm["framez"] = []'
damage manifest_no_frames edit_manifest 'm["frames"] = []'
damage manifest_truth_frame edit_manifest 'm["frames"][0]["ground_truth_frame"] = "cloth"'
damage image_missing rm "$right"
damage image_empty truncate -s 0 "$right"
damage image_truncated truncate -s 300 "$right"
damage image_corrupt sh -c "printf '\\211PNG\\r\\n\\032\\nthis is not an image' > $right"
damage image_wrong_size cp "$files/half_size.png" "$right"
damage image_wrong_channels cp "$files/grey_alpha.png" "$right"
damage model_image_missing rm "$background"

# Not regular files: a FIFO would block a reader forever (nothing ever writes it).
mkfifo "$out/fifo.json" "$out/fifo.png"
damage image_fifo sh -c "rm $right && mkfifo $right"
# Over the size caps of engine/input_file.h: a 5 MiB spec (4 MiB cap) and a 2 MiB rig (1 MiB).
python3 -c "import sys; sys.stdout.write('{\"name\": \"huge\"' + ' ' * (5 << 20) + '}')" > "$out/huge_spec.json"
python3 -c "import sys; sys.stdout.write('{' + ' ' * (2 << 20) + '}')" > "$out/huge_rig.json"
# A list over the cap of 10000 lux values, and 20000 unknown keys (a message of over 1 MB uncapped).
python3 -c "
import json
print(json.dumps({'name': 'long_lux', 'dataset': {'synthetic': {}}, 'conditions': {'lux': list(range(1, 10002))}}))" > "$out/spec_long_lux.json"
python3 -c "
import json
spec = {'name': 'many_unknown', 'dataset': {'synthetic': {}}}
spec.update({'unknown_key_%05d' % i: 0 for i in range(20000)})
print(json.dumps(spec))" > "$out/spec_many_unknown.json"
# A run directory (what `run` writes first), for the writers that must never write into one.
mkdir -p "$out/run_dir"
echo '{"name": "fake"}' > "$out/run_dir/spec.resolved.json"
echo '{"spec_hash": "0123456789abcdef", "shard": "0/1"}' > "$out/run_dir/manifest.json"

# Two shards of one tiny run, and copies of shard 1 whose manifest was edited by hand: merge must
# refuse them as bad input (exit 2) naming the file and key, not fail (exit 1). A copy whose
# trials.jsonl has a key twice in its first record, for report.
cat > "$out/shard_spec.json" <<'JSON'
{"name": "tiny_shards", "dataset": {"path": "good"}, "model": {"reference": {"light_source": "led", "lux": 300}},
 "optimizer": {"kind": "ga", "population": 10, "max_generations": 2}, "trials": 2}
JSON
for k in 0 1; do
  "$pm" run "$out/shard_spec.json" --out "$out/shard_$k" --shard "$k/2" --quiet >/dev/null 2>&1
done
edit_shard() {  # edit_shard NAME PYTHON_STATEMENT: a copy of shard 1 with its manifest edited
  cp -r "$out/shard_1" "$out/$1"
  (cd "$out/$1" && edit_manifest "$2")
}
edit_shard shard_bad_shard 'm["shard"] = "one/2"'
edit_shard shard_total_text 'm["total_trials"] = "many"'
edit_shard shard_hash_number 'm["spec_hash"] = 7'
cp -r "$out/shard_0" "$out/run_duplicate_key"
python3 - "$out/run_duplicate_key/trials.jsonl" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(True)
lines[0] = lines[0].replace('{', '{"index": 0, ', 1)
open(sys.argv[1], 'w').write(''.join(lines))
PY
# And one whose first record has a symmetry centre of one coordinate (it needs [x, y]).
cp -r "$out/shard_0" "$out/run_short_centre"
python3 - "$out/run_short_centre/trials.jsonl" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines(True)
lines[0] = lines[0].replace('{', '{"symmetry_centre_mm": [1.5], ', 1)
open(sys.argv[1], 'w').write(''.join(lines))
PY
