"""``stealthsim check`` on levels whose period cannot be compiled whole."""

from __future__ import annotations

from test_time import SHORT, compile_text

# -- periods that cannot be compiled exactly -----------------------------------------------------

# a 100 x 100 map whose guard walks 99 cells and back at 0.5 per step: P = 396 steps, 3.8 MiB
BIG = """\
version: 1
name: big
size: [100, 100]
horizon: 50
start: {at: [0.5, 0.5]}
goal: {at: [99.5, 99.5]}
guards:
  - path: [[0.5, 50.5], [99.5, 50.5]]
    speed: 0.5
    mode: pingpong
    range: 3
"""


def test_a_period_over_the_memory_limit_keeps_the_horizon(monkeypatch, write_level, cli):
    monkeypatch.setenv("STEALTHSIM_MAX_FOV_MB", "1")
    world = compile_text(BIG)
    assert world.horizon == 50 and world.meta["horizon_requested"] == 50
    assert world.meta["period"] == 396
    assert world.meta["exact_steps"] == 50 == world.exact_steps
    assert world.period == 50  # beyond the horizon it wraps at T, an approximation
    assert world.time_index(50) == 0 and world.time_index(123) == 23

    path = write_level(BIG)
    code, out, err = cli("check", path)
    assert code == 0 and ": note: " not in err  # findings, notes too, go to stdout
    notes = [line for line in out.splitlines() if ": note: " in line]
    assert notes == [
        f"{path}:4: note: only steps 0..49 are exact; later steps wrap at the horizon 50 and "
        "approximate the enemies' motion: the enemies' common period of 396 steps would need "
        "3.8 MiB (396 steps x 100 x 100 cells), over the limit of 1.0 MiB "
        "(raise STEALTHSIM_MAX_FOV_MB)"
    ]
    assert "warning" not in out

    monkeypatch.delenv("STEALTHSIM_MAX_FOV_MB")  # within the default limit: exact again
    assert compile_text(BIG).horizon == 396


def test_a_period_that_is_not_a_whole_number_keeps_the_horizon(write_level, cli):
    text = SHORT.replace("period: 4}", "period: 2.5}")
    world = compile_text(text)
    assert world.meta["period"] is None
    assert world.horizon == 10 == world.exact_steps == world.period
    path = write_level(text)
    code, out, _ = cli("check", "--quiet", path)
    assert code == 0
    ((line,),) = [[ln for ln in out.splitlines()]]
    assert line.startswith(f"{path}:4: note: only steps 0..9 are exact")
    assert line.endswith("the enemies' common period is not a whole number of steps")
