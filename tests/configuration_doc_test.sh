#!/usr/bin/env bash
# docs/configuration.md is generated from the configuration's field lists (`magsim config-reference`):
# this case fails when the committed file differs from what the binary generates.
#   configuration_doc_test.sh MAGSIM_BINARY SOURCE_DIR
set -euo pipefail
magsim=$1
doc=$2/docs/configuration.md
if ! diff -u "$doc" <("$magsim" config-reference); then
  echo "docs/configuration.md is out of date: run  build/sim/magsim config-reference > docs/configuration.md" >&2
  exit 1
fi
echo "docs/configuration.md matches magsim config-reference"
