# Check every level on each push and pull request that touches one; on a pull request, compare
# every level with the pull request's base and post what changed.
# Copy to .github/workflows/stealthsim.yml in the repository that holds your levels.
#
# The job fails when a level is invalid (exit code 2: FILE:LINE: message in the log), when an
# `expect` bound does not hold, or, on a pull request, when a --fail-on change happens (exit code
# 1); the JUnit report shows one test per level and expectation, with the measured value and the
# bound in each failure. On a pull request the table of changed figures (batch --baseline
# --format markdown) goes to the job summary and into one comment on the pull request.
name: levels

on:
  push:
    paths: ["levels/**", ".github/workflows/stealthsim.yml"]
  pull_request:
    paths: ["levels/**", ".github/workflows/stealthsim.yml"]

permissions:
  contents: read
  checks: write          # for the JUnit report
  pull-requests: write   # for the comment on pull requests

jobs:
  check-levels:
    runs-on: ubuntu-latest
    env:
      MPLBACKEND: Agg
      # Pin the stealthsim your studio uses (a version, or a git URL with a tag).
      STEALTHSIM_SPEC: "stealthsim==0.1.0"
      # The changes that fail a pull request (see docs/batch.md, "--fail-on").
      FAIL_ON: "solvable optimal_steps>10%"
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0   # the base commit too, for the comparison

      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"

      - name: Install stealthsim
        run: pip install "$STEALTHSIM_SPEC"

      # Results are cached per level content, options and stealthsim code: a pull request that
      # edits one level re-runs only that level, and the base's levels come from the cache.
      - uses: actions/cache@v4
        with:
          path: .stealthsim-cache
          key: stealthsim-${{ env.STEALTHSIM_SPEC }}-${{ hashFiles('levels/**') }}
          restore-keys: stealthsim-${{ env.STEALTHSIM_SPEC }}-

      - name: Batch the base's levels
        if: github.event_name == 'pull_request'
        env:
          BASE_SHA: ${{ github.event.pull_request.base.sha }}
        run: |
          git worktree add --detach "$RUNNER_TEMP/base" "$BASE_SHA"
          if [ -d "$RUNNER_TEMP/base/levels" ]; then
            # the base's results as JSON; a failing expectation there does not stop the job
            stealthsim batch "$RUNNER_TEMP/base/levels" --format json >base.json || true
          fi

      - name: Check levels
        run: |
          args=(--junit report.xml -o results.json --out batch-out)
          if [ -s base.json ]; then
            args+=(--baseline base.json --format markdown)
            for change in $FAIL_ON; do args+=(--fail-on "$change"); done
          fi
          status=0
          stealthsim batch levels/ "${args[@]}" >changes.md || status=$?
          if [ -s base.json ]; then cat changes.md >>"$GITHUB_STEP_SUMMARY"; else cat changes.md; fi
          exit "$status"

      - name: Comment on the pull request
        if: ${{ !cancelled() && github.event_name == 'pull_request' && hashFiles('base.json') != '' }}
        # a pull request from a fork gets a read-only token: the summary above still has it
        continue-on-error: true
        env:
          GH_TOKEN: ${{ github.token }}
          PR: ${{ github.event.pull_request.number }}
        run: |
          # one comment per pull request, updated on every push
          gh pr comment "$PR" --body-file changes.md --edit-last ||
            gh pr comment "$PR" --body-file changes.md

      - name: Publish the report
        if: ${{ !cancelled() }}
        uses: mikepenz/action-junit-report@v4
        with:
          report_paths: report.xml
          check_name: stealthsim levels

      - name: Keep results and pictures
        if: ${{ !cancelled() }}
        uses: actions/upload-artifact@v4
        with:
          name: stealthsim-batch
          path: |
            report.xml
            results.json
            base.json
            changes.md
            batch-out/
          if-no-files-found: ignore
