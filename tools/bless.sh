#!/bin/sh
# Re-blesses golden references from whitted's current output after an intended change, for cases whose
# case.toml says `source = "whitted"` (POV-Ray-sourced references: tools/make_golden_refs.sh).
#
#   tools/bless.sh          # all whitted-sourced cases
#   tools/bless.sh a b      # only cases a and b
set -eu
cd "$(dirname "$0")/.."
names=$(echo "$*" | tr ' ' ',')
WHITTED_BLESS=1 WHITTED_GOLDEN="$names" exec cargo test --release --test golden golden_images -- --nocapture
