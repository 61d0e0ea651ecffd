"""Regenerate docs/gallery/: every kind of stealthsim picture on the shipped levels.

Run from the repository root with the venv's Python (about a minute and a half; tiny trainings):

    python scripts/gallery.py

The pictures come from the library calls behind the commands (``stealthsim.compare``,
``stealthsim.api.sweep``) and the render functions; they are written small (80 dpi PNG) so the
gallery stays under about 3 MB.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "gallery"
DPI = 80


def main() -> None:
    """Regenerate every picture of docs/gallery/."""
    import stealthsim
    from stealthsim import render
    from stealthsim.api import sweep
    from stealthsim.sweep import write_sweep

    OUT.mkdir(parents=True, exist_ok=True)
    for old in OUT.glob("*.png"):
        old.unlink()

    def save(fig, name: str) -> None:
        render.save_figure(fig, OUT / name, dpi=DPI)

    fig6 = stealthsim.load_level(ROOT / "levels/paper/fig6.yaml")
    t3 = stealthsim.load_level(ROOT / "levels/train/t3-pillar-hall.yaml")
    fig9 = stealthsim.load_level(ROOT / "levels/paper/fig9.yaml")
    save(render.render_level(fig6), "still-fig6.png")
    save(render.render_level(t3), "still-t3.png")
    save(render.render_level(t3, t=40), "seen-t3-t40.png")

    with tempfile.TemporaryDirectory(prefix="stealthsim-gallery-") as tmp:
        runs_dir = Path(tmp) / "fig9"
        result = stealthsim.compare(
            ROOT / "levels/paper/fig9.yaml",
            ["optimal", "rrt", "qcon"],
            runs=6,
            seeds=1,
            epochs=20,
            out=runs_dir,
            cache=ROOT / ".stealthsim-cache" / "models",
        )
        result.save(runs_dir)
        for png in sorted(runs_dir.glob("compare*.png")):
            shutil.copy(png, OUT / f"fig9-{png.name}")
        runs = result.trajectories
        pooled = [tr for m in ("qcon", "rrt") for tr in runs.get(m, [])]
        save(render.render_heatmap(fig9, pooled), "fig9-heatmap.png")
        curve = next(runs_dir.rglob("learning_curve.png"), None)
        if curve is not None:
            shutil.copy(curve, OUT / "fig9-learning-curve.png")

        film = Path(tmp) / "fig9.gif"
        shown = [runs["optimal"][0], runs["rrt"][render.pick_run(runs["rrt"])[0]]]
        render.animate(fig9, film, shown, t0=0, t1=40)
        from PIL import Image

        with Image.open(film) as im:
            im.seek(im.n_frames - 1)  # the last frame: the whole trail so far
            im.convert("RGB").save(OUT / "fig9-animation-frame.png", optimize=True)

        sweep_dir = Path(tmp) / "sweep"
        swept = sweep(
            ROOT / "levels/paper/fig6.yaml",
            ["guards[0].speed=0.5:1.5:3"],
            "optimal,rrt",
            runs=3,
            rrt_iterations=3000,
            cache=None,
        )
        write_sweep(swept, sweep_dir)
        for metric in ("success_rate", "mean_steps_success"):  # the two docs/gallery.md shows
            png = sweep_dir / "plots" / f"{metric}-vs-guards-0-speed.png"
            shutil.copy(png, OUT / f"sweep-fig6-{png.name}")

    total = sum(p.stat().st_size for p in OUT.glob("*.png"))
    print(f"wrote {len(list(OUT.glob('*.png')))} pictures to {OUT} ({total / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
