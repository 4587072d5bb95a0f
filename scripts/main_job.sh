#!/usr/bin/env bash
# The main job: until the experiment runner lands, the built-in synthetic example.
set -euo pipefail
cd "$(dirname "$0")/.."
build/release/apps/photomodel/photomodel estimate --demo
