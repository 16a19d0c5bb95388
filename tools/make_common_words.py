"""Regenerate src/bridge_hri/interpret/local/data/common_en.txt, the frequent English words.

The speech repair must not "correct" a frequent real word into a domain word ("later" is not
"lighter", "soup hotter" is not "softer"). The list is the 15,000 most frequent alphabetic
English words of pyspellchecker's English frequency dictionary (MIT licence, built by its author
from the OpenSubtitles2018 corpus). Run once, by hand, with the wheel unpacked:

    pip download pyspellchecker==0.9.1 --no-deps -d /tmp/psc && cd /tmp/psc && unzip -o *.whl -d x
    python tools/make_common_words.py /tmp/psc/x/spellchecker/resources/en.json.gz
"""

from __future__ import annotations

import gzip
import json
import re
import sys
from pathlib import Path

N = 15_000
OUT = Path(__file__).resolve().parents[1] / "src/bridge_hri/interpret/local/data/common_en.txt"


def main(source: str) -> None:
    with gzip.open(source) as fh:
        freq: dict[str, int] = json.loads(fh.read())
    words = [w for w, _ in sorted(freq.items(), key=lambda kv: (-kv[1], kv[0]))
             if re.fullmatch(r"[a-z]{3,}", w)][:N]
    header = ("# The 15,000 most frequent alphabetic English words (3+ letters), most frequent\n"
              "# first, from pyspellchecker 0.9.1's English frequency list (MIT licence,\n"
              "# Copyright (c) 2018-2021 Tyler Barrus; built from OpenSubtitles2018).\n"
              "# Regenerate with tools/make_common_words.py.\n")
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(header + "\n".join(words) + "\n")
    print(f"wrote {len(words)} words to {OUT}")


if __name__ == "__main__":
    main(sys.argv[1])
