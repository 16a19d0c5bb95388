"""Argument helpers shared by verbs."""

from __future__ import annotations

import argparse
import importlib
from types import ModuleType

EXAMPLES = "Examples:\n"


def add_verb(sub: argparse._SubParsersAction[argparse.ArgumentParser], name: str, help: str,
             examples: list[str], description: str | None = None) -> argparse.ArgumentParser:
    """A sub-parser whose help ends with pasteable examples."""
    return sub.add_parser(
        name, help=help, description=description or help,
        epilog=EXAMPLES + "\n".join(f"  {e}" for e in examples),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def import_optional(name: str) -> ModuleType | None:
    """Import module ``name``; None when that module itself does not exist (a part not installed).

    A missing dependency *inside* the module still raises: that is a bug to see, not to skip.
    """
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as e:
        if e.name == name:
            return None
        raise
