# Check every level on each push and pull request that touches one.
# Copy to .github/workflows/stealthsim.yml in the repository that holds your levels.
#
# The job fails when a level is invalid (exit code 2: FILE:LINE: message in the log) or when an
# `expect` bound does not hold (exit code 1); the JUnit report shows one test per level and
# expectation, with the measured value and the bound in each failure.
name: levels

on:
  push:
    paths: ["levels/**", ".github/workflows/stealthsim.yml"]
  pull_request:
    paths: ["levels/**", ".github/workflows/stealthsim.yml"]

permissions:
  contents: read
  checks: write          # for the JUnit report
  pull-requests: write   # for its comment on pull requests

jobs:
  check-levels:
    runs-on: ubuntu-latest
    env:
      MPLBACKEND: Agg
      # Pin the stealthsim your studio uses (a version, or a git URL with a tag).
      STEALTHSIM_SPEC: "stealthsim==0.1.0"
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-python@v5
        with:
          python-version: "3.12"

      - name: Install stealthsim
        run: pip install "$STEALTHSIM_SPEC"

      # Results are cached per level content, options and stealthsim code: a pull request that
      # edits one level re-runs only that level.
      - uses: actions/cache@v4
        with:
          path: .stealthsim-cache
          key: stealthsim-${{ env.STEALTHSIM_SPEC }}-${{ hashFiles('levels/**') }}
          restore-keys: stealthsim-${{ env.STEALTHSIM_SPEC }}-

      - name: Check levels
        run: stealthsim batch levels/ --junit report.xml -o results.json --out batch-out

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
            batch-out/
          if-no-files-found: ignore
