#!/usr/bin/env bash
# The shipped data files are the official bytes. Truth: the SHA-256 sums recorded when the files
# were taken from the official releases (data/SHA256SUMS, tests/data/SHA256SUMS), which
# data/README.md and tests/data/README.md also print; a damaged or edited file fails here.
# Usage: data_checksums_test.sh SOURCE_DIR
set -euo pipefail
src=$1
(cd "$src/data" && sha256sum --check --strict SHA256SUMS)
(cd "$src/tests/data" && sha256sum --check --strict SHA256SUMS)
# Every shipped coefficient file is listed (no unlisted file slips in unchecked) ...
listed=$(awk '{print $2}' "$src/data/SHA256SUMS" | sort)
present=$(cd "$src/data" && find . -type f \( -iname '*.shc' -o -iname '*.cof' \) | sed 's#^\./##' | sort)
[ "$listed" = "$present" ] || { echo "data/SHA256SUMS lists: $listed; data/ holds: $present"; exit 1; }
# ... and each README prints the same sums as the checked list.
while read -r sum file; do
  grep -q "$sum" "$src/data/README.md" || { echo "data/README.md lacks the SHA-256 of $file"; exit 1; }
done < "$src/data/SHA256SUMS"
while read -r sum file; do
  grep -q "$sum" "$src/tests/data/README.md" || { echo "tests/data/README.md lacks the SHA-256 of $file"; exit 1; }
done < "$src/tests/data/SHA256SUMS"
echo "data_checksums: all files match"
