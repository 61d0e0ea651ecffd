#!/usr/bin/env bash
# A generic CI step: check every level in the repository with `stealthsim batch`.
#
# Works in any CI system that runs a shell (GitLab CI, Jenkins, Buildkite, TeamCity, ...). Point
# your CI's JUnit report setting at report.xml; keep results.json and batch-out/ as artifacts; and,
# if your CI can persist a folder between runs, persist .stealthsim-cache/ so that a change to one
# level only re-runs that level.
#
# Exit code: 0 every expectation holds, 1 an expectation failed (report.xml says which level, which
# bound and the measured value), 2 invalid level files or options (each as FILE:LINE: message).
#
# Environment:
#   STEALTHSIM_SPEC   what to pip-install when stealthsim is not already on the PATH
#                     (default: stealthsim; use your studio's pinned version or git URL)
#   LEVELS            the folder of level files (default: levels/)
#   STEALTHSIM_ARGS   extra options, e.g. "--model agent/model.npz --runs 20"
set -euo pipefail

LEVELS="${LEVELS:-levels/}"
export MPLBACKEND=Agg   # headless pictures

if ! command -v stealthsim >/dev/null 2>&1; then
    python3 -m venv .stealthsim-venv
    # shellcheck disable=SC1091
    . .stealthsim-venv/bin/activate
    pip install --quiet "${STEALTHSIM_SPEC:-stealthsim}"
fi
stealthsim --version

status=0
# shellcheck disable=SC2086  # STEALTHSIM_ARGS is a list of options on purpose
stealthsim batch "$LEVELS" --junit report.xml -o results.json --out batch-out \
    ${STEALTHSIM_ARGS:-} || status=$?

case "$status" in
    0) echo "stealthsim: every expectation holds" ;;
    1) echo "stealthsim: some expectations failed (see report.xml)" >&2 ;;
    *) echo "stealthsim: invalid level files or options (see the lines above)" >&2 ;;
esac
exit "$status"
