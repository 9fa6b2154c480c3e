#!/usr/bin/env bash
# The documents describe the project as it is: the README stays a guide (at most 250 lines), nothing
# refers to files outside the project, and no document or source speaks of how it was made. The
# patterns are regular expressions that do not match their own text here.
set -uo pipefail
SRC="$1"; fails=0
n=$(wc -l < "$SRC/README.md")
[ "$n" -le 250 ] || { echo "FAIL: README.md has $n lines (at most 250)"; fails=$((fails+1)); }
refuse() {  # refuse PATTERN [grep options]: no file of the project may match
  local hits
  hits=$(cd "$SRC" && grep -rIl --exclude-dir=build --exclude-dir=.git --exclude-dir=out "${@:2}" -e "$1" . || true)
  [ -z "$hits" ] || { echo "FAIL: '$1' in: $hits"; fails=$((fails+1)); }
}
refuse 'sess[i]on' -i
refuse '\.\./shared'
refuse 'DESIGN\.md'
refuse '\bis[s]ues\?\b' -i
refuse "targets w[e]re" -i
for doc in docs/design.md docs/engine.md docs/cli.md docs/scenes.md docs/library.md; do
  [ -s "$SRC/$doc" ] || { echo "FAIL: missing $doc"; fails=$((fails+1)); }
  grep -q "$doc" "$SRC/README.md" || { echo "FAIL: README.md does not point to $doc"; fails=$((fails+1)); }
done
[ $fails -eq 0 ] && echo "docs: ok"
[ $fails -eq 0 ]
