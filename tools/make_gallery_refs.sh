#!/bin/sh
# Renders the POV-Ray references of the texture gallery (tests/gallery/<scene>.png) under the
# like-with-like protocol (4x size, no anti-aliasing, box-filtered down). The scenes are generated
# from the installed include files by tests/gallery.rs; after an include file changed, rewrite them
# first with WHITTED_GALLERY_WRITE=1 (this script passes it through).
#
#   tools/make_gallery_refs.sh                 # every gallery scene
#   tools/make_gallery_refs.sh metals woods    # only those
#
# Needs the Debian packages povray and povray-includes; prints "SKIPPED: ..." without.
set -eu
cd "$(dirname "$0")/.."
if [ -z "${POVRAY:-}" ] && ! command -v povray >/dev/null 2>&1; then
    echo "SKIPPED: povray not installed"
    exit 0
fi
names=$(echo "$*" | tr ' ' ',')
WHITTED_GALLERY="$names" exec cargo test --test gallery make_gallery_references -- --ignored --nocapture
