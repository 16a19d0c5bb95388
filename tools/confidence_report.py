"""How well the local interpreter's confidence tells its right readings from its wrong ones.

Runs an interpreter over case files (the FORMATS.md case format) and prints, besides the pass
count, the AUROC of the reply confidence against pass/fail (0.5: no better than chance, 1: every
right reading above every wrong one) and what the hybrid router would send to its LLM: the
utterances below a threshold, and how many of the failures are among them.

    python tools/confidence_report.py cases/heldout66/*.yaml
    python tools/confidence_report.py --interpreter local:rules --threshold 0.8 cases/dev/*.yaml

Only a set that has not been tuned on gives an honest figure (see ``cases/README.md``); on a
tuning set almost every case passes and the figure says little.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from bridge_hri.evaluation.cases import load_cases
from bridge_hri.evaluation.checker import check
from bridge_hri.interpret.factory import make_interpreter


def auroc(right: list[float], wrong: list[float]) -> float:
    """The chance that a right reading has a higher confidence than a wrong one (ties: half)."""
    if not right or not wrong:
        return float("nan")
    wins = sum((r > w) + 0.5 * (r == w) for r in right for w in wrong)
    return wins / (len(right) * len(wrong))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+", type=Path, help="case files")
    ap.add_argument("--interpreter", default="local", help="interpreter name (default: local)")
    ap.add_argument("--threshold", type=float, default=0.8,
                    help="the hybrid router's threshold (default: 0.8)")
    args = ap.parse_args(argv)
    interpreter = make_interpreter(args.interpreter)
    right: list[float] = []
    wrong: list[float] = []
    cases = load_cases(args.files)
    for i, case in enumerate(cases, 1):
        reply = interpreter.interpret(case.utterance, case.context())
        (right if check(case, reply).passed else wrong).append(reply.confidence)
        if i % 100 == 0:
            print(f"{i}/{len(cases)}", file=sys.stderr, flush=True)
    low = [c for c in right + wrong if c < args.threshold]
    low_wrong = [c for c in wrong if c < args.threshold]
    n = len(right) + len(wrong)
    print(f"{len(right)} passed, {len(wrong)} failed; confidence AUROC "
          f"{auroc(right, wrong):.3f}; below {args.threshold}: {len(low)}/{n} utterances, "
          f"holding {len(low_wrong)}/{len(wrong)} of the failures")
    return 0


if __name__ == "__main__":
    sys.exit(main())
