"""Audio plumbing with the standard library and numpy only: WAV files, resampling, loudness.

Loudness is in dBFS (0 dB = a full-scale square wave; digital silence is -inf, clamped to
:data:`FLOOR_DBFS`). A quiet room through a laptop microphone sits near -60 dBFS, speech at
arm's length peaks around -30 to -15 dBFS; the silence gate in :mod:`bridge_hri.speech.filters`
uses these.
"""

from __future__ import annotations

import io
import wave
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bridge_hri.speech.base import RATE_STT, Audio, SpeechError

FLOOR_DBFS = -120.0  # [dBFS] what digital silence reads as
FRAME_S = 0.03  # [s] analysis frame for loudness (30 ms, as speech endpointers use)


def read_wav(path: str | Path) -> Audio:
    """A PCM WAV file (8/16/24/32-bit integer, any channel count) as mono float32 audio."""
    p = Path(path)
    try:
        data = p.read_bytes()
    except OSError as e:
        raise SpeechError(f"cannot read {p}: {e.strerror or e}", backend="wav") from e
    return wav_from_bytes(data, source=str(p))


def wav_from_bytes(data: bytes, *, source: str = "<bytes>") -> Audio:
    """Decode WAV bytes. Tolerates the unknown-length header that streaming writers
    (``espeak-ng --stdout``) put in: the samples present are what counts."""
    try:
        with wave.open(io.BytesIO(data), "rb") as w:
            width, channels, rate = w.getsampwidth(), w.getnchannels(), w.getframerate()
            frames = w.readframes(min(w.getnframes(), len(data) // max(1, width * channels)))
    except (wave.Error, EOFError) as e:
        raise SpeechError(f"{source} is not a PCM WAV file ({e})", backend="wav") from e
    usable = len(frames) - len(frames) % (width * channels)
    x = _pcm_to_float(frames[:usable], width)
    if channels > 1:
        x = x.reshape(-1, channels).mean(axis=1)
    return Audio(x, rate)


def _pcm_to_float(frames: bytes, width: int) -> np.ndarray:
    """Integer PCM bytes (little-endian) to float32 in [-1, 1)."""
    if width == 1:  # 8-bit WAV is unsigned
        return (np.frombuffer(frames, np.uint8).astype(np.float32) - 128.0) / 128.0
    if width == 2:
        return np.frombuffer(frames, "<i2").astype(np.float32) / 32768.0
    if width == 3:
        b = np.frombuffer(frames, np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        v = np.where(v >= 1 << 23, v - (1 << 24), v)
        return (v / float(1 << 23)).astype(np.float32)
    if width == 4:
        return (np.frombuffer(frames, "<i4").astype(np.float64) / 2**31).astype(np.float32)
    raise SpeechError(f"unsupported sample width {width} bytes", backend="wav")


def wav_bytes(audio: Audio) -> bytes:
    """16-bit mono PCM WAV bytes of ``audio`` (clipped to [-1, 1])."""
    pcm = np.clip(np.round(audio.samples * 32767.0), -32768, 32767).astype("<i2")
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(audio.rate)
        w.writeframes(pcm.tobytes())
    return buf.getvalue()


def write_wav(path: str | Path, audio: Audio) -> Path:
    """Write ``audio`` as a 16-bit mono WAV file (parent folders made); returns the path."""
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(wav_bytes(audio))
    except OSError as e:
        raise SpeechError(f"cannot write {p}: {e.strerror or e}", backend="wav") from e
    return p


def resample(audio: Audio, rate: int = RATE_STT) -> Audio:
    """``audio`` at ``rate`` [Hz], band-limited (FFT: drop or pad bins above the new Nyquist).

    Exact for a band-limited periodic signal; for clips of speech the wrap-around at the ends is a
    few milliseconds of negligible error. Clips of minutes are fine (one FFT).
    """
    if rate <= 0:
        raise SpeechError(f"sample rate must be positive, got {rate}", backend="audio")
    if audio.rate == rate or len(audio) == 0:
        return audio if audio.rate == rate else Audio(audio.samples, rate)
    n_in = len(audio)
    n_out = max(1, round(n_in * rate / audio.rate))
    spec = np.fft.rfft(audio.samples.astype(np.float64))
    keep = n_out // 2 + 1
    if keep <= len(spec):
        spec = spec[:keep]
    else:
        spec = np.concatenate([spec, np.zeros(keep - len(spec), dtype=spec.dtype)])
    y = np.fft.irfft(spec, n=n_out) * (n_out / n_in)
    return Audio(y.astype(np.float32), rate)


def to_dbfs(rms_value: float | np.ndarray) -> np.ndarray:
    """RMS amplitude to dBFS (0 dB is full scale), floored at :data:`FLOOR_DBFS`."""
    r = np.maximum(np.asarray(rms_value, dtype=np.float64), 10 ** (FLOOR_DBFS / 20))
    return np.asarray(20.0 * np.log10(r))


def rms(audio: Audio) -> float:
    """Root-mean-square amplitude of the whole clip (0 for an empty one)."""
    if len(audio) == 0:
        return 0.0
    return float(np.sqrt(np.mean(np.square(audio.samples, dtype=np.float64))))


def frame_dbfs(audio: Audio, frame_s: float = FRAME_S) -> np.ndarray:
    """Loudness [dBFS] of consecutive ``frame_s`` frames, shape (n_frames,); a partial last frame
    counts. Empty clips give an empty array."""
    n = max(1, round(frame_s * audio.rate))
    x = audio.samples.astype(np.float64)
    if len(x) == 0:
        return np.zeros(0)
    full = len(x) - len(x) % n
    power = np.mean(np.square(x[:full]).reshape(-1, n), axis=1)
    if full < len(x):  # the partial last frame, over the samples it has
        power = np.append(power, np.mean(np.square(x[full:])))
    return to_dbfs(np.sqrt(power))


@dataclass(frozen=True)
class Energy:
    """How much sound a clip holds: what the silence gate looks at before any model runs."""

    peak_dbfs: float  # [dBFS] loudest 30 ms frame
    rms_dbfs: float  # [dBFS] whole clip
    active_s: float  # [s] time in frames louder than the threshold used
    duration_s: float  # [s] clip length


def energy(audio: Audio, threshold_dbfs: float = -45.0, frame_s: float = FRAME_S) -> Energy:
    """Loudness summary of ``audio``; ``active_s`` counts frames above ``threshold_dbfs``."""
    f = frame_dbfs(audio, frame_s)
    peak = float(f.max()) if len(f) else FLOOR_DBFS
    return Energy(
        peak_dbfs=peak,
        rms_dbfs=float(to_dbfs(rms(audio))),
        active_s=float(np.count_nonzero(f > threshold_dbfs)) * frame_s,
        duration_s=audio.duration,
    )
