"""``bridge scenarios``, ``bridge show TRAJ`` and ``bridge apply TRAJ --modification MOD.yaml``."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from bridge_hri.cli.common import add_verb
from bridge_hri.editing import PRESETS, edit, preset
from bridge_hri.errors import BridgeError, ModificationError
from bridge_hri.files import atomic_write, dump_scene, load_scene, scenario_names
from bridge_hri.modification import parse_reply
from bridge_hri.scene import Scene
from bridge_hri.sketch import landmark_list, sketch


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = add_verb(sub, "scenarios", "list the built-in scenarios", ["bridge scenarios"])
    p.set_defaults(func=run_scenarios)

    p = add_verb(sub, "show", "print a trajectory's summary table and the LLM's sketch",
                 ["bridge show bathing", "bridge show my_task.yaml --no-sketch"])
    p.add_argument("trajectory", metavar="TRAJ", help="a trajectory file or a built-in scenario")
    p.add_argument("--no-sketch", action="store_true", help="omit the per-waypoint sketch")
    p.set_defaults(func=run_show)

    p = add_verb(
        sub, "apply", "apply a modification (paper wire format) to a trajectory",
        ["bridge apply bathing --modification mod.yaml --output bathing-gentler.yaml",
         "printf 'global:\\n    force: 1/2.0\\n' > mod.yaml && "
         "bridge apply bathing --modification mod.yaml --params paper --output out.yaml"])
    p.add_argument("trajectory", metavar="TRAJ", help="a trajectory file or a built-in scenario")
    p.add_argument("--modification", "-m", required=True, metavar="MOD.yaml",
                   help="the change, in the paper's YAML wire format (a trailing sentence is fine)")
    p.add_argument("--params", choices=sorted(PRESETS), default="default",
                   help="editing gains: the paper's, or the project's tuned default")
    p.add_argument("--output", "-o", required=True, metavar="OUT.yaml",
                   help="where to write the edited trajectory (.yaml or .json)")
    p.set_defaults(func=run_apply)


def run_scenarios(args: argparse.Namespace) -> int:
    for name in scenario_names():
        s = load_scene(name)
        print(f"{name:14s} {len(s.trajectory):3d} waypoints  {s.trajectory.duration:6.1f} s  "
              f"{s.description}")
    return 0


def summary_table(scene: Scene) -> str:
    tr = scene.trajectory
    labels = scene.labels()
    rows = [f"{'wp':>3s} {'t [s]':>7s} {'x [m]':>8s} {'y [m]':>8s} {'z [m]':>8s} "
            f"{'v [m/s]':>8s} {'f [N]':>6s}  nearest landmark"]
    for i in range(len(tr)):
        x, y, z = tr.x[i]
        rows.append(f"{i + 1:3d} {tr.t[i]:7.2f} {x:8.3f} {y:8.3f} {z:8.3f} {tr.v[i]:8.3f} "
                    f"{tr.f[i]:6.2f}  {labels[i] or 'none'}")
    return "\n".join(rows)


def run_show(args: argparse.Namespace) -> int:
    scene = load_scene(args.trajectory)
    tr = scene.trajectory
    path_len = float(np.linalg.norm(np.diff(tr.x, axis=0), axis=1).sum()) if len(tr) > 1 else 0.0
    print(f"{scene.name or args.trajectory}: {scene.description}".rstrip(": "))
    print(f"{len(tr)} waypoints, {tr.duration:.1f} s, path {path_len:.2f} m, "
          f"v {tr.v.min():.3f}-{tr.v.max():.3f} m/s, f {tr.f.min():.1f}-{tr.f.max():.1f} N")
    print(f"landmarks: {landmark_list(scene.landmarks) or '(none)'}")
    print(f"frame: {', '.join(scene.frame.names())}")
    print()
    print(summary_table(scene))
    if not args.no_sketch:
        print()
        print(sketch(tr, scene.landmarks))
    return 0


def run_apply(args: argparse.Namespace) -> int:
    scene = load_scene(args.trajectory)
    mod_path = Path(args.modification)
    try:
        raw = mod_path.read_text(encoding="utf-8")
    except OSError as e:
        raise BridgeError(f"{mod_path}: cannot read: {e.strerror}") from None
    try:
        parsed = parse_reply(raw, landmarks=scene.landmarks, n_waypoints=len(scene.trajectory))
        result = edit(scene.trajectory, scene.landmarks, parsed.modification,
                      preset(args.params), frame=scene.frame)
    except ModificationError as e:
        raise BridgeError(f"{mod_path}: {e}") from None
    out = Path(args.output)
    atomic_write(out, dump_scene(scene.with_trajectory(result.trajectory),
                                 "json" if out.suffix == ".json" else "yaml"))
    moved = float(np.linalg.norm(result.displacement, axis=1).max())
    caps = f"; caps applied: {', '.join(sorted(result.capped))}" if result.capped else ""
    print(f"wrote {out} (max displacement {moved * 1000:.1f} mm, duration "
          f"{scene.trajectory.duration:.1f} -> {result.trajectory.duration:.1f} s{caps})")
    return 0
