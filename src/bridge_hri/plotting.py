"""The paper's Figure 6 for one run: proximity to the goal, speed and force over task progress.

Task progress is time, normalised to [0, 1] over the run (paper, appendix B), so pauses show as
flat stretches with zero speed. Utterances are vertical markers. matplotlib is optional (extra
``plot``) and imported only here, inside :func:`plot_progress`; without it the same series are
written as CSV and the result says so.
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bridge_hri.landmarks import Landmarks
from bridge_hri.runtime.executor import Tick
from bridge_hri.runtime.script import Goal


@dataclass(frozen=True)
class Marker:
    """An utterance on the time axis."""

    time: float  # executor clock time [s]
    label: str


@dataclass(frozen=True)
class PlotResult:
    png: Path | None  # the figure, None when matplotlib is missing
    csv: Path  # the series behind it
    message: str  # one line for the user


def series(ticks: Sequence[Tick], goal: Goal | None,
           landmarks: Landmarks | None = None) -> dict[str, np.ndarray]:
    """Columns: progress, time, proximity [m], speed, commanded speed [m/s], force, target [N]."""
    t = np.array([k.time for k in ticks], dtype=np.float64)
    x = np.array([k.measured_x for k in ticks], dtype=np.float64).reshape(-1, 3)
    span = float(t[-1] - t[0]) if t.size > 1 else 0.0
    prog = (t - t[0]) / span if span > 0 else np.zeros_like(t)
    if goal is not None:
        prox = np.linalg.norm(x - goal.x, axis=1)
    elif landmarks is not None and len(landmarks):
        prox = landmarks.distances(x).min(axis=1)
    else:
        prox = np.full(t.shape, np.nan)
    return {
        "progress": prog,
        "time_s": t,
        "proximity_m": prox,
        "speed_mps": np.array([k.measured_speed for k in ticks]),
        "commanded_speed_mps": np.array([k.speed for k in ticks]),
        "force_n": np.array([k.measured_force for k in ticks]),
        "target_force_n": np.array([k.force for k in ticks]),
    }


def write_csv(path: Path, cols: dict[str, np.ndarray]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    names = list(cols)
    with path.open("w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for row in zip(*(cols[n] for n in names)):
            w.writerow([f"{float(v):.6g}" for v in row])
    return path


def plot_progress(ticks: Sequence[Tick], out: Path, *, markers: Sequence[Marker] = (),
                  goal: Goal | None = None, landmarks: Landmarks | None = None,
                  title: str = "") -> PlotResult:
    """Write ``out`` (a .png) and ``out`` with .csv; without matplotlib only the CSV."""
    out = Path(out)
    csv_path = out.with_suffix(".csv")
    if not ticks:
        write_csv(csv_path, {"progress": np.zeros(0)})
        return PlotResult(None, csv_path, "no motion was recorded; nothing to plot")
    cols = series(ticks, goal, landmarks)
    write_csv(csv_path, cols)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return PlotResult(None, csv_path, f"matplotlib is not installed: wrote {csv_path} instead "
                          "of a figure (pip install 'bridge-hri[plot]')")
    t0 = float(cols["time_s"][0])
    span = float(cols["time_s"][-1]) - t0
    fig, axes = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True)
    p = cols["progress"]
    prox_label = f"proximity to {goal.name} [cm]" if goal else "distance to nearest landmark [cm]"
    axes[0].plot(p, cols["proximity_m"] * 100, color="tab:blue")
    if goal is not None:
        axes[0].axhspan(0, goal.radius * 100, color="tab:blue", alpha=0.08, lw=0)
        axes[0].text(0.005, goal.radius * 50, "goal area", fontsize=7, color="tab:blue",
                     va="center", transform=axes[0].get_yaxis_transform())
    axes[0].set_ylabel(prox_label if len(prox_label) < 30 else "to goal [cm]")
    axes[0].set_title(title or "Task progress", fontsize=10)
    axes[1].plot(p, cols["speed_mps"], color="tab:green", label="measured")
    axes[1].plot(p, cols["commanded_speed_mps"], color="tab:green", alpha=0.35, lw=0.8,
                 label="commanded")
    axes[1].set_ylabel("speed [m/s]")
    axes[1].legend(loc="upper right", fontsize=7)
    axes[2].plot(p, cols["force_n"], color="tab:red", label="measured")
    axes[2].plot(p, cols["target_force_n"], color="tab:red", alpha=0.35, lw=0.8, ls="--",
                 label="target")
    axes[2].set_ylabel("force [N]")
    axes[2].set_xlabel("normalised task progress (time)")
    axes[2].legend(loc="upper right", fontsize=7)
    axes[2].set_xlim(0, 1)
    for m in markers:
        xm = (m.time - t0) / span if span > 0 else 0.0
        for ax in axes:
            ax.axvline(xm, color="0.4", ls=":", lw=0.9)
        axes[0].annotate(m.label, (xm, 1.0), xycoords=("data", "axes fraction"), rotation=90,
                         fontsize=6.5, va="top", ha="right", color="0.25")
    for ax in axes:
        ax.grid(alpha=0.25)
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return PlotResult(out, csv_path, f"wrote {out}")
