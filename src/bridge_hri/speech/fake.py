"""Scripted speech backends: dialogue and demo run with them when no speech extra is installed.

:class:`ScriptedSTT` "hears" a fixed list of utterances, one per clip; :class:`RecordingTTS` records
every sentence it is asked to say and returns silence of a plausible length. Tests assert on
``heard`` / ``spoken``: what was actually sent to the backend.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

from bridge_hri.speech.base import Audio, Transcript


class ScriptedSTT:
    """The scripted texts in order, one per :meth:`transcribe` call; "" once they run out."""

    name = "fake"

    def __init__(self, texts: Iterable[str] = (), *, latency_s: float = 0.0) -> None:
        self.texts = list(texts)
        self.latency_s = latency_s  # reported (not slept): a fake never waits
        self.heard: list[Audio] = []  # every clip passed to transcribe()
        self.connected = False
        self._next = 0

    def connect(self) -> None:
        self.connected = True

    def close(self) -> None:
        self.connected = False

    def transcribe(self, audio: Audio) -> Transcript:
        """The next scripted text, spanning the whole clip."""
        self.heard.append(audio)
        if self._next >= len(self.texts):
            return Transcript("", latency_s=self.latency_s, dropped="script exhausted")
        text = self.texts[self._next]
        self._next += 1
        return Transcript(text, 0.0, audio.duration, latency_s=self.latency_s, raw=text,
                          segments=(text,) if text else ())

    def listen(self, source: Iterable[Audio] | None = None) -> Iterator[Transcript]:
        """One transcript per clip of ``source``; with no source, the whole script as if spoken."""
        if source is None:
            source = (Audio.silence(1.0) for _ in range(len(self.texts) - self._next))
        for clip in source:
            t = self.transcribe(clip)
            if t.heard:
                yield t


class RecordingTTS:
    """Records each sentence; synthesises silence of ``seconds_per_word`` [s] a word."""

    name = "fake"

    def __init__(self, *, rate: int = 22_050, seconds_per_word: float = 0.3) -> None:
        self.rate = rate
        self.seconds_per_word = seconds_per_word
        self.spoken: list[str] = []  # every text passed to synthesize() or speak()
        self.connected = False

    def connect(self) -> None:
        self.connected = True

    def close(self) -> None:
        self.connected = False

    def synthesize(self, text: str) -> Audio:
        self.spoken.append(text)
        return Audio.silence(self.seconds_per_word * len(text.split()), self.rate)

    def speak(self, text: str, *, block: bool = True) -> bool:
        """Records ``text``; False: there is no loudspeaker behind a fake."""
        self.synthesize(text)
        return False
