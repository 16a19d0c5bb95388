"""The speech seams: a clip of audio, what was heard in it, and the two small backend Protocols.

Speech sits at the edge of the loop (microphone -> text -> Session; sentence -> loudspeaker), so
these types carry no trajectory notions. Backends (faster-whisper, piper, espeak-ng) live one per
module and are built through :mod:`bridge_hri.speech.factory`; each Protocol has a scripted fake in
:mod:`bridge_hri.speech.fake`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from bridge_hri.errors import BackendError

RATE_STT = 16_000  # [Hz] what Whisper expects; microphones and files are resampled to it


class SpeechError(BackendError):
    """A speech backend failed or is missing; ``backend`` names it (e.g. "espeak-ng")."""

    def __init__(self, message: str, *, backend: str) -> None:
        self.backend = backend
        self.message = message
        super().__init__(f"{backend}: {message}")


@dataclass(frozen=True, eq=False)
class Audio:
    """Mono audio: ``samples`` float32 in [-1, 1], shape (n,), at ``rate`` [Hz]."""

    samples: np.ndarray  # (n,) float32, mono
    rate: int  # [Hz]

    def __post_init__(self) -> None:
        s = np.asarray(self.samples)
        if s.ndim == 2:  # (n, channels): average to mono
            s = s.mean(axis=1)
        if s.ndim != 1:
            raise SpeechError(f"audio must be mono (n,) or (n, channels), got shape {s.shape}",
                              backend="audio")
        if int(self.rate) <= 0:
            raise SpeechError(f"sample rate must be positive, got {self.rate}", backend="audio")
        s = np.ascontiguousarray(s, dtype=np.float32)
        if not np.all(np.isfinite(s)):
            raise SpeechError("audio contains NaN or inf", backend="audio")
        s.setflags(write=False)
        object.__setattr__(self, "samples", s)
        object.__setattr__(self, "rate", int(self.rate))

    @classmethod
    def silence(cls, seconds: float, rate: int = RATE_STT) -> Audio:
        """``seconds`` [s] of digital silence."""
        return cls(np.zeros(max(0, round(seconds * rate)), dtype=np.float32), rate)

    @property
    def duration(self) -> float:
        """Length [s]."""
        return len(self.samples) / self.rate

    def __len__(self) -> int:
        return len(self.samples)

    def slice(self, start_s: float, end_s: float) -> Audio:
        """The part between ``start_s`` and ``end_s`` [s], clipped to the clip."""
        a = max(0, int(start_s * self.rate))
        b = min(len(self.samples), max(a, int(np.ceil(end_s * self.rate))))
        return Audio(self.samples[a:b], self.rate)

    def concat(self, *others: Audio) -> Audio:
        """This clip followed by ``others`` (all at this clip's rate)."""
        for o in others:
            if o.rate != self.rate:
                raise SpeechError(f"cannot join {o.rate} Hz to {self.rate} Hz; resample first",
                                  backend="audio")
        return Audio(np.concatenate([self.samples, *(o.samples for o in others)]), self.rate)


@dataclass(frozen=True)
class Transcript:
    """What a speech-to-text backend heard in one clip.

    ``text`` is what the rest of the loop sees: "" when nothing trustworthy was said (silence, or a
    hallucination the filter dropped; ``dropped`` then says why and ``raw`` keeps the model's text).
    Times [s] are within the clip; ``latency_s`` is the wall time the backend took.
    """

    text: str
    start_s: float = 0.0  # [s] first kept segment's start
    end_s: float = 0.0  # [s] last kept segment's end
    no_speech_prob: float = 0.0  # the model's probability that there was no speech (max over kept)
    avg_logprob: float = 0.0  # mean token log-probability of the kept segments
    latency_s: float = 0.0  # [s] wall time of transcribe()
    raw: str = ""  # the model's text before filtering
    dropped: str = ""  # why the text was dropped ("" when kept or nothing was said)
    segments: tuple[str, ...] = field(default=())  # kept segment texts, in order

    @property
    def heard(self) -> bool:
        """True when there is text for the dialogue."""
        return bool(self.text)


@runtime_checkable
class SpeechToText(Protocol):
    """Speech in: audio clips (a WAV file, or a microphone's utterances) to text."""

    name: str

    def connect(self) -> None:
        """Load the model (the slow part); idempotent."""

    def close(self) -> None:
        """Free the model."""

    def transcribe(self, audio: Audio) -> Transcript:
        """Text of one clip (any rate; resampled as needed). Empty text when nothing was said."""
        ...

    def listen(self, source: Iterable[Audio]) -> Iterator[Transcript]:
        """One transcript per utterance of ``source`` that had words in it (silence is skipped)."""
        ...


@runtime_checkable
class TextToSpeech(Protocol):
    """Speech out: a sentence to audio, and optionally to the loudspeaker."""

    name: str

    def connect(self) -> None:
        """Load the voice; idempotent."""

    def close(self) -> None:
        """Free the voice."""

    def synthesize(self, text: str) -> Audio:
        """The sentence as audio."""
        ...

    def speak(self, text: str, *, block: bool = True) -> bool:
        """Say ``text`` on the loudspeaker. ``block=False`` returns at once (a background
        :class:`~bridge_hri.speech.speaker.Speaker` plays it). False when no playback is
        possible."""
        ...


def listen_with(stt: SpeechToText, source: Iterable[Audio]) -> Iterator[Transcript]:
    """The shared ``listen`` body: transcribe each utterance, yield those with text."""
    for chunk in source:
        t = stt.transcribe(chunk)
        if t.heard:
            yield t
