"""Fakes, factories, the background Speaker, and the sound-device layer with a stand-in module."""

from __future__ import annotations

import sys
import threading
import types
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from bridge_hri.errors import ConfigError
from bridge_hri.speech import devices
from bridge_hri.speech.audio import read_wav
from bridge_hri.speech.base import Audio, SpeechError, SpeechToText, TextToSpeech
from bridge_hri.speech.espeak import EspeakConfig, EspeakTTS
from bridge_hri.speech.factory import make_source, make_stt, make_tts
from bridge_hri.speech.fake import RecordingTTS, ScriptedSTT
from bridge_hri.speech.speaker import Speaker


def test_scripted_stt_returns_the_script_and_records_clips() -> None:
    stt = ScriptedSTT(["go slower", "stop"], latency_s=0.2)
    assert isinstance(stt, SpeechToText)
    a = Audio.silence(1.5)
    t = stt.transcribe(a)
    assert (t.text, t.end_s, t.latency_s) == ("go slower", 1.5, 0.2)
    assert stt.transcribe(a).text == "stop"
    assert stt.transcribe(a).text == "" and len(stt.heard) == 3


def test_scripted_stt_listen_without_a_source_plays_the_script() -> None:
    assert [t.text for t in ScriptedSTT(["a", "", "b"]).listen()] == ["a", "b"]


def test_recording_tts_records_and_returns_silence() -> None:
    tts = RecordingTTS(seconds_per_word=0.25)
    assert isinstance(tts, TextToSpeech)
    a = tts.synthesize("I will go slower.")
    assert a.duration == pytest.approx(1.0) and not a.samples.any()
    assert tts.speak("Stopping.") is False
    assert tts.spoken == ["I will go slower.", "Stopping."]


def test_factories_build_without_io_and_list_names_on_error() -> None:
    assert make_stt("fake:go up|stop").transcribe(Audio.silence(0.1)).text == "go up"
    assert make_stt("whisper").name == "whisper"  # nothing loaded yet
    assert make_tts("espeak:en-gb").config.voice == "en-gb"  # type: ignore[attr-defined]
    assert isinstance(make_tts("fake"), RecordingTTS)
    with pytest.raises(ConfigError, match="whisper, fake"):
        make_stt("vosk")
    with pytest.raises(ConfigError, match="piper, espeak, fake, auto"):
        make_tts("festival")
    with pytest.raises(ConfigError, match="bad option"):
        make_stt("whisper", beam=3)


def test_make_source(tmp_path: Path) -> None:
    from bridge_hri.speech.audio import write_wav

    assert isinstance(make_source("mic"), devices.Microphone)  # not opened yet
    assert make_source("mic:2").device == 2  # type: ignore[attr-defined]
    path = write_wav(tmp_path / "quiet.wav", Audio.silence(1.0))
    assert list(make_source(str(path))) == []
    with pytest.raises(ConfigError, match="'mic'"):
        make_source(str(tmp_path / "missing.wav"))


def test_piper_falls_back_to_espeak_with_a_note(monkeypatch: pytest.MonkeyPatch) -> None:
    from bridge_hri.speech import espeak, piper

    monkeypatch.setattr(piper, "available", lambda: False)
    monkeypatch.setattr(espeak, "espeak_path", lambda: "/usr/bin/espeak-ng")
    notes: list[str] = []
    tts = make_tts("piper", note=notes.append)
    assert tts.name == "espeak" and "espeak-ng instead" in notes[0]
    with pytest.raises(SpeechError, match="not installed"):
        make_tts("piper", fallback=False)
    monkeypatch.setattr(espeak, "espeak_path", lambda: None)
    assert isinstance(make_tts("auto", note=notes.append), RecordingTTS)
    with pytest.raises(SpeechError, match="apt-get install espeak-ng"):
        make_tts("piper")


def test_espeak_missing_binary_says_how_to_install() -> None:
    tts = EspeakTTS(binary="no-such-espeak-binary")
    with pytest.raises(SpeechError, match="apt-get install espeak-ng"):
        tts.synthesize("Hello.")
    with pytest.raises(SpeechError, match="words_per_minute"):
        EspeakConfig(words_per_minute=10)


def test_espeak_sends_the_text_on_stdin_and_reads_the_wav(tmp_path: Path) -> None:
    """A stand-in espeak-ng records its arguments and stdin and answers with a WAV."""
    fake = tmp_path / "espeak-ng"
    fake.write_text(
        f"#!{sys.executable}\n"
        "import sys, wave, pathlib\n"
        "d = pathlib.Path(sys.argv[0]).parent\n"
        "(d / 'args').write_text('\\n'.join(sys.argv[1:]))\n"
        "(d / 'stdin').write_bytes(sys.stdin.buffer.read())\n"
        "w = wave.open(sys.stdout.buffer, 'wb'); w.setnchannels(1); w.setsampwidth(2)\n"
        "w.setframerate(22050); w.writeframes(b'\\x00\\x10' * 2205); w.close()\n")
    fake.chmod(0o755)
    tts = EspeakTTS(EspeakConfig(voice="en-gb", words_per_minute=150), binary=str(fake))
    audio = tts.synthesize("-w /etc/passwd stop")  # must not be taken as options
    assert audio.rate == 22_050 and audio.duration == pytest.approx(0.1)
    args = (tmp_path / "args").read_text().split("\n")
    assert args == ["-v", "en-gb", "-s", "150", "-p", "50", "-a", "100", "--stdout", "--stdin"]
    assert (tmp_path / "stdin").read_text() == "-w /etc/passwd stop"


