#!/bin/bash
# An output directory on a read-only file system (a read-only tmpfs: root ignores permission
# bits) must give a clear error naming the directory and exit 2, for a new RUN_DIR inside it and
# for the mount point itself. Needs root to mount (else exit 77). Usage: read_only_test.sh PHOTOMODEL
PM=$1
source "$(dirname "$0")/fault_lib.sh"
require_tmpfs ro ro,size=1m
for out in ro/run ro; do
  set +e; "$PM" run spec.json --out "$out" --quiet >/dev/null 2>run.err; rc=$?; set -e
  echo "--out $out: exit $rc: $(cat run.err)"
  [ "$rc" -eq 2 ] || { echo "expected exit 2"; exit 1; }
  # The message's path is the directory or a file directly in it ("ro/spec.resolved.json: ...").
  grep -qE -- "error: $out(/[^/ :]+)?: " run.err && grep -qi "read-only" run.err || { echo "the message does not name the read-only directory"; exit 1; }
done
echo "read_only_test: OK"
