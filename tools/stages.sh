# Shell helpers of the staged training scripts (tools/train-gt, tools/train-trunk), sourced
# after DRY (1: print the stages only) and UNTIL (the stage to stop after) are set; the stages
# read T0 (start time). Builds build/tools/invdrive (INV) where it is missing.

INV=build/tools/invdrive
if [ "$DRY" = 0 ] && [ ! -x "$INV" ]; then
  export CCACHE_DIR="${CCACHE_DIR:-$HOME/.ccache}" CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build build -j"$(nproc)" --target invdrive
fi

# stage NAME DONE_FILE COMMAND...: runs COMMAND unless DONE_FILE exists; then marks it done.
stage() {
  local name="$1" done_file="$2"
  shift 2
  if [ -e "$done_file" ]; then
    echo "== $name: done ($done_file)"
  else
    echo "== $name ($(( ($(date +%s) - T0) / 60 )) min in): $*"
    if [ "$DRY" = 0 ]; then
      local s0; s0=$(date +%s)
      "$@"
      mkdir -p "$(dirname "$done_file")"
      echo "$(date -u +%FT%TZ) $(( $(date +%s) - s0 )) s" > "$done_file"
    fi
  fi
  if [ "$name" = "$UNTIL" ]; then echo "== stopped after $name (--until)"; exit 0; fi
}

# link_shards PREFIX AGG DIR: AGG/shards links every shard of DIR, named PREFIX + its name.
link_shards() {
  local prefix="$1" agg="$2" f
  mkdir -p "$agg/shards"
  for f in "$3"/shards/*.shard; do
    ln -sf "$(readlink -f "$f")" "$agg/shards/$prefix$(basename "$f")"
  done
}

# aggregate AGG DIR...: AGG/shards holds a symbolic link to every shard of every DIR.
aggregate() {
  local agg="$1" d
  shift
  for d in "$@"; do link_shards "$(basename "$d")-" "$agg" "$d"; done
}