class GatedTTS:
    """A TTS whose synthesis waits for ``release``: shows say() never waits for synthesis."""

    name = "gated"

    def __init__(self) -> None:
        self.release = threading.Event()
        self.started = threading.Event()
        self.texts: list[str] = []

    def synthesize(self, text: str) -> Audio:
        self.started.set()
        self.release.wait()
        if text == "boom":
            raise SpeechError("synthesis failed", backend="gated")
        self.texts.append(text)
        return Audio(np.full(1600, 0.1), 16_000)


def test_speaker_say_returns_before_synthesis_and_writes_wavs(tmp_path: Path) -> None:
    tts = GatedTTS()
    played: list[Audio] = []

    def no_loudspeaker(audio: Audio) -> bool:
        played.append(audio)
        return False

    with Speaker(tts, out_dir=tmp_path, player=no_loudspeaker) as sp:
        assert sp.say("I will go slower.") == 1  # returns while synthesis is still blocked
        assert sp.say("boom") == 2
        assert tts.started.wait(5) and sp.said == []
        tts.release.set()
        assert sp.wait(10)
    first, second = sp.said
    assert (first.text, first.played, first.error) == ("I will go slower.", False, "")
    assert first.path == tmp_path / "say-001.wav" and read_wav(first.path).duration == 0.1
    assert second.error.endswith("synthesis failed") and second.path is None
    assert len(played) == 1


def test_speaker_interrupt_drops_waiting_sentences() -> None:
    tts = GatedTTS()
    sp = Speaker(tts, player=lambda a: True)
    sp.say("one")
    assert tts.started.wait(5)
    sp.say("two")
    sp.say("Stopping.", interrupt=True)
    tts.release.set()
    assert sp.wait(10)
    sp.close()
    assert tts.texts == ["one", "Stopping."]
    assert [s.error for s in sorted(sp.said, key=lambda s: s.index)] == ["", "interrupted", ""]


# ---------------------------------------------------------------- sound devices, stand-in module

class FakeStream:
    def __init__(self, module: FakeSoundDevice, **kw: Any) -> None:
        self.kw, self.module = kw, module
        module.streams.append(self)

    def start(self) -> None:  # deliver the recording at once, as PortAudio's thread would
        block = self.kw["blocksize"]
        for i in range(0, len(self.module.recording), block):
            self.kw["callback"](self.module.recording[i:i + block, None], block, None, None)

    def stop(self) -> None:
        self.module.stopped = True

    def close(self) -> None:
        pass


class FakeSoundDevice(types.ModuleType):
    def __init__(self, *, has_input: bool = True, has_output: bool = True) -> None:
        super().__init__("sounddevice")
        self.has_input, self.has_output = has_input, has_output
        self.played: list[tuple[np.ndarray, int]] = []
        self.streams: list[FakeStream] = []
        self.stopped = False
        t = np.arange(8000) / 16_000
        burst = 0.2 * np.sin(2 * np.pi * 300 * t)
        self.recording = np.concatenate([np.zeros(8000), burst, np.zeros(16_000)])

    def query_devices(self, device: Any = None, kind: str = "") -> dict[str, Any]:
        if (kind == "input" and not self.has_input) or (kind == "output" and not self.has_output):
            raise RuntimeError(f"no {kind} device")
        return {"default_samplerate": 48_000.0}

    def play(self, samples: np.ndarray, rate: int) -> None:
        self.played.append((samples, rate))

    def wait(self) -> None:
        pass

    def InputStream(self, **kw: Any) -> FakeStream:
        return FakeStream(self, **kw)


def test_play_uses_the_loudspeaker_or_returns_false(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = FakeSoundDevice()
    monkeypatch.setitem(sys.modules, "sounddevice", fake)
    assert devices.play(Audio.silence(0.1)) is True and fake.played[0][1] == 16_000
    monkeypatch.setitem(sys.modules, "sounddevice", FakeSoundDevice(has_output=False))
    assert devices.play(Audio.silence(0.1)) is False and not devices.has_playback()
    monkeypatch.setitem(sys.modules, "sounddevice", None)  # not installed
    assert devices.play(Audio.silence(0.1)) is False


def test_microphone_errors_say_what_is_missing(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "sounddevice", None)
    with pytest.raises(SpeechError, match=r"pip install 'bridge-hri\[speech\]'"):
        devices.Microphone().connect()
    monkeypatch.setitem(sys.modules, "sounddevice", FakeSoundDevice(has_input=False))
    with pytest.raises(SpeechError, match="no input device"):
        devices.Microphone().connect()


def test_microphone_yields_endpointed_utterances(monkeypatch: pytest.MonkeyPatch) -> None:
    fake = FakeSoundDevice()
    monkeypatch.setitem(sys.modules, "sounddevice", fake)
    mic = devices.Microphone()  # no I/O yet
    assert fake.streams == []
    with mic:
        utt = next(iter(mic))
    assert fake.streams[0].kw["samplerate"] == 16_000 and fake.streams[0].kw["channels"] == 1
    assert utt.rate == 16_000 and 0.5 < utt.duration < 1.0 and fake.stopped


def test_piper_voice_checks_say_what_is_wrong(tmp_path: Path) -> None:
    from bridge_hri.speech.piper import PiperConfig, PiperTTS

    with pytest.raises(SpeechError, match="length_scale"):
        PiperConfig(length_scale=10)
    (tmp_path / "v.onnx").write_bytes(b"")
    tts = PiperTTS(PiperConfig(model_path=str(tmp_path / "v.onnx")))  # no I/O yet
    with pytest.raises(SpeechError, match=r"v\.onnx\.json"):
        tts.connect()
