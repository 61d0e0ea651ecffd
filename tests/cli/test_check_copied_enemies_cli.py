"""``stealthsim batch`` shows ``check``'s design warnings (a copied enemy) and still runs."""

from __future__ import annotations

import json

from test_check_copied_enemies import BASE


def test_batch_reports_checks_warnings_and_still_runs(tmp_path, cli):
    text = "guards:\n  - path: [[5.5, 4.5], [9.5, 4.5]]\n  - path: [[5.5, 4.5], [9.5, 4.5]]\n"
    (tmp_path / "levels").mkdir()
    (tmp_path / "levels" / "dup.yaml").write_text(BASE + text)
    out = tmp_path / "results.json"
    code, _, err = cli(
        "batch", tmp_path / "levels", "--methods", "optimal", "--no-cache", "-j", "1", "-o", out
    )
    assert code == 0
    warning = "dup.yaml:8: warning: guards[0] and guards[1] stand in the same cell [5, 4]"
    assert warning in err
    (level,) = json.loads(out.read_text())["levels"]
    assert level["solvable"] is True
    assert [w.split(": ", 1)[1] for w in level["warnings"]] == [
        "warning: guards[0] and guards[1] stand in the same cell [5, 4] facing the same way "
        "at t = 0 (one enemy copied twice?)"
    ]
