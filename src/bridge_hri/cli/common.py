"""Argument helpers shared by verbs."""

from __future__ import annotations

import argparse

EXAMPLES = "Examples:\n"


def add_verb(sub: argparse._SubParsersAction[argparse.ArgumentParser], name: str, help: str,
             examples: list[str], description: str | None = None) -> argparse.ArgumentParser:
    """A sub-parser whose help ends with pasteable examples."""
    return sub.add_parser(
        name, help=help, description=description or help,
        epilog=EXAMPLES + "\n".join(f"  {e}" for e in examples),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
