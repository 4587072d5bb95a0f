#!/usr/bin/env bash
# The README's second command: build (incrementally) and run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ctest --preset release -j2
