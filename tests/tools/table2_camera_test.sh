#!/usr/bin/env bash
# tools/table2-camera: --dry-run lists the data stages and ablate's steps; --keep copies only the
# row-seeds whose closed loop is done, without the resume state or traces; a run restores a kept
# row-seed its output has not finished (a dry run only says so); a bad argument exits 2.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tool="$repo/tools/table2-camera"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

out="$("$tool" --dry-run --out "$tmp/none" --kept "$tmp/nothing-kept")"
got="$(echo "$out" | sed -n 's/^== \([a-z0-9-]*\)[ :].*/\1/p' | tr '\n' ' ' | sed 's/ $//')"
want="trunk-data oncam-decoders oncam-temporal oncam-temporal-r0 oncam-default oncam-gen-r0"
want="$want oncam-gen-r1 aggregate ablate"
[ "$got" = "$want" ] || fail "stages '$got', expected '$want'"
if [ -x "$repo/build/tools/invdrive" ]; then
  [ "$(echo "$out" | grep -c ' seed [0-9]: train ')" = 18 ] || fail "not 6 rows x 3 seeds listed"
fi

# A finished row-seed and one whose closed loop is not done.
fin="$tmp/o/rows/vad/seed-1"
mkdir -p "$fin/closed_loop/traces" "$fin/open_loop" "$tmp/o/rows/vad/seed-2"
for f in invdriver.pt invdriver.pt.train.pt train.log train.done.json open_loop.done.json \
  closed_loop.done.json open_loop/open_loop.json closed_loop/results.json closed_loop/results.csv \
  closed_loop/report.md closed_loop/traces/x.csv; do
  echo "$f" > "$fin/$f"
done
printf 'step,total\n1,2\n' > "$fin/invdriver.loss.csv"
echo table > "$tmp/o/table2.md"
echo weights > "$tmp/o/rows/vad/seed-2/invdriver.pt"
"$tool" --keep --out "$tmp/o" --kept "$tmp/k" | grep -qx "kept rows/vad/seed-1" || fail "not kept"
k="$tmp/k/rows/vad/seed-1"
for f in invdriver.pt closed_loop.done.json open_loop/open_loop.json closed_loop/results.json \
  table2.md; do
  [ -f "$k/$f" ] || [ -f "$tmp/k/$f" ] || fail "$f not kept"
done
[ "$(gzip -dc "$k/invdriver.loss.csv.gz")" = "$(cat "$fin/invdriver.loss.csv")" ] ||
  fail "the loss curve is not kept gzipped"
[ ! -e "$k/invdriver.pt.train.pt" ] || fail "the resume state was kept"
[ ! -e "$k/closed_loop/traces" ] || fail "the traces were kept"
[ ! -e "$tmp/k/rows/vad/seed-2" ] || fail "an unfinished row-seed was kept"

# A restored row-seed (its loss curve already gzipped) is kept again.
mkdir -p "$tmp/restored" && cp -rp "$tmp/k/rows" "$tmp/restored/"
"$tool" --keep --out "$tmp/restored" --kept "$tmp/k2" | grep -qx "kept rows/vad/seed-1" ||
  fail "a restored row-seed is not kept again"
[ -f "$tmp/k2/rows/vad/seed-1/invdriver.loss.csv.gz" ] || fail "its loss curve is lost"

dry="$("$tool" --dry-run --out "$tmp/fresh" --kept "$tmp/k")"
echo "$dry" | grep -q "^== restore rows/vad/seed-1 from" || fail "the dry run does not name the restore"
[ ! -e "$tmp/fresh/rows" ] || fail "the dry run restored"
dry="$("$tool" --dry-run --out "$tmp/o" --kept "$tmp/k")"
! echo "$dry" | grep -q "^== restore" || fail "a row-seed finished in the output would be restored"

set +e
"$tool" --bogus >/dev/null 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || fail "unknown argument gave exit $rc, expected 2"
echo "PASSED: stages listed, finished row-seeds kept without resume state, restore named, exit 2"
