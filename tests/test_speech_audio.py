"""Audio plumbing: the Audio type, WAV files, resampling, loudness and the energy endpointer."""

from __future__ import annotations

import io
import struct
import wave
from pathlib import Path

import numpy as np
import pytest

from bridge_hri.errors import BackendError
from bridge_hri.speech.audio import (
    FLOOR_DBFS,
    energy,
    frame_dbfs,
    read_wav,
    resample,
    rms,
    wav_bytes,
    wav_from_bytes,
    write_wav,
)
from bridge_hri.speech.base import Audio, SpeechError
from bridge_hri.speech.endpoint import EndpointConfig, Endpointer, file_source, split_utterances


def tone(seconds: float, freq: float = 440.0, amp: float = 0.3, rate: int = 16_000) -> Audio:
    t = np.arange(round(seconds * rate)) / rate
    return Audio(amp * np.sin(2 * np.pi * freq * t), rate)


def test_audio_coerces_to_float32_mono_and_freezes() -> None:
    a = Audio(np.ones((10, 2), dtype=np.float64) * [0.2, 0.4], 8000)
    assert a.samples.dtype == np.float32 and a.samples.shape == (10,)
    assert np.allclose(a.samples, 0.3)
    assert a.duration == pytest.approx(10 / 8000)
    with pytest.raises(ValueError):
        a.samples[0] = 1.0


@pytest.mark.parametrize("bad", [np.zeros((2, 2, 2)), np.array([0.0, np.nan])])
def test_audio_rejects_bad_samples(bad: np.ndarray) -> None:
    with pytest.raises(SpeechError):
        Audio(bad, 16_000)


def test_audio_rejects_bad_rate_and_is_a_backend_error() -> None:
    with pytest.raises(BackendError, match="rate"):
        Audio(np.zeros(3), 0)


def test_slice_and_concat() -> None:
    a = tone(1.0)
    assert len(a.slice(0.25, 0.5)) == 4000
    assert len(a.slice(0.9, 5.0)) == 1600
    assert len(a.concat(Audio.silence(0.5))) == 24_000
    with pytest.raises(SpeechError, match="resample"):
        a.concat(Audio.silence(0.1, 8000))


def test_wav_round_trip(tmp_path: Path) -> None:
    a = tone(0.5, amp=0.5, rate=22_050)
    path = write_wav(tmp_path / "sub" / "a.wav", a)
    b = read_wav(path)
    assert b.rate == 22_050 and len(b) == len(a)
    assert np.max(np.abs(b.samples - a.samples)) < 1e-4  # 16-bit quantisation


def _raw_wav(frames: bytes, *, width: int, channels: int, rate: int) -> bytes:
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(width)
        w.setframerate(rate)
        w.writeframes(frames)
    return buf.getvalue()


def test_reads_8_and_24_bit_and_stereo() -> None:
    a8 = wav_from_bytes(_raw_wav(bytes([128, 255, 0]), width=1, channels=1, rate=8000))
    assert np.allclose(a8.samples, [0.0, 127 / 128, -1.0])
    v = [1 << 22, -(1 << 22)]  # +0.5 and -0.5 at 24 bits
    b24 = b"".join(struct.pack("<i", x)[:3] for x in v)
    assert np.allclose(wav_from_bytes(_raw_wav(b24, width=3, channels=1, rate=8000)).samples,
                       [0.5, -0.5])
    st = struct.pack("<4h", 16384, 0, -16384, -16384)  # two stereo frames
    assert np.allclose(wav_from_bytes(_raw_wav(st, width=2, channels=2, rate=8000)).samples,
                       [0.25, -0.5])


def test_tolerates_a_streaming_header_with_unknown_length() -> None:
    """espeak-ng --stdout writes 0x7fffffff-ish lengths: the samples present count."""
    data = bytearray(wav_bytes(tone(0.1)))
    data[4:8] = struct.pack("<I", 0x7FFFFFFF)
    data[40:44] = struct.pack("<I", 0x7FFFFFFF - 36)
    assert len(wav_from_bytes(bytes(data))) == 1600


def test_bad_wav_is_a_speech_error(tmp_path: Path) -> None:
    (tmp_path / "x.wav").write_bytes(b"not a wav")
    with pytest.raises(SpeechError, match="not a PCM WAV"):
        read_wav(tmp_path / "x.wav")
    with pytest.raises(SpeechError, match="cannot read"):
        read_wav(tmp_path / "missing.wav")


