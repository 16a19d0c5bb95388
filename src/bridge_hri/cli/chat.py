"""``bridge chat [TRAJ]``: talk to the robot in text; see what it says and what it changes.

Lines come from stdin (typed, or piped: ``printf 'Go slower\\n' | bridge chat``). Each line is one
utterance; lines starting with "/" are commands (/undo, /show, /help, /quit).
"""

from __future__ import annotations

import argparse
import sys
from typing import TextIO

import numpy as np

from bridge_hri.cli.common import add_verb
from bridge_hri.dialogue.log import SessionLog
from bridge_hri.dialogue.session import STRATEGIES, Session, Turn
from bridge_hri.editing import PRESETS, preset
from bridge_hri.files import load_scene
from bridge_hri.interpret.factory import add_interpreter_args, interpreter_from_args
from bridge_hri.trajectory import Trajectory

HELP = "commands: /undo (restore the trajectory before the last change), /show, /help, /quit"
MIN_RATIO = 0.005  # smallest v/f change shown (0.5 %)
MIN_DX = 0.0005  # smallest displacement shown [m]


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = add_verb(
        sub, "chat", "type utterances to the robot; see its reply, what changed and the latency",
        ["bridge chat bathing --interpreter openai:gpt-4.1",
         "bridge chat feeding --interpreter openai:qwen2.5:1.5b --base-url http://localhost:11434/v1",
         "bridge chat bathing -i openai:local --base-url http://localhost:8080/v1 "
         "--grammar-field grammar",
         "printf 'Go slower.\\n/undo\\n' | bridge chat scratching --log chat.jsonl",
         "bridge chat table-wiping --interpreter llama:qwen2.5-1.5b-instruct-q4_k_m.gguf"])
    p.add_argument("trajectory", metavar="TRAJ", nargs="?", default="bathing",
                   help="a trajectory file or a built-in scenario (default: bathing)")
    p.add_argument("--strategy", choices=STRATEGIES, default="bidirectional",
                   help="bidirectional (BRIDGE), unidirectional (edits, silent), baseline "
                        "(no edits)")
    p.add_argument("--log", metavar="FILE", default=None,
                   help="append every event to this JSON-lines log")
    p.add_argument("--params", choices=sorted(PRESETS), default="default",
                   help="editing gains: the paper's, or the project's tuned default")
    add_interpreter_args(p)
    p.set_defaults(func=run)


def change_table(before: Trajectory, after: Trajectory) -> str:
    """What changed, compactly: waypoints with the same change share a row.

    A row reads ``wp 3-4, 7  v x0.50  f x1.50  x moved 12.0 mm``; factors are new/old, and a
    change smaller than 0.5 % (or 0.5 mm) is not shown.
    """
    dx = np.linalg.norm(after.x - before.x, axis=1)
    groups: dict[str, list[int]] = {}
    for i in range(len(before)):
        cells: list[str] = []
        for q, old, new, unit in (("v", before.v[i], after.v[i], "m/s"),
                                  ("f", before.f[i], after.f[i], "N")):
            cell = _ratio(q, float(old), float(new), unit)
            if cell:
                cells.append(cell)
        if dx[i] >= MIN_DX:
            cells.append(f"x moved {dx[i] * 1000:.0f} mm")
        if cells:
            groups.setdefault("  ".join(cells), []).append(i + 1)
    if not groups:
        return "  (no change)"
    rows = [f"  wp {_ranges(wps):<16s} {text}" for text, wps in groups.items()]
    tail = [f"duration {before.duration:.1f} s -> {after.duration:.1f} s"]
    if not np.array_equal(before.v, after.v):
        tail.append(f"v {before.v.min():.3f}-{before.v.max():.3f} -> "
                    f"{after.v.min():.3f}-{after.v.max():.3f} m/s")
    if not np.array_equal(before.f, after.f):
        tail.append(f"f {before.f.min():.1f}-{before.f.max():.1f} -> "
                    f"{after.f.min():.1f}-{after.f.max():.1f} N")
    rows.append("  " + "; ".join(tail))
    return "\n".join(rows)


def _ratio(q: str, old: float, new: float, unit: str) -> str:
    if old > 0:
        return f"{q} x{new / old:.2f}" if abs(new / old - 1.0) >= MIN_RATIO else ""
    return f"{q} {old:g}->{new:g} {unit}" if new != old else ""


def _ranges(numbers: list[int]) -> str:
    """[1, 2, 3, 7, 9, 10] -> "1-3, 7, 9-10"."""
    out: list[str] = []
    start = prev = numbers[0]
    for n in [*numbers[1:], None]:
        if n is not None and n == prev + 1:
            prev = n
            continue
        out.append(str(start) if start == prev else f"{start}-{prev}")
        if n is not None:
            start = prev = n
    return ", ".join(out)


def print_turn(turn: Turn, out: TextIO) -> None:
    r = turn.reply
    if turn.spoken:
        print(f"robot: {turn.spoken}", file=out)
    elif r.sentence:
        print(f"robot (silent under this strategy): {r.sentence}", file=out)
    if turn.stop:
        print("  STOP: the robot stops now", file=out)
    elif turn.changed:
        print(change_table(turn.before, turn.after), file=out)
    elif r.clarification:
        print("  (no change; waiting for an answer)" if turn.spoken else "  (no change)",
              file=out)
    else:
        print("  (no change)", file=out)
    if r.error:
        print(f"  [{r.error}]", file=out)
    caps = f", capped: {', '.join(sorted(turn.capped))}" if turn.capped else ""
    stages = ", ".join(f"{k} {v * 1000:.0f} ms" for k, v in turn.timings.items()
                       if k != "total" and v >= 0.0005)
    print(f"  {turn.latency_s * 1000:.0f} ms{f' ({stages})' if stages else ''} "
          f"via {r.source or 'interpreter'}, trajectory version {turn.version}{caps}", file=out)


def run(args: argparse.Namespace) -> int:
    scene = load_scene(args.trajectory)
    interpreter = interpreter_from_args(args)
    connect = getattr(interpreter, "connect", None)
    if callable(connect):
        connect()  # fail now on a bad key or model file, not on the first utterance
    log = SessionLog(args.log) if args.log else None
    session = Session(scene, interpreter, strategy=args.strategy, params=preset(args.params),
                      log=log)
    out = sys.stdout
    tty = sys.stdin.isatty()
    print(f"chat with the robot on '{scene.name or args.trajectory}' "
          f"({len(scene.trajectory)} waypoints, {interpreter.name}, {args.strategy}); "
          f"{HELP}", file=out)
    try:
        while True:
            if tty:
                print("you> ", end="", file=out, flush=True)
            line = sys.stdin.readline()
            if not line:
                break
            text = line.strip()
            if not text:
                continue
            if not tty:
                print(f"you> {text}", file=out)
            if text.startswith("/"):
                cmd = text.split()[0].lower()
                if cmd in ("/quit", "/exit", "/q"):
                    break
                if cmd == "/undo":
                    print_turn(session.undo(), out)
                elif cmd == "/show":
                    from bridge_hri.cli.core_cmds import summary_table

                    print(summary_table(session.scene), file=out)
                else:
                    print(HELP, file=out)
                continue
            print_turn(session.handle(text), out)
            out.flush()
    finally:
        if log is not None:
            log.close()
        closer = getattr(interpreter, "close", None)
        if callable(closer):
            closer()
    return 0
