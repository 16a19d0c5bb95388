"""Sound hardware through ``sounddevice`` (PortAudio), imported lazily: microphone and playback.

Both are optional: with no ``sounddevice``, no PortAudio library or no device, the microphone
raises a :class:`SpeechError` that says what to install, and :func:`play` returns False so that
callers write WAV files instead. Nothing here runs at import or in a constructor.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Iterator
from types import ModuleType, TracebackType
from typing import Any

import numpy as np

from bridge_hri.speech.audio import resample
from bridge_hri.speech.base import RATE_STT, Audio, SpeechError
from bridge_hri.speech.endpoint import EndpointConfig, stream_utterances

INSTALL_HINT = ("pip install 'bridge-hri[speech]' (sounddevice) and the PortAudio library "
                "(apt-get install libportaudio2)")


def _sounddevice() -> ModuleType:
    """The ``sounddevice`` module, or a SpeechError saying what is missing."""
    try:
        import sounddevice
    except ImportError as e:
        raise SpeechError(f"not installed: {INSTALL_HINT}", backend="sounddevice") from e
    except OSError as e:  # the module is there but libportaudio is not
        raise SpeechError(f"{e}; {INSTALL_HINT}", backend="sounddevice") from e
    return sounddevice  # type: ignore[no-any-return]


def play(audio: Audio, *, block: bool = True) -> bool:
    """Play ``audio`` on the default output; False (and no sound) when there is no way to."""
    try:
        sd = _sounddevice()
        sd.query_devices(kind="output")
        sd.play(audio.samples, audio.rate)
        if block:
            sd.wait()
    except (SpeechError, Exception):  # PortAudioError, no device, busy device: callers write WAVs
        return False
    return True


def has_playback() -> bool:
    """True when :func:`play` can reach a loudspeaker."""
    try:
        _sounddevice().query_devices(kind="output")
    except (SpeechError, Exception):
        return False
    return True


class Microphone:
    """A live microphone as an iterable of utterances (:class:`Audio` at ``rate``), cut by energy.

    ``with Microphone() as mic: for utt in mic: stt.transcribe(utt)``. Blocks arrive from the
    PortAudio thread through a queue, so the audio callback never waits on Python work.
    """

    def __init__(self, rate: int = RATE_STT, *, device: int | str | None = None,
                 config: EndpointConfig | None = None, block_s: float = 0.03) -> None:
        if rate <= 0 or block_s <= 0:
            raise SpeechError(f"rate and block_s must be positive (got {rate}, {block_s})",
                              backend="microphone")
        self.rate = int(rate)
        self.device = device
        self.config = config or EndpointConfig()
        self.block_s = block_s
        self._queue: queue.Queue[np.ndarray] = queue.Queue()
        self._stream: Any = None
        self._device_rate = self.rate
        self._closed = threading.Event()

    def connect(self) -> None:
        """Open the input stream (at ``rate`` if the device allows it, else at its own rate)."""
        if self._stream is not None:
            return
        sd = _sounddevice()
        try:
            info = sd.query_devices(self.device, kind="input")
        except Exception as e:
            raise SpeechError(f"no input device ({e}); plug in a microphone or use a WAV file",
                              backend="microphone") from e
        self._closed.clear()
        err: Exception | None = None
        for rate in (self.rate, int(info["default_samplerate"])):
            try:
                self._stream = sd.InputStream(
                    samplerate=rate, channels=1, dtype="float32", device=self.device,
                    blocksize=max(1, round(self.block_s * rate)), callback=self._callback)
                self._device_rate = rate
                break
            except Exception as e:
                err = e
        else:
            raise SpeechError(f"cannot open the microphone: {err}", backend="microphone")
        self._stream.start()

    def _callback(self, indata: np.ndarray, frames: int, time: Any, status: Any) -> None:
        self._queue.put(indata[:, 0].copy())

    def blocks(self) -> Iterator[np.ndarray]:
        """Raw sample blocks at the device rate until :meth:`close`."""
        while not self._closed.is_set():
            try:
                yield self._queue.get(timeout=0.1)
            except queue.Empty:
                continue

    def __iter__(self) -> Iterator[Audio]:
        self.connect()
        for utt in stream_utterances(self.blocks(), self._device_rate, self.config):
            yield resample(utt, self.rate)

    def close(self) -> None:
        """Stop recording; a loop over the microphone then ends."""
        self._closed.set()
        if self._stream is not None:
            try:
                self._stream.stop()
                self._stream.close()
            finally:
                self._stream = None

    def __enter__(self) -> Microphone:
        self.connect()
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()
