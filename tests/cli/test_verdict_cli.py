"""The verdict on every QCON number, end to end: compare, batch and simulate say it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from conftest import TINY_HALL

from stealthsim.metrics.verdict import KINDS, NOT_TRAINED_HERE, TRAINED_ELSEWHERE

#: Another level: another name and a faster guard (a renamed copy is the same level).
OTHER_HALL = TINY_HALL.replace("name: tiny-hall", "name: other-hall").replace(
    "speed: 0.25", "speed: 0.5"
)


@pytest.fixture(autouse=True)
def _own_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("STEALTHSIM_CACHE_DIR", str(tmp_path / "cache"))


@pytest.fixture
def hall(write_level) -> Path:
    return write_level(TINY_HALL, "tiny-hall.yaml")


def assert_agrees(verdict: dict, entry_safe: list, fair: list, outcomes: list) -> None:
    """The verdict's counts are the per-phase facts beside it, counted."""
    assert verdict["kind"] in KINDS
    assert verdict["phases"] == len(entry_safe) == len(fair)
    assert verdict["exact"] == sum(entry_safe)
    assert verdict["fair"] == sum(fair)
    assert verdict["seeds"] == len(outcomes)
    assert [s["successes"] for s in verdict["per_seed"]] == [sum(o) for o in outcomes]
    assert verdict["agent"] == sum(map(sum, outcomes))
    fair_successes = [sum(1 for x, f in zip(o, fair, strict=True) if x and f) for o in outcomes]
    assert verdict["agent_fair"] == sum(fair_successes)
    assert verdict["sentence"].startswith(verdict["kind"].replace("-for-", " for "))
    assert f"{verdict['exact']}/{verdict['phases']} phases" in verdict["sentence"]


def test_compare_says_the_verdict_in_its_json_table_markdown_and_picture(hall, tmp_path, cli):
    out = tmp_path / "cmp"
    code, stdout, stderr = cli("compare", hall, "--firsttime", "--runs", "4", "--out", out)
    assert code == 0, stderr
    doc = json.loads((out / "compare.json").read_text())
    qcon = doc["methods"]["qcon"]
    verdict = qcon["verdict"]
    assert_agrees(verdict, qcon["entry_safe"], qcon["fair"], qcon["outcomes"])
    # the outcomes are the runs in the same file, and the phases the first-time player's own
    runs = [t["success"] for t in qcon["trajectories"]]
    assert runs == [x for o in qcon["outcomes"] for x in o]
    assert qcon["fair"] == doc["methods"]["firsttime"]["fair"]
    assert qcon["entry_safe"] == doc["methods"]["firsttime"]["entry_safe"]
    # the shipped model never trained on this level: it says so, and invents no convergence
    assert qcon["trained_here"] == [False, False] and qcon["converged"] == [None, None]
    assert verdict["sentence"].endswith(f"({NOT_TRAINED_HERE})")
    assert f"qcon: {verdict['sentence']}" in stdout.replace("\n", " ").replace("  ", " ")
    assert "verdict" in stdout and verdict["kind"] in stdout
    assert (out / "compare.png").stat().st_size > 1000
    # markdown: the verdict column and the sentence in the caption
    code, md, stderr = cli(
        "compare", hall, "--runs", "4", "--no-plot", "--format", "markdown", "--out", out
    )
    assert code == 0, stderr
    lines = md.splitlines()
    assert lines[2].endswith("| verdict |")
    assert [line for line in lines if line.startswith("| qcon |")][0].endswith(
        f"| {verdict['kind']} |"
    )
    assert [line for line in lines if line.startswith("| optimal |")][0].endswith("| - |")
    assert f"qcon: {verdict['sentence']}" in md
    # the library call returns it too
    import stealthsim

    result = stealthsim.compare(hall, ["optimal", "qcon"], runs=4)
    assert result.summary["qcon"]["verdict"] == verdict


def test_a_model_trained_on_the_level_reports_its_convergence(hall, tmp_path, cli):
    out = tmp_path / "cmp"
    argv = ["compare", hall, "--runs", "2", "--epochs", "10", "--seeds", "1", "--no-plot"]
    code, stdout, stderr = cli(*argv, "--out", out)
    assert code == 0, stderr
    qcon = json.loads((out / "compare.json").read_text())["methods"]["qcon"]
    summary = json.loads((out / "agent" / "summary.json").read_text())
    assert qcon["trained_here"] == [True]
    assert qcon["converged"] == [summary["converged"]]
    assert qcon["verdict"]["per_seed"][0]["converged"] is summary["converged"]
    assert isinstance(summary["converged"], bool)  # the exact search gets through here
    # the seed is named exactly when it did not converge (10 epochs rarely do)
    said = "seed 0 did not converge" in qcon["verdict"]["sentence"]
    assert said is (summary["converged"] is False)


