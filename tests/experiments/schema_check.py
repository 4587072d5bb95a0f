#!/usr/bin/env python3
"""Every shipped experiment spec validates against experiments/schema.json, and the schema still
refuses what the program refuses (so an editor's squiggles agree with `photomodel run --check`).
Usage: schema_check.py SOURCE_DIR. Exit 77 (skipped) without python3-jsonschema."""
import glob
import json
import os
import sys

try:
    import jsonschema
except ImportError:
    print("skipped: python3-jsonschema is not installed")
    sys.exit(77)

source = sys.argv[1]
schema_path = os.path.join(source, "experiments", "schema.json")
with open(schema_path) as f:
    schema = json.load(f)
validator = jsonschema.Draft202012Validator(schema)
validator.check_schema(schema)

specs = sorted(glob.glob(os.path.join(source, "experiments", "*.json")) +
               glob.glob(os.path.join(source, "bench", "*.json")))
specs = [p for p in specs if os.path.basename(p) != "schema.json"]
failures = 0
for path in specs:
    with open(path) as f:
        spec = json.load(f)
    errors = sorted(validator.iter_errors(spec), key=lambda e: list(e.path))
    for e in errors:
        print(f"{os.path.relpath(path, source)}: {'.'.join(map(str, e.path)) or '(top)'}: {e.message}")
    failures += bool(errors)
print(f"{len(specs) - failures} of {len(specs)} shipped specs valid")

# What the program refuses, the schema must refuse too.
must_fail = {
    "unknown top-level key": {"name": "x", "dataset": {"simulate": {}}, "trails": 3},
    "optimizer name with a space": {"name": "x", "dataset": {"simulate": {}},
                                    "optimizers": {"a b": {"kind": "ga"}}},
    "empty optimizers": {"name": "x", "dataset": {"simulate": {}}, "optimizers": {}},
    "unknown optimizer kind": {"name": "x", "dataset": {"simulate": {}}, "optimizer": {"kind": "gaa"}},
    "mutation rate above 1": {"name": "x", "dataset": {"simulate": {}},
                              "optimizers": {"g": {"kind": "ga", "mutation_rate": 2}}},
    "name ..": {"name": "..", "dataset": {"simulate": {}}},
    "description a number": {"name": "x", "description": 42, "dataset": {"simulate": {}}},
    "unknown achromatic_points": {"name": "x", "dataset": {"simulate": {}}, "model": {"achromatic_points": "tone"}},
    "min_chroma 1": {"name": "x", "dataset": {"simulate": {}}, "model": {"min_chroma": 1}},
    "search_model a number": {"name": "x", "dataset": {"simulate": {}},
                              "optimizers": {"a": {"kind": "accurate", "search_model": 3}}},
}
for what, spec in must_fail.items():
    if validator.is_valid(spec):
        print(f"the schema accepts a spec the program refuses: {what}")
        failures += 1
sys.exit(1 if failures else 0)
