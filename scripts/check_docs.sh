#!/bin/sh
# The repository stands alone: every relative link in README.md and docs/*.md names a file that exists, and no
# file refers to documents the repository does not hold (a brief, its numbered sections, a bug tracker).
# Usage: scripts/check_docs.sh [ROOT]   (default: the repository holding this script); exit 1 on any finding.
set -eu
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"
status=0

# Links: ](target) with target not a URL or an anchor; "#anchor" parts are dropped; relative to the file's folder.
for md in README.md docs/*.md; do
  [ -f "$md" ] || continue
  dir=$(dirname "$md")
  grep -o '](\([^)]*\))' "$md" | sed 's/^](//; s/)$//; s/#.*//; s/ .*//' | while read -r target; do
    case "$target" in "" | http://* | https://* | mailto:*) continue ;; esac
    if [ ! -e "$dir/$target" ]; then
      echo "$md: link to $target: no such file" >&2
      echo x
    fi
  done
done | grep -q x && status=1

# References to documents outside the repository. The patterns are split so that this file does not match itself.
files=$( (git ls-files 2>/dev/null || find . -type f -not -path './build*' -not -path './.git/*') |
  grep -v -e '^scripts/check_docs.sh$' -e '^\./scripts/check_docs.sh$' -e '\.png$' -e '^tests/golden/')
pattern="SP""EC|""§|the is""sue|[Ii]ss""ue [0-9]"
if found=$(printf '%s\n' "$files" | tr '\n' '\0' | xargs -0 grep -n -I -E "$pattern" 2>/dev/null); then
  printf '%s\n' "$found" | sed 's/^/refers to a document the repository does not hold: /' >&2
  status=1
fi
[ $status -eq 0 ] && echo "docs: every link resolves, nothing refers outside the repository"
exit $status
