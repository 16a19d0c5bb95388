"""Live speech in: the robot slows to rest as soon as someone *starts* speaking.

The paper paused once the whole utterance had been transcribed (section 4.1). With a live
microphone this module pauses at the onset instead (DESIGN: "pauses when speech starts"): the
endpointer's ``in_speech`` flag turns on ~0.1 s into the utterance, ``on_start`` fires (the
executor decelerates), the utterance is transcribed when it ends, and its text goes to the live
loop, which resumes after handling it. When nothing trustworthy was heard (a cough, a
hallucination dropped by the filter) ``on_nothing`` fires so motion resumes at once.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from typing import Any

import numpy as np

from bridge_hri.speech.audio import resample
from bridge_hri.speech.base import RATE_STT
from bridge_hri.speech.endpoint import EndpointConfig, Endpointer


class SpeechInput:
    """Utterance texts from a stream of sample blocks, with onset and nothing-heard callbacks."""

    def __init__(self, stt: Any, blocks: Iterable[np.ndarray], rate: int, *,
                 on_start: Callable[[], None] | None = None,
                 on_nothing: Callable[[], None] | None = None,
                 config: EndpointConfig | None = None) -> None:
        self.stt = stt  # a bridge_hri.speech.base.SpeechToText, connected
        self.blocks = blocks
        self.rate = int(rate)  # [Hz] of the blocks
        self.on_start = on_start
        self.on_nothing = on_nothing
        self.config = config
        self.latencies: list[float] = []  # [s] speech-to-text time per utterance
        self.dropped: list[str] = []  # why each unheard utterance was dropped

    def _transcribe(self, clip: Any) -> str:
        tr = self.stt.transcribe(resample(clip, RATE_STT))
        self.latencies.append(float(tr.latency_s))
        if not tr.heard:
            self.dropped.append(tr.dropped or "nothing said")
            if self.on_nothing is not None:
                self.on_nothing()
            return ""
        return str(tr.text)

    def texts(self) -> Iterator[str]:
        ep = Endpointer(self.rate, self.config)
        was = False
        for block in self.blocks:
            for clip in ep.feed(block):
                was = False
                text = self._transcribe(clip)
                if text:
                    yield text
            if ep.in_speech and not was and self.on_start is not None:
                self.on_start()
            was = ep.in_speech
        last = ep.flush()
        if last is not None:
            text = self._transcribe(last)
            if text:
                yield text
