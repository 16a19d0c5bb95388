"""Energy-based endpointing: cut a stream of audio into utterances, one per thing a person said.

Why energy and not a neural VAD here: it costs microseconds per 30 ms frame, needs no model, and
its only job is to decide *when to hand a chunk to Whisper*; Whisper's own VAD (silero, inside
faster-whisper) and the hallucination filter then judge what is in the chunk. The threshold adapts
to the room: ``max(threshold_dbfs, noise floor + margin_db)``, the floor being the 10th percentile
of the last :data:`FLOOR_WINDOW_S` of frames (pauses between words keep it at the room's level
even while someone talks; a steady fan then never reads as speech).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from bridge_hri.speech.audio import FRAME_S, frame_dbfs, read_wav, resample
from bridge_hri.speech.base import RATE_STT, Audio, SpeechError

FLOOR_WINDOW_S = 5.0  # [s] history the noise floor is taken over
FLOOR_MIN_S = 0.3  # [s] history needed before the floor is trusted (before: threshold_dbfs alone)


@dataclass(frozen=True)
class EndpointConfig:
    """When an utterance starts and ends (all times in seconds)."""

    threshold_dbfs: float = -45.0  # [dBFS] voiced: louder than this and the adaptive floor
    margin_db: float = 10.0  # [dB] voiced means this far above the running noise floor
    start_s: float = 0.09  # [s] voiced time in a row that opens an utterance
    end_silence_s: float = 0.6  # [s] unvoiced time in a row that closes it
    pre_roll_s: float = 0.2  # [s] kept before the opening frame (soft onsets)
    post_roll_s: float = 0.2  # [s] kept after the last voiced frame
    max_s: float = 15.0  # [s] longest utterance before it is cut anyway

    def __post_init__(self) -> None:
        for name in ("start_s", "end_silence_s", "max_s"):
            if getattr(self, name) <= 0:
                raise SpeechError(f"{name} must be positive, got {getattr(self, name)}",
                                  backend="endpoint")
        for name in ("pre_roll_s", "post_roll_s", "margin_db"):
            if getattr(self, name) < 0:
                raise SpeechError(f"{name} must be >= 0, got {getattr(self, name)}",
                                  backend="endpoint")


class Endpointer:
    """Feed blocks of any length with :meth:`feed`; it returns the utterances they completed."""

    def __init__(self, rate: int, config: EndpointConfig | None = None) -> None:
        self.rate = int(rate)
        self.config = config or EndpointConfig()
        self._n = max(1, round(FRAME_S * self.rate))  # samples per frame
        self._pending = np.zeros(0, dtype=np.float32)
        self._pre: deque[np.ndarray] = deque(maxlen=max(1, round(self.config.pre_roll_s / FRAME_S)))
        self._utt: list[np.ndarray] = []
        self._candidate: list[np.ndarray] = []
        self._voiced_run = 0
        self._silent_run = 0
        self._history: deque[float] = deque(maxlen=round(FLOOR_WINDOW_S / FRAME_S))
        self.in_speech = False

    @property
    def threshold_dbfs(self) -> float:
        """The current voiced/unvoiced threshold [dBFS]."""
        c = self.config
        if len(self._history) * FRAME_S < FLOOR_MIN_S - 1e-9:
            return c.threshold_dbfs
        floor = float(np.percentile(np.fromiter(self._history, float), 10))
        return max(c.threshold_dbfs, floor + c.margin_db)

    def feed(self, block: np.ndarray) -> list[Audio]:
        """Add samples (float32 mono at ``rate``); the utterances completed by them."""
        x = np.concatenate([self._pending, np.asarray(block, dtype=np.float32).reshape(-1)])
        usable = len(x) - len(x) % self._n
        self._pending = x[usable:]
        out: list[Audio] = []
        for frame in x[:usable].reshape(-1, self._n):
            done = self._frame(frame)
            if done is not None:
                out.append(done)
        return out

    def flush(self) -> Audio | None:
        """End of stream: the utterance in progress, if any."""
        if self._pending.size and self.in_speech:
            self._utt.append(self._pending)
        self._pending = np.zeros(0, dtype=np.float32)
        return self._close() if self.in_speech else None

    def _frame(self, frame: np.ndarray) -> Audio | None:
        c = self.config
        db = float(frame_dbfs(Audio(frame, self.rate), FRAME_S)[0])
        self._history.append(db)
        voiced = db > self.threshold_dbfs
        if not self.in_speech:
            if voiced:
                self._candidate.append(frame)
                self._voiced_run += 1
                if self._voiced_run * FRAME_S >= c.start_s - 1e-9:
                    self.in_speech = True
                    self._utt = [*self._pre, *self._candidate]
                    self._candidate, self._silent_run = [], 0
                    self._pre.clear()
            else:
                self._pre.extend(self._candidate)
                self._pre.append(frame)
                self._candidate, self._voiced_run = [], 0
            return None
        self._utt.append(frame)
        self._silent_run = 0 if voiced else self._silent_run + 1
        if (self._silent_run * FRAME_S >= c.end_silence_s - 1e-9
                or (len(self._utt) + 1) * FRAME_S > c.max_s + 1e-9):
            return self._close()
        return None

    def _close(self) -> Audio:
        keep_tail = round(self.config.post_roll_s / FRAME_S)
        frames = self._utt
        if self._silent_run > keep_tail:
            frames = frames[: len(frames) - (self._silent_run - keep_tail)]
        self._utt, self._silent_run, self._voiced_run = [], 0, 0
        self.in_speech = False
        return Audio(np.concatenate(frames) if frames else np.zeros(0, np.float32), self.rate)


def split_utterances(audio: Audio, config: EndpointConfig | None = None) -> list[Audio]:
    """The utterances in a recording (e.g. a WAV with several commands and pauses between)."""
    ep = Endpointer(audio.rate, config)
    out = ep.feed(audio.samples)
    last = ep.flush()
    return [*out, last] if last is not None else out


def file_source(path: str, config: EndpointConfig | None = None,
                rate: int = RATE_STT) -> Iterator[Audio]:
    """Utterances of a WAV file at ``rate`` [Hz]: the ``--listen FILE.wav`` input."""
    yield from split_utterances(resample(read_wav(path), rate), config)


def stream_utterances(blocks: Iterable[np.ndarray], rate: int,
                      config: EndpointConfig | None = None) -> Iterator[Audio]:
    """Utterances of a live stream of sample blocks at ``rate`` [Hz], as each one ends."""
    ep = Endpointer(rate, config)
    for block in blocks:
        yield from ep.feed(block)
    last = ep.flush()
    if last is not None:
        yield last
