#!/bin/sh
# Regenerates the expected #debug output (.out) of every case in this folder whose first line is
# `// oracle: povray`, by running POV-Ray 3.7 itself on it. POV-Ray prints #debug text on stderr
# between its "[Parsing...]" banner and the next "====" banner or progress line; everything else is
# dropped. POV-Ray's console wraps lines at 80 columns, so oracle cases keep their lines shorter.
#
# Usage: tests/eval_cases/bless_from_povray.sh [case.pov ...]   (default: all oracle cases)
set -eu
dir=$(cd "$(dirname "$0")" && pwd)
command -v povray >/dev/null 2>&1 || { echo "povray not installed: nothing blessed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failed=0
if [ "$#" -eq 0 ]; then
    set -- "$dir"/*.pov
fi
for case in "$@"; do
    head -n 1 "$case" | grep -q '^// oracle: povray' || continue
    name=$(basename "$case" .pov)
    # Run from the case folder so that #include finds the helper files beside the cases.
    (cd "$dir" && povray "+I$name.pov" "+O$tmp/out.png" -F -D +GD -GW -GR -GS +W320 +H240 \
        >/dev/null 2>"$tmp/stderr") || { echo "povray failed on $name:" >&2; tail -n 5 "$tmp/stderr" >&2; failed=1; continue; }
    awk '
        /^==== \[Parsing\.\.\.\] =+$/ { on = 1; next }
        on && (/^==== \[/ || /^Rendered [0-9]+ of /) { exit }
        on { print }
    ' "$tmp/stderr" > "$dir/$name.out"
    echo "blessed $name.out"
done
exit $failed