def test_batch_json_markdown_and_level_files_carry_the_verdict(hall, tmp_path, cli):
    out = tmp_path / "levels"
    argv = ["batch", hall, "--methods", "optimal,qcon", "--runs", "4", "--no-cache"]
    code, stdout, stderr = cli(*argv, "--json", "--out", out)
    assert code == 0, stderr
    doc = json.loads(stdout)
    assert "converged" not in doc["options"]  # the shipped model: no training summary
    row = doc["levels"][0]["methods"]["qcon"]
    assert_agrees(row["verdict"], row["entry_safe"], row["fair"], row["outcomes"])
    runs = [t["success"] for t in json.loads((out / "tiny-hall" / "qcon.json").read_text())]
    assert runs == [x for o in row["outcomes"] for x in o]
    saved = json.loads((out / "tiny-hall" / "summary.json").read_text())
    assert saved["methods"]["qcon"]["verdict"] == row["verdict"]
    code, md, stderr = cli(*argv, "--format", "markdown")
    assert code == 0, stderr
    assert md.splitlines()[2].split("|")[-3].strip() == "verdict"
    assert md.splitlines()[3].split("|")[-3].strip() == "---"  # words: left-aligned
    assert f"- tiny-hall.yaml: qcon: {row['verdict']['sentence']}" in md
    # a batch without QCON has no verdict column and says nothing more
    code, md, _ = cli("batch", hall, "--methods", "optimal", "--format", "markdown", "--no-cache")
    assert "verdict" not in md and "\n- " not in md


def test_train_simulate_and_batch_say_each_seeds_convergence(hall, tmp_path, cli):
    agent = tmp_path / "agent"
    code, stdout, stderr = cli("train", hall, "--epochs", "10", "--seeds", "2", "--out", agent)
    assert code == 0, stderr
    summary = json.loads((agent / "summary.json").read_text())
    expected = [s["converged"] for s in summary["per_seed"]]
    # train: each level's verdict beside its per-phase facts, and the sentence under the table
    greedy = summary["greedy"][0]
    outcomes = [
        json.loads((agent / f"seed-{s}" / "summary.json").read_text())["greedy"][0]["outcomes"]
        for s in summary["seeds"]
    ]
    assert_agrees(greedy["verdict"], greedy["entry_safe"], greedy["fair"], outcomes)
    assert [s["converged"] for s in greedy["verdict"]["per_seed"]] == expected
    assert f"tiny-hall: {greedy['verdict']['sentence']}" in " ".join(stdout.split())
    # simulate: the same facts, the same verdict, in its JSON and its summary.json
    code, stdout, stderr = cli("simulate", agent, hall, "--out", tmp_path / "sim", "--json")
    assert code == 0, stderr
    (level,) = json.loads(stdout)
    assert level["outcomes"] == outcomes and level["converged"] == expected
    assert_agrees(level["verdict"], level["entry_safe"], level["fair"], level["outcomes"])
    assert level["verdict"] == greedy["verdict"]
    saved = json.loads((tmp_path / "sim" / "tiny-hall" / "summary.json").read_text())
    assert saved["verdict"] == level["verdict"]
    code, md, stderr = cli(
        "simulate", agent, hall, "--out", tmp_path / "sim", "--format", "markdown"
    )
    assert code == 0, stderr
    assert f"| {level['verdict']['kind']} |" in md and level["verdict"]["sentence"] in md
    # on a level it never trained on: it says so, and names a seed whose own training stalled
    other = tmp_path / "other.yaml"
    other.write_text(OTHER_HALL)
    code, stdout, stderr = cli("simulate", agent, other, "--out", tmp_path / "sim2", "--json")
    assert code == 0, stderr
    (elsewhere,) = json.loads(stdout)
    assert elsewhere["trained_here"] == [False, False] and elsewhere["converged"] == expected
    # a model trained here on other levels is not the shipped first-time model
    assert f"({TRAINED_ELSEWHERE}" in elsewhere["verdict"]["sentence"]
    assert "first-time model" not in elsewhere["verdict"]["sentence"]
    stalled_elsewhere = (
        "did not converge on its training levels" in elsewhere["verdict"]["sentence"]
    )
    assert stalled_elsewhere is (False in expected)
    # batch with the training folder: each seed's convergence from its summary
    argv = ["batch", hall, "--methods", "optimal,qcon", "--model", agent, "--runs", "4"]
    code, stdout, stderr = cli(*argv, "--json", "--no-cache")
    assert code == 0, stderr
    doc = json.loads(stdout)
    assert doc["options"]["converged"] == expected
    row = doc["levels"][0]["methods"]["qcon"]
    assert row["trained_here"] == [True, True] and row["converged"] == expected
    assert [s["converged"] for s in row["verdict"]["per_seed"]] == expected
    stalled = [str(s) for s, ok in zip(summary["seeds"], expected, strict=True) if ok is False]
    said = {0: "", 1: f"seed {' '.join(stalled)} did not converge"}.get(len(stalled))
    said = said if said is not None else f"seeds {' and '.join(stalled)} did not converge"
    assert said in row["verdict"]["sentence"]
    assert ("did not converge" in row["verdict"]["sentence"]) is bool(stalled)


