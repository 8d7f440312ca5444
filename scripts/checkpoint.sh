#!/usr/bin/env bash
# Saves an unfinished run directory as small, git-friendly files, and makes a run directory
# again from them, so that an experiment can be carried between machines through a git
# repository (docs/results.md: how the workstation study was run over many sessions).
#
#   scripts/checkpoint.sh save    RUN_DIR CHECKPOINT_DIR
#   scripts/checkpoint.sh restore CHECKPOINT_DIR RUN_DIR
#
# save takes a consistent copy of RUN_DIR/experiment.sqlite with SQLite's online backup
# (the run may keep going) and writes to CHECKPOINT_DIR:
#   config.toml          the run directory's config
#   store.sql            the schema, the meta and runs tables, as SQL text
#   <env>_r<k>.sql.xz    every row of one run (individuals, population, generations,
#                        pending), ordered by primary key; xz output is a function of its
#                        input, so a finished run's file never changes
#   cross.sql.xz         the cross-evaluation cache (`tarsus cross`), when there is one, so
#                        a fresh clone does not evaluate those legs again
# restore builds RUN_DIR/experiment.sqlite from them; `tarsus experiment` (or `evolve
# --resume`) then continues as from the original store. Legs (RUN_DIR/legs) are not saved:
# `tarsus export` writes any stored leg again.
set -euo pipefail

die() { echo "checkpoint: $*" >&2; exit 2; }
for tool in sqlite3 xz; do
  command -v "$tool" >/dev/null || die "needs '$tool' (apt-get install sqlite3 xz-utils)"
done

tables=(individuals population generations pending)
keys_individuals="birth"
keys_population="generation, rank"
keys_generations="generation"
keys_pending="generation, genome"

save() {
  local run="$1" out="$2"
  [[ -f "$run/experiment.sqlite" && -f "$run/config.toml" ]] ||
    die "'$run' is not a run directory (no config.toml and experiment.sqlite)"
  tmp="$(mktemp -d)"
  trap 'rm -rf "${tmp:-}"' EXIT
  sqlite3 "file:$run/experiment.sqlite?mode=ro" ".backup '$tmp/snap.sqlite'"
  mkdir -p "$tmp/out"
  cp "$run/config.toml" "$tmp/out/config.toml"
  {
    sqlite3 "$tmp/snap.sqlite" .schema
    sqlite3 "$tmp/snap.sqlite" ".mode insert meta" "SELECT * FROM meta ORDER BY key"
    sqlite3 "$tmp/snap.sqlite" ".mode insert runs" "SELECT * FROM runs ORDER BY env, repeat"
  } >"$tmp/out/store.sql"
  local env rep keys t
  while IFS='|' read -r env rep; do
    [[ "$env" =~ ^[A-Za-z0-9_-]+$ && "$rep" =~ ^[0-9]+$ ]] || die "unexpected run key '$env|$rep'"
    for t in "${tables[@]}"; do
      keys="keys_$t"
      sqlite3 "$tmp/snap.sqlite" ".mode insert $t" \
        "SELECT * FROM $t WHERE env = '$env' AND repeat = $rep ORDER BY ${!keys}"
    done | xz -6 -T1 >"$tmp/out/${env}_r${rep}.sql.xz"
  done < <(sqlite3 "$tmp/snap.sqlite" "SELECT env, repeat FROM runs ORDER BY env, repeat")
  if [[ -n "$(sqlite3 "$tmp/snap.sqlite" "SELECT name FROM sqlite_master WHERE type = 'table' AND name = 'cross_evaluations'")" ]]; then
    sqlite3 "$tmp/snap.sqlite" ".mode insert cross_evaluations" \
      "SELECT * FROM cross_evaluations ORDER BY env, repeat, birth, target_env, target_config_hash" |
      xz -6 -T1 >"$tmp/out/cross.sql.xz"
  fi
  mkdir -p "$out"
  rm -f "$out"/*.sql.xz
  cp "$tmp/out"/* "$out"/
  echo "checkpoint: saved $run to $out ($(du -sh "$out" | cut -f1))"
}

restore() {
  local in="$1" run="$2"
  [[ -f "$in/store.sql" && -f "$in/config.toml" ]] || die "'$in' is not a checkpoint (no store.sql and config.toml)"
  [[ ! -e "$run/experiment.sqlite" ]] || die "'$run/experiment.sqlite' exists: not overwritten"
  mkdir -p "$run"
  local tmp="$run/experiment.sqlite.restoring"
  rm -f "$tmp"
  {
    echo "BEGIN;"
    cat "$in/store.sql"
    for f in "$in"/*.sql.xz; do [[ -e "$f" ]] && xz -dc "$f"; done
    echo "COMMIT;"
  } | sqlite3 "$tmp"
  cp "$in/config.toml" "$run/config.toml"
  mv "$tmp" "$run/experiment.sqlite"
  echo "checkpoint: restored $in to $run"
}

case "${1:-}" in
  save) (($# == 3)) || die "usage: $0 save RUN_DIR CHECKPOINT_DIR"; save "$2" "$3" ;;
  restore) (($# == 3)) || die "usage: $0 restore CHECKPOINT_DIR RUN_DIR"; restore "$2" "$3" ;;
  *) die "usage: $0 save RUN_DIR CHECKPOINT_DIR | restore CHECKPOINT_DIR RUN_DIR" ;;
esac
