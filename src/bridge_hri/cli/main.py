"""``bridge <verb>``: one entry point. Each verb lives in its own module with ``register(sub)``.

A verb module defines ``register(subparsers) -> argparse.ArgumentParser`` and sets the parser's
``func`` default to a callable ``(args) -> int``. Verbs only parse arguments, build objects through
the factories and hand off; errors derived from BridgeError become one line and exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from bridge_hri import __version__
from bridge_hri.cli.common import import_optional
from bridge_hri.errors import BridgeError

VERB_MODULES = (
    "bridge_hri.cli.core_cmds",  # scenarios, show, apply
    "bridge_hri.cli.chat",  # chat
    "bridge_hri.cli.eval_cmd",  # eval
    "bridge_hri.cli.demo",  # demo, run
    "bridge_hri.cli.bench",  # bench
    "bridge_hri.cli.train_cmd",  # train-frame
)


class _Formatter(argparse.RawDescriptionHelpFormatter):
    pass


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="bridge",
        description="Change an assistive robot's trajectory by speaking to it (BRIDGE, HRI '26).",
        epilog="Examples:\n  bridge demo\n  bridge show bathing\n  bridge chat scratching\n"
               "  bridge eval cases/dev/*.yaml --report report.json\n  bridge bench --json",
        formatter_class=_Formatter,
    )
    parser.add_argument("--version", action="version", version=f"bridge-hri {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    for name in VERB_MODULES:
        module = import_optional(name)
        if module is not None:
            module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        parser.print_help()
        return 2
    try:
        return int(func(args) or 0)
    except BridgeError as e:
        print(f"bridge {args.verb}: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
