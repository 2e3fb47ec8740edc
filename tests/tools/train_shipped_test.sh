#!/usr/bin/env bash
# tools/train-shipped --dry-run: every stage of the recipe is listed in order, every file the
# recipe reads from the repository exists, a finished stage is skipped, and a bad argument is
# refused with exit code 2.
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
out="$("$repo/tools/train-shipped" --dry-run --out "$tmp/ts")"
expected="expert-train expert-eval shipped dagger-both ego-mlp-expert ego-mlp-round prior prior-r0
collect-r1 prior-r1 collect-r2 prior-r2 closed-eval"
got="$(echo "$out" | sed -n 's/^== \([a-z0-9-]*\) (.*/\1/p' | tr '\n' ' ' | sed 's/ $//')"
if [ "$got" != "$(echo $expected)" ]; then
  echo "FAIL: stages '$got', expected '$(echo $expected)'"; exit 1
fi
for f in $(echo "$out" | grep -o '\(planner/configs\|scenarios/suites\)/[A-Za-z0-9_./-]*\.yaml' | sort -u); do
  [ -f "$repo/$f" ] || { echo "FAIL: the recipe reads $f, which does not exist"; exit 1; }
done
grep -qx "initial_weights: $tmp/ts/invdriver-masked.pt" "$tmp/ts/dagger-both.yaml" || { echo "FAIL: dagger config not pointed at OUT"; exit 1; }
mkdir -p "$tmp/ts/done" && touch "$tmp/ts/done/expert-train"
again="$("$repo/tools/train-shipped" --dry-run --out "$tmp/ts")"
echo "$again" | grep -q "^== expert-train: done" ||
  { echo "FAIL: a finished stage is not skipped"; exit 1; }
set +e
"$repo/tools/train-shipped" --bogus >/dev/null 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "FAIL: unknown argument gave exit $rc, expected 2"; exit 1; }
echo "PASSED: 13 stages listed, inputs exist, finished stages skipped, bad argument exit 2"