def test_the_report_shows_the_verdict_of_saved_qcon_runs(hall, tmp_path, cli):
    import html

    cmp = tmp_path / "cmp"
    code, _, stderr = cli("compare", hall, "--runs", "4", "--no-plot", "--out", cmp)
    assert code == 0, stderr
    verdict = json.loads((cmp / "compare.json").read_text())["methods"]["qcon"]["verdict"]
    out = tmp_path / "report"
    argv = ["report", hall, "--trajectory", cmp / "qcon" / "trajectories.json", "--out", out]
    code, _, stderr = cli(*argv, "--no-animation", "--rrt-runs", "0")
    assert code == 0, stderr
    means = json.loads((out / "stats.json").read_text())["means"]["qcon"]
    assert means["verdict"] == verdict  # the runs carry whose they are: the same verdict
    for page in ("index.html", "static.html"):
        text = html.unescape((out / page).read_text())
        assert f"2 seeds · {verdict['kind']}" in text  # the level's row of QCON means
        assert f"qcon verdict: {verdict['sentence']}." in text


def test_watch_says_the_agents_verdict_on_every_save(hall):
    from stealthsim.agent.shipped import models_or_shipped
    from stealthsim.api.watching import rebuild

    result = rebuild(hall, models=models_or_shipped(None), runs=2)
    said = [line for line in result.lines if line.startswith("agent verdict: ")]
    assert len(said) == 1 and said[0].endswith(f"({NOT_TRAINED_HERE})")
    kind = said[0].removeprefix("agent verdict: ").split(":")[0].replace(" too", "")
    assert f"reach the goal ({kind.replace(' for ', '-for-')})" in result.lines[-1]
    assert ": solvable, optimal " in result.lines[-1]  # the exact search's verdict, as before


def test_compare_train_on_other_levels_uses_the_training_summary(hall, tmp_path, cli):
    other = tmp_path / "other.yaml"
    other.write_text(OTHER_HALL)
    out = tmp_path / "cmp"
    argv = ["compare", hall, "--train", other, "--epochs", "10", "--seeds", "1", "--runs", "2"]
    code, stdout, stderr = cli(*argv, "--no-plot", "--format", "csv", "--out", out)
    assert code == 0, stderr
    qcon = json.loads((out / "compare.json").read_text())["methods"]["qcon"]
    summary = json.loads((out / "agent" / "summary.json").read_text())
    assert qcon["trained_here"] == [False] and qcon["converged"] == [summary["converged"]]
    assert qcon["verdict"]["sentence"].find(TRAINED_ELSEWHERE) > 0
    assert "first-time model" not in qcon["verdict"]["sentence"]
    header, *rows = stdout.splitlines()
    assert header.split(",")[-1] == "verdict"
    assert [r.split(",")[-1] for r in rows] == ["", qcon["verdict"]["kind"]]


def test_trained_here_compares_the_levels_content_not_its_name(hall, tmp_path, cli):
    agent = tmp_path / "agent"
    code, _, stderr = cli("train", hall, "--epochs", "10", "--seeds", "1", "--out", agent)
    assert code == 0, stderr
    summary = json.loads((agent / "summary.json").read_text())
    assert len(summary["level_digests"]) == 1
    faster = tmp_path / "faster.yaml"  # the same name, a guard's speed changed
    faster.write_text(TINY_HALL.replace("speed: 0.25", "speed: 0.5"))
    renamed = tmp_path / "renamed.yaml"  # the same level under another name
    renamed.write_text(TINY_HALL.replace("name: tiny-hall", "name: renamed-hall"))

    def here(level: Path) -> list:
        out = tmp_path / f"sim-{level.stem}"
        code, stdout, stderr = cli("simulate", agent, level, "--runs", "2", "--json", "--out", out)
        assert code == 0, stderr
        return json.loads(stdout)[0]["trained_here"]

    assert here(hall) == [True]
    assert here(faster) == [False]
    assert here(renamed) == [True]
    # a training that recorded names only: a level of that name is unknown, not trained here
    del summary["level_digests"]
    (agent / "summary.json").write_text(json.dumps(summary))
    assert here(faster) == [None]
    other = tmp_path / "other.yaml"
    other.write_text(OTHER_HALL)
    assert here(other) == [False]  # a name it never trained on


def test_compare_qcon_png_says_the_verdict_under_its_title_as_compare_png(
    hall, tmp_path, monkeypatch
):
    import stealthsim
    from stealthsim import render

    drawn = {}

    def save_figures(jobs):  # in this process, keeping what each picture says over its map
        for path, draw in jobs:
            fig = draw()
            heading = fig._suptitle.get_text() if fig._suptitle is not None else None
            drawn[Path(path).name] = (heading, " ".join(fig.axes[0].get_title("left").split()))
        return [Path(path) for path, _ in jobs]

    monkeypatch.setattr(render, "save_figures", save_figures)
    result = stealthsim.compare(hall, ["optimal", "qcon"], runs=4)
    result.save(tmp_path / "cmp")
    said = f"QCON verdict: {result.summary['qcon']['verdict']['sentence']}"
    assert drawn["compare.png"][1] == drawn["compare-qcon.png"][1] == said
    assert drawn["compare-qcon.png"][0].startswith("tiny-hall · qcon: ")  # its title above
    assert drawn["compare-optimal.png"] == (None, "")  # no verdict: the picture as it was
