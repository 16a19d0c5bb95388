"""``bridge eval FILE...``: run interpretation cases and report (FORMATS.md section 2).

Prints one line per failed case and ends with ``N passed, M failed``. Exit status 0 whatever the
accuracy; 2 (through :class:`CaseFileError`) only when a file cannot be read.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from bridge_hri.cli.common import add_verb
from bridge_hri.errors import CaseFileError, ConfigError
from bridge_hri.evaluation.cases import load_cases
from bridge_hri.evaluation.runner import run_cases, select
from bridge_hri.files import atomic_write
from bridge_hri.interpret.factory import add_interpreter_args, interpreter_from_args

PROGRESS_AFTER_S = 2.0  # print progress on stderr only for runs longer than this


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> argparse.ArgumentParser:
    p = add_verb(
        sub, "eval", "Measure an interpreter on case files (utterance -> expected effect).",
        [
            "bridge eval cases/dev/*.yaml",
            "bridge eval cases/dev/*.yaml --interpreter fake:cases/dev/gold.yaml",
            "bridge eval --split heldout --report heldout.json",
            "bridge eval --split dev --tag stop --tag hist",
            "bridge eval cases/dev/*.yaml --interpreter openai:gpt-4.1",
        ],
        description="Run each case's utterance through an interpreter, apply the interpreted "
                    "change to the case's trajectory and check the effect (FORMATS.md section 2). "
                    "Reply maps (fake:FILE files such as gold.yaml) among the files are skipped.",
    )
    p.add_argument("files", nargs="*", metavar="FILE", help="case files (YAML)")
    p.add_argument("--split", action="append", default=[], metavar="NAME",
                   help="add every case file of cases/NAME/ (e.g. dev, heldout); repeatable")
    p.add_argument("--cases-dir", default="cases", metavar="DIR",
                   help="where --split looks (default: ./cases)")
    p.add_argument("--tag", action="append", default=[], metavar="PREFIX",
                   help="only cases whose id starts with PREFIX- (e.g. stop, obj, obj-ctr); "
                        "repeatable")
    p.add_argument("--report", type=Path, default=None, metavar="OUT.json",
                   help="write the JSON report here (atomically)")
    p.add_argument("--quiet", "-q", action="store_true", help="no progress on stderr")
    add_interpreter_args(p)
    p.set_defaults(func=run)
    return p


def _files(args: argparse.Namespace) -> list[Path]:
    files = [Path(f) for f in args.files]
    for split in args.split:
        d = Path(args.cases_dir) / split
        found = sorted([*d.glob("*.yaml"), *d.glob("*.yml")])
        if not found:
            raise CaseFileError("no case files for this split", source=str(d))
        files += found
    if not files:
        raise CaseFileError("no case files given (name FILEs or use --split NAME)",
                            source="<command line>")
    return files


def run(args: argparse.Namespace) -> int:
    cases = load_cases(
        _files(args),
        on_skip=lambda p: print(f"bridge eval: skipping {p} (a reply map, not a case file)",
                                file=sys.stderr))
    cases = select(cases, args.tag)
    interpreter = interpreter_from_args(args)
    start = time.perf_counter()
    state = {"last": start}

    def progress(done: int, total: int) -> None:
        now = time.perf_counter()
        if args.quiet or now - start < PROGRESS_AFTER_S:
            return
        if now - state["last"] >= 1.0 or done == total:
            state["last"] = now
            print(f"bridge eval: {done}/{total} cases", file=sys.stderr, flush=True)

    # Load and warm a model (or surface a bad key) once, before the first case is timed.
    connect = getattr(interpreter, "connect", None)
    if callable(connect):
        connect()
    try:
        report = run_cases(cases, interpreter, progress=progress)
    finally:
        close = getattr(interpreter, "close", None)
        if callable(close):
            close()
    for r in report.results:
        if not r.passed:
            print(r.line())
    if args.report is not None:
        try:
            atomic_write(args.report, report.to_json())
        except OSError as e:
            raise ConfigError(f"cannot write the report {args.report}: {e.strerror}") from None
    print(report.summary_line())
    return 0
