#!/usr/bin/env bash
# The whole test suite, as the README and CI run it: `cargo test --release`, with the `mpi` feature
# when an MPI compiler wrapper (mpicc) is installed, so that the multi-rank MPI test runs too.
# Extra arguments go to cargo test (e.g. `tools/test.sh --test cli`).
set -euo pipefail
cd "$(dirname "$0")/.."
features=()
if command -v mpicc >/dev/null 2>&1; then
  features=(--features mpi)
else
  echo "tools/test.sh: mpicc not found: testing without the mpi feature (the MPI test is skipped)"
fi
exec cargo test --release "${features[@]}" "$@"
