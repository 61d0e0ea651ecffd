#!/usr/bin/env bash
# A generic CI step: check every level in the repository with `stealthsim batch`, and on a pull
# request compare every level with the pull request's base.
#
# Works in any CI system that runs a shell (GitLab CI, Jenkins, Buildkite, TeamCity, ...). Point
# your CI's JUnit report setting at report.xml; keep results.json, changes.md and batch-out/ as
# artifacts; and, if your CI can persist a folder between runs, persist .stealthsim-cache/ so that
# a change to one level only re-runs that level (the base's unchanged levels come from it too).
#
# With BASE_REF set (the pull request's target, e.g. origin/main, or GitLab's
# $CI_MERGE_REQUEST_DIFF_BASE_SHA), the levels of that commit are checked out into a temporary
# git worktree and batched first; the head's batch then compares with them (--baseline) and
# writes the markdown table of what changed to changes.md, for a reviewer. It is posted to the
# GitHub job summary when $GITHUB_STEP_SUMMARY is set, and as a pull-request comment when
# PR_NUMBER is set and the GitHub CLI (gh) is logged in; any other CI can post changes.md with its
# own tool (GitLab: the merge request notes API).
#
# Exit code: 0 every expectation holds and no --fail-on change happened, 1 an expectation failed
# (report.xml says which level, which bound and the measured value) or a FAIL_ON change happened
# (changes.md says which), 2 invalid level files or options (each as FILE:LINE: message).
#
# Environment:
#   STEALTHSIM_SPEC   what to pip-install when stealthsim is not already on the PATH
#                     (default: stealthsim; use your studio's pinned version or git URL)
#   LEVELS            the folder of level files, relative to the repository (default: levels)
#   STEALTHSIM_ARGS   extra options for both batches, e.g. "--model agent/model.npz --runs 20"
#   BASE_REF          the commit to compare with (unset: no comparison)
#   FAIL_ON           the changes that fail the job (default: "solvable optimal_steps>10%")
#   PR_NUMBER         the pull request to comment on with gh (unset: no comment)
set -euo pipefail

LEVELS="${LEVELS:-levels}"
FAIL_ON="${FAIL_ON:-solvable optimal_steps>10%}"
export MPLBACKEND=Agg   # headless pictures

if ! command -v stealthsim >/dev/null 2>&1; then
    python3 -m venv .stealthsim-venv
    # shellcheck disable=SC1091
    . .stealthsim-venv/bin/activate
    pip install --quiet "${STEALTHSIM_SPEC:-stealthsim}"
fi
stealthsim --version

# shellcheck disable=SC2206  # STEALTHSIM_ARGS is a list of options on purpose
extra=(${STEALTHSIM_ARGS:-})
compare=()
if [ -n "${BASE_REF:-}" ]; then
    base_dir="$(mktemp -d)"
    trap 'git worktree remove --force "$base_dir" >/dev/null 2>&1 || true' EXIT
    git worktree add --quiet --detach "$base_dir" "$BASE_REF"
    if [ -d "$base_dir/$LEVELS" ]; then
        # the base's results as JSON on stdout; its status does not matter here (a base with a
        # failing expectation is still what the head is compared with)
        stealthsim batch "$base_dir/$LEVELS" --format json "${extra[@]}" >base.json || true
    fi
    if [ -s base.json ]; then
        compare=(--baseline base.json --format markdown)
        for change in $FAIL_ON; do
            compare+=(--fail-on "$change")
        done
    fi
fi

status=0
if [ ${#compare[@]} -gt 0 ]; then
    stealthsim batch "$LEVELS" --junit report.xml -o results.json --out batch-out \
        "${compare[@]}" "${extra[@]}" >changes.md || status=$?
    if [ -n "${GITHUB_STEP_SUMMARY:-}" ]; then
        cat changes.md >>"$GITHUB_STEP_SUMMARY"
    fi
    if [ -n "${PR_NUMBER:-}" ] && command -v gh >/dev/null 2>&1; then
        gh pr comment "$PR_NUMBER" --body-file changes.md ||
            echo "stealthsim: could not comment on pull request $PR_NUMBER" >&2
    fi
else
    stealthsim batch "$LEVELS" --junit report.xml -o results.json --out batch-out \
        "${extra[@]}" || status=$?
fi

case "$status" in
    0) echo "stealthsim: every expectation holds" ;;
    1) echo "stealthsim: an expectation failed or a level changed too much (see report.xml, changes.md)" >&2 ;;
    *) echo "stealthsim: invalid level files or options (see the lines above)" >&2 ;;
esac
exit "$status"
