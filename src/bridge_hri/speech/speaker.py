"""Speaking in the background, so that a sentence never holds up motion.

A :class:`Speaker` owns one worker thread and a queue: :meth:`Speaker.say` returns at once; the
worker synthesises each sentence, plays it (or, with no loudspeaker, writes it to a WAV file in
``out_dir``), and records what happened in :attr:`Speaker.said`. Failures are recorded, never
raised into the caller's (the control loop's) thread.
"""

from __future__ import annotations

import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

from bridge_hri.speech.audio import write_wav
from bridge_hri.speech.base import Audio
from bridge_hri.speech.devices import has_playback, play


class _Synth(Protocol):
    def synthesize(self, text: str) -> Audio: ...


@dataclass(frozen=True)
class Said:
    """One sentence the speaker handled."""

    index: int  # order of say() calls, from 1
    text: str
    played: bool  # reached a loudspeaker
    path: Path | None  # the WAV written when it did not (and out_dir was given)
    synth_s: float  # [s] synthesis time
    audio_s: float  # [s] length of the speech
    error: str = ""  # what went wrong, "" when nothing did


class Speaker:
    """Non-blocking text-to-speech: ``Speaker(tts, out_dir=...)``, then ``say(text)``."""

    def __init__(self, tts: _Synth, *, out_dir: str | Path | None = None,
                 player: Callable[[Audio], bool] = play, write_always: bool = False) -> None:
        self.tts = tts
        self.out_dir = Path(out_dir) if out_dir is not None else None
        self.player = player
        self.write_always = write_always  # also write a WAV for sentences that were played
        self.said: list[Said] = []
        self._queue: queue.Queue[tuple[int, str] | None] = queue.Queue()
        self._thread: threading.Thread | None = None
        self._count = 0
        self._done = threading.Condition()
        self._finished = 0
        self._lock = threading.Lock()

    def connect(self) -> None:
        """Start the worker thread (say() does it on first use)."""
        with self._lock:
            if self._thread is None or not self._thread.is_alive():
                self._thread = threading.Thread(target=self._run, name="bridge-speaker",
                                                daemon=True)
                self._thread.start()

    def say(self, text: str, *, interrupt: bool = False) -> int:
        """Queue ``text``; returns its index at once. ``interrupt`` drops sentences still waiting
        (use it for "Stopping.": the newest news wins)."""
        self.connect()
        if interrupt:
            self._drop_pending()
        with self._lock:
            self._count += 1
            index = self._count
        self._queue.put((index, text))
        return index

    def wait(self, timeout: float | None = None) -> bool:
        """Block until every queued sentence is handled; False on timeout [s]."""
        deadline = None if timeout is None else time.monotonic() + timeout
        with self._done:
            while self._finished < self._count:
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    return False
                self._done.wait(left)
        return True

    def close(self, timeout: float | None = 10.0) -> None:
        """Finish the queued sentences (up to ``timeout`` [s]) and stop the worker."""
        if self._thread is None:
            return
        self._queue.put(None)
        self._thread.join(timeout)
        self._thread = None

    def __enter__(self) -> Speaker:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _drop_pending(self) -> None:
        while True:
            try:
                item = self._queue.get_nowait()
            except queue.Empty:
                return
            if item is None:
                self._queue.put(None)
                return
            self._record(Said(item[0], item[1], False, None, 0.0, 0.0, "interrupted"))

    def _record(self, said: Said) -> None:
        with self._done:
            self.said.append(said)
            self._finished += 1
            self._done.notify_all()

    def _run(self) -> None:
        while True:
            item = self._queue.get()
            if item is None:
                return
            self._record(self._speak(*item))

    def _speak(self, index: int, text: str) -> Said:
        t0 = time.perf_counter()
        try:
            audio = self.tts.synthesize(text)
        except Exception as e:  # a speech failure must not reach the control loop
            return Said(index, text, False, None, time.perf_counter() - t0, 0.0, str(e))
        synth_s = time.perf_counter() - t0
        played, path, error = False, None, ""
        try:
            played = self.player(audio)
            if self.out_dir is not None and (self.write_always or not played):
                path = write_wav(self.out_dir / f"say-{index:03d}.wav", audio)
        except Exception as e:
            error = str(e)
        return Said(index, text, played, path, synth_s, audio.duration, error)


class SpeaksMixin:
    """``speak()`` for a TTS backend from its ``synthesize()``: blocking, or through a Speaker."""

    _speaker: Speaker | None = None

    def synthesize(self, text: str) -> Audio:
        raise NotImplementedError

    def speak(self, text: str, *, block: bool = True) -> bool:
        """Say ``text``; False when no loudspeaker is reachable (write a WAV instead)."""
        if block:
            return play(self.synthesize(text))
        if self._speaker is None:
            self._speaker = Speaker(self)
        self._speaker.say(text)
        return has_playback()

    def _close_speaker(self) -> None:
        if self._speaker is not None:
            self._speaker.close()
            self._speaker = None
