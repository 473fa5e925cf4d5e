#!/usr/bin/env bash
# The repository stands on its own: no tracked text file names a path of someone's machine (a
# home or work directory, a hard-coded temporary file), a checkout beside this one, or the design
# notes that were never part of it (the design is docs/design.md). System paths a program
# legitimately uses (/usr/include, /dev/null, /proc, /etc/hosts) are not matched. Prints one line
# per hit (file:line and what it names) and exits 1. Run by ctest (test repository_paths); the
# argument is the repository (default: this one's).
set -euo pipefail
root="$(cd "${1:-$(dirname "$0")/..}" && pwd)"
cd "$root"

# each pattern with why it is outside: a user's or a build machine's directories, a fixed file in
# the shared temporary directory (use $TMPDIR or std::filesystem::temp_directory_path), a
# sibling checkout, the old design file
outside='(^|[^[:alnum:]_.~-])/(home|Users|work|root|mnt|scratch|tmp)/|\.\./shared|\bDESIGN\.md'

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -co --exclude-standard)
else
  mapfile -t files < <(find . -type f ! -path './.git/*' ! -path './build*' | sed 's|^\./||')
fi

broken=0
# this script names the patterns it forbids; -I skips binary files (PNG, MP4, the fuzz corpus)
checked=()
for file in "${files[@]}"; do
  [ "$file" != scripts/check-paths.sh ] && [ -f "$file" ] && checked+=("$file")
done
while IFS= read -r hit; do
  file="${hit%%:*}"
  rest="${hit#*:}"
  line="${rest%%:*}"
  what="$(grep -oE "$outside" <<<"${rest#*:}" | head -1 | sed -E 's/^[^/.D]*//')"
  echo "$file:$line: names \"$what\", a path outside the repository; fix: a path inside it (docs/design.md for the design)"
  broken=1
done < <(grep -nIHE "$outside" -- "${checked[@]}" || true)
exit "$broken"