def test_resample_keeps_frequency_and_length() -> None:
    a = tone(1.0, freq=440.0, rate=22_050)
    b = resample(a, 16_000)
    assert b.rate == 16_000 and len(b) == 16_000
    spectrum = np.abs(np.fft.rfft(b.samples))
    assert np.argmax(spectrum) == pytest.approx(440, abs=1)  # 1 Hz bins over 1 s
    assert rms(b) == pytest.approx(rms(a), rel=0.01)
    assert resample(b, 16_000) is b


def test_resample_removes_content_above_the_new_nyquist() -> None:
    a = tone(1.0, freq=10_000.0, rate=44_100)
    assert rms(resample(a, 16_000)) < 1e-3


def test_loudness() -> None:
    assert frame_dbfs(Audio.silence(0.3)).max() == FLOOR_DBFS
    full = Audio(np.ones(16_000), 16_000)
    assert np.allclose(frame_dbfs(full), 0.0)
    e = energy(Audio.silence(0.5).concat(tone(0.3, amp=0.1)), threshold_dbfs=-45)
    assert e.peak_dbfs == pytest.approx(20 * np.log10(0.1 / np.sqrt(2)), abs=0.1)
    assert e.active_s == pytest.approx(0.3, abs=0.031)
    assert e.duration_s == pytest.approx(0.8)


def speech_like(bursts: list[tuple[float, float]], rate: int = 16_000) -> Audio:
    """Silence with tone bursts at (start_s, length_s), over a faint noise floor."""
    total = max(s + n for s, n in bursts) + 1.0
    x = np.random.default_rng(0).normal(0, 1e-4, round(total * rate))
    for start, length in bursts:
        a = round(start * rate)
        x[a:a + round(length * rate)] += tone(length, amp=0.2, rate=rate).samples
    return Audio(x, rate)


def test_endpointer_cuts_one_utterance_per_burst() -> None:
    audio = speech_like([(0.5, 0.6), (2.5, 0.4)])
    utts = split_utterances(audio)
    assert len(utts) == 2
    pre, post = EndpointConfig().pre_roll_s, EndpointConfig().post_roll_s
    assert utts[0].duration == pytest.approx(0.6 + pre + post, abs=0.07)
    assert all(energy(u).peak_dbfs > -20 for u in utts)


def test_endpointer_joins_short_pauses_and_ignores_clicks() -> None:
    audio = speech_like([(0.5, 0.3), (1.0, 0.3), (2.5, 0.03)])  # 0.2 s gap; a 30 ms click
    utts = split_utterances(audio)
    assert len(utts) == 1
    assert utts[0].duration == pytest.approx(0.8 + 0.4, abs=0.07)


def test_endpointer_streams_blocks_of_any_size_and_flushes() -> None:
    audio = speech_like([(0.3, 0.5)])
    ep = Endpointer(audio.rate)
    got: list[Audio] = []
    for i in range(0, round(0.6 * audio.rate), 700):  # stream stops mid-utterance
        got += ep.feed(audio.samples[i:i + 700])
    assert got == [] and ep.in_speech
    last = ep.flush()
    assert last is not None and last.duration > 0.4
    assert ep.flush() is None


def test_endpointer_cuts_at_max_length() -> None:
    audio = speech_like([(0.2 + 0.3 * i, 0.2) for i in range(10)])  # 3 s of "syllables"
    utts = split_utterances(audio, EndpointConfig(max_s=1.0))
    assert len(utts) >= 3 and max(u.duration for u in utts) <= 1.0 + 1e-6


def test_endpointer_threshold_follows_the_noise_floor() -> None:
    rng = np.random.default_rng(1)
    noisy = rng.normal(0, 0.01, 5 * 16_000)  # about -40 dBFS of steady noise (a fan)
    ep = Endpointer(16_000)
    ep.feed(noisy[:16_000])  # the first second teaches it the room
    assert ep.threshold_dbfs > -40 + 5
    assert ep.feed(noisy[16_000:]) == [] and not ep.in_speech
    loud = tone(0.5, amp=0.3).samples + noisy[:8000]  # speech over the fan still opens one
    assert ep.feed(loud) == [] and ep.in_speech


def test_endpoint_config_is_checked() -> None:
    with pytest.raises(SpeechError, match="end_silence_s"):
        EndpointConfig(end_silence_s=0)


def test_file_source_resamples_and_splits(tmp_path: Path) -> None:
    a = speech_like([(0.4, 0.5), (2.0, 0.5)], rate=22_050)
    path = write_wav(tmp_path / "two.wav", a)
    utts = list(file_source(str(path)))
    assert [u.rate for u in utts] == [16_000, 16_000]
