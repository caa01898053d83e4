#!/bin/sh
# Renders the reference.png of every golden case whose case.toml says `source = "povray"`, with POV-Ray
# under the like-with-like protocol (4x the case size, no anti-aliasing, 16-bit, box-filtered 4x4 down
# in linear light, saved as 8-bit PNG).
#
#   tools/make_golden_refs.sh               # all POV-Ray-sourced cases
#   tools/make_golden_refs.sh a b           # only cases a and b
#   POVRAY=/opt/povray/bin/povray tools/make_golden_refs.sh
#
# Needs the Debian packages povray and povray-includes; prints "SKIPPED: povray not installed" without.
set -eu
cd "$(dirname "$0")/.."
if [ -z "${POVRAY:-}" ] && ! command -v povray >/dev/null 2>&1; then
    echo "SKIPPED: povray not installed"
    exit 0
fi
names=$(echo "$*" | tr ' ' ',')
WHITTED_GOLDEN="$names" exec cargo test --release --test golden make_povray_references -- --ignored --nocapture
