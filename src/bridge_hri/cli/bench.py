"""``bridge bench``: speed figures as one JSON object (or a readable table)."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from bridge_hri.bench import MODULES
from bridge_hri.cli.common import add_verb, import_optional


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = add_verb(sub, "bench", "measure speed: editing, interpretation, runtime",
                 ["bridge bench --json", "bridge bench --only core --json"])
    p.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    p.add_argument("--only", action="append", default=None, metavar="AREA",
                   help="run only this area (core, interpret, runtime); repeatable")
    p.add_argument("--quick", action="store_true", help="fewer repetitions (for smoke tests)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    out: dict[str, Any] = {}
    for name in MODULES:
        area = name.rsplit(".", 1)[1]
        if args.only and area not in args.only:
            continue
        module = import_optional(name)
        if module is None:
            continue
        print(f"bench: {area} ...", file=sys.stderr, flush=True)
        out.update(module.run(quick=args.quick))
    if args.json:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k:32s} {json.dumps(v)}")
    return 0
