"""``bridge train-frame``: train (or cross-validate) the local interpreter's frame model."""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from bridge_hri.cli.common import add_verb
from bridge_hri.errors import ConfigError
from bridge_hri.evaluation import frame_training as ft
from bridge_hri.interpret.local.learned import MODEL_PATH


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> argparse.ArgumentParser:
    p = add_verb(
        sub, "train-frame",
        "Train the local interpreter's frame model on case sets (or cross-validate it).",
        [
            "bridge train-frame                       # cases/training-sets.txt -> shipped model",
            "bridge train-frame --cv 6                # rules alone vs rules + model, by set",
            "bridge train-frame --sets my-sets.txt --out my-frame.npz",
            "bridge eval cases/dev/*.yaml --interpreter local:rules   # the rules alone",
        ],
        description="The frame model is the local interpreter's learned second opinion: which "
                    "quantities an utterance asks to change and which way, and whether it is a "
                    "request, a vague complaint or small talk. It learns from case files "
                    "(FORMATS.md section 2). List only sets that have been measured: a held-back "
                    "set used for training no longer measures anything.",
    )
    p.add_argument("--sets", type=Path, default=Path("cases/training-sets.txt"), metavar="FILE",
                   help="set directories, one per line, relative to FILE "
                        "(default: cases/training-sets.txt)")
    p.add_argument("--out", type=Path, default=MODEL_PATH, metavar="OUT.npz",
                   help="where to write the model (default: the one the package ships)")
    p.add_argument("--cv", type=int, default=0, metavar="K",
                   help="instead of training, hold out every K-th set in turn and compare the "
                        "rules alone with rules + a model trained on the rest")
    p.set_defaults(func=run)
    return p


def run(args: argparse.Namespace) -> int:
    dirs = ft.read_sets_file(args.sets)
    start = time.perf_counter()
    sets = ft.load_sets(dirs, ft.say)
    if args.cv:
        if not 2 <= args.cv <= len(sets):
            raise ConfigError(f"--cv must be between 2 and the number of sets ({len(sets)})")
        rules, both, changed = ft.cross_validate(sets, args.cv, ft.say)
        for line in changed:
            print(line)
        print(f"rules alone:  {rules.line()}")
        print(f"rules + model: {both.line()}")
        return 0
    model = ft.train_sets(sets, dirs, ft.say)
    try:
        model.save(args.out)
    except OSError as e:
        raise ConfigError(f"cannot write the model {args.out}: {e.strerror}") from None
    print(f"wrote {args.out}: {len(model.vocab)} features, {model.meta['cases']} cases from "
          f"{len(sets)} sets, in {time.perf_counter() - start:.0f} s")
    return 0
