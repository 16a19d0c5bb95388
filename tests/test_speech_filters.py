"""The hallucination filter: silence never reaches the model, credits lines and fillers on weak
audio are dropped, real short commands are kept. A stand-in model shows what WhisperSTT sends."""

from __future__ import annotations

from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

from bridge_hri.speech.base import Audio, SpeechError
from bridge_hri.speech.filters import (
    FilterConfig,
    Segment,
    collapse_repeats,
    filter_segments,
    gate,
    judge,
    normalize,
)
from bridge_hri.speech.whisper import WhisperConfig, WhisperSTT

RATE = 16_000


def voiced(seconds: float = 1.0, amp: float = 0.2, lead_s: float = 0.0) -> Audio:
    """A vowel-like harmonic tone at ``amp`` after ``lead_s`` of silence (stands in for speech)."""
    t = np.arange(round(seconds * RATE)) / RATE
    x = sum(amp / k * np.sin(2 * np.pi * 140 * k * t) for k in range(1, 6))
    return Audio.silence(lead_s).concat(Audio(np.asarray(x), RATE))


def hiss(seconds: float = 2.0, amp: float = 0.003, seed: int = 0) -> Audio:
    """Near-silence: a quiet room (``amp`` 0.003 is about -50 dBFS)."""
    return Audio(np.random.default_rng(seed).normal(0, amp, round(seconds * RATE)), RATE)


def seg(text: str, start: float = 0.0, end: float = 1.0, nsp: float = 0.1, lp: float = -0.3,
        cr: float = 1.2) -> Segment:
    return Segment(text, start, end, nsp, lp, cr)


# ---------------------------------------------------------------- text helpers

def test_normalize() -> None:
    assert normalize(" [Music] Go SLOWER! ") == "go slower"
    assert normalize("♪ ♪ ♪") == ""
    assert normalize("Don't stop.") == "don't stop"
    assert normalize("Subtitles by amara.org") == "subtitles by amara.org"


def test_collapse_repeats() -> None:
    assert collapse_repeats("Stop. Stop. Stop.") == ("stop", 1)
    loop = "I'm going to go. I'm going to go. I'm going to go. I'm going to go."
    assert collapse_repeats(loop) == ("i'm going to go", 4)
    assert collapse_repeats("go up, up to my elbow") == ("go up up to my elbow", 0)


# ---------------------------------------------------------------- energy gate

@pytest.mark.parametrize("audio", [Audio.silence(2.0), hiss(), Audio.silence(0.0)])
def test_gate_rejects_silence_and_near_silence(audio: Audio) -> None:
    assert gate(audio).startswith("silence")


def test_gate_passes_speech_even_short() -> None:
    assert gate(voiced(0.3, lead_s=1.0)) == ""
    assert gate(voiced(0.015, lead_s=1.0)).startswith("silence")  # a click is not speech


def test_filter_config_is_checked() -> None:
    with pytest.raises(SpeechError):
        FilterConfig(silence_dbfs=-20, weak_dbfs=-30)
    with pytest.raises(SpeechError):
        FilterConfig(no_speech_prob=1.5)


# ---------------------------------------------------------------- per-segment judgement

@pytest.mark.parametrize("text", [
    "Thanks for watching!", "Thank you for watching.", "Subtitles by the Amara.org community",
    "Please subscribe to my channel.", "♪♪", "[Music]", "(silence)",
])
def test_credits_and_tags_are_dropped_even_on_loud_audio(text: str) -> None:
    assert judge(seg(text, nsp=0.0, lp=-0.1), voiced()) != ""


@pytest.mark.parametrize("text", ["Thank you.", "you", "Bye.", "Thanks.", "Okay."])
def test_fillers_on_low_energy_audio_are_dropped(text: str) -> None:
    quiet = Audio(voiced(1.0, amp=0.01).samples + hiss(1.0).samples, RATE)  # about -40 dBFS
    assert gate(quiet) == ""  # loud enough to reach the model ...
    assert judge(seg(text, nsp=0.2), quiet) != ""  # ... but too weak to trust a filler


def test_filler_with_strong_evidence_is_kept_but_noise_words_are_not() -> None:
    assert judge(seg("Thank you.", nsp=0.05, lp=-0.1), voiced()) == ""
    assert judge(seg("Thank you.", nsp=0.7, lp=-0.2), voiced()) != ""
    assert judge(seg("you", nsp=0.05, lp=-0.1), voiced()) != ""


@pytest.mark.parametrize("text", ["Stop.", "Faster.", "Slower.", "Harder.", "Go up.", "No.",
                                  "Press a bit harder.", "Move further up my arm."])
def test_real_short_commands_with_speech_energy_are_kept(text: str) -> None:
    assert judge(seg(text, nsp=0.35, lp=-0.9), voiced(0.6)) == ""


def test_stop_survives_low_confidence_but_not_a_silent_stretch() -> None:
    audio = voiced(0.5, lead_s=1.5)  # silence, then speech from 1.5 s
    assert judge(seg("Stop.", 1.5, 2.0, nsp=0.9, lp=-1.5), audio) == ""
    assert judge(seg("Stop.", 0.0, 1.0, nsp=0.1, lp=-0.2), audio).startswith("silent stretch")


def test_whisper_no_speech_rule_and_loops() -> None:
    audio = voiced()
    assert judge(seg("Go over there.", nsp=0.8, lp=-1.2), audio).startswith("no speech")
    assert judge(seg("Go over there.", nsp=0.8, lp=-0.4), audio) == ""  # both must hold
    loop = "I'm going to go. I'm going to go. I'm going to go."
    assert judge(seg(loop, cr=1.9), audio).startswith("repetition")
    assert judge(seg("Go slower.", cr=2.6), audio).startswith("repetition")


def test_a_hallucinated_tail_after_a_real_command_is_cut() -> None:
    audio = voiced(0.8).concat(hiss(2.0))
    verdict = filter_segments([seg("Go slower.", 0.0, 0.8), seg("Thank you.", 0.8, 2.8)], audio)
    assert verdict.text == "Go slower."
    assert [s.text for s, _ in verdict.dropped] == ["Thank you."]
    assert verdict.reason == ""


def test_repeated_commands_are_collapsed_not_dropped() -> None:
    verdict = filter_segments([seg("Stop, stop, stop!", 0.0, 1.0)], voiced())
    assert verdict.text == "Stop"


# ---------------------------------------------------------------- WhisperSTT with a stand-in model

class StandInModel:
    """Records each ``transcribe`` call; returns scripted segments shaped as faster-whisper's."""

    def __init__(self, *segments: Segment) -> None:
        self.segments = segments
        self.calls: list[tuple[np.ndarray, dict[str, Any]]] = []

    def transcribe(self, samples: np.ndarray, **kw: Any) -> tuple[Any, Any]:
        self.calls.append((samples, kw))
        found = (SimpleNamespace(text=s.text, start=s.start_s, end=s.end_s,
                                 no_speech_prob=s.no_speech_prob, avg_logprob=s.avg_logprob,
                                 compression_ratio=s.compression_ratio) for s in self.segments)
        return found, SimpleNamespace(duration=len(samples) / RATE)


@pytest.mark.parametrize("audio", [Audio.silence(3.0), hiss(3.0), Audio.silence(1.0, 44_100)])
def test_silence_is_dropped_without_calling_the_model(audio: Audio) -> None:
    model = StandInModel(seg("Thanks for watching!"))
    stt = WhisperSTT(model=model)
    t = stt.transcribe(audio)
    assert t.text == "" and not t.heard and t.dropped.startswith("silence")
    assert model.calls == [] and stt.model_calls == 0


def test_known_hallucination_on_low_energy_audio_is_dropped() -> None:
    quiet = Audio(voiced(2.0, amp=0.01).samples + hiss(2.0).samples, RATE)
    model = StandInModel(seg(" Thank you.", 0.0, 2.0, nsp=0.3, lp=-0.5))
    t = WhisperSTT(model=model).transcribe(quiet)
    assert len(model.calls) == 1
    assert t.text == "" and t.raw == "Thank you." and "filler" in t.dropped


def test_real_speech_is_kept_and_the_call_is_what_was_configured() -> None:
    audio = Audio(np.repeat(voiced(1.0).samples, 2), 2 * RATE)  # 32 kHz in: resampled to 16 kHz
    model = StandInModel(seg(" Stop.", 0.1, 0.7, nsp=0.3, lp=-0.7))
    stt = WhisperSTT(WhisperConfig(beam_size=1, initial_prompt=None), model=model)
    t = stt.transcribe(audio)
    assert (t.text, t.start_s, t.end_s, t.segments) == ("Stop.", 0.1, 0.7, ("Stop.",))
    assert t.no_speech_prob == pytest.approx(0.3) and t.avg_logprob == pytest.approx(-0.7)
    samples, kw = model.calls[0]
    assert samples.dtype == np.float32 and len(samples) == RATE
    assert kw["language"] == "en" and kw["beam_size"] == 1 and kw["vad_filter"] is True
    assert kw["condition_on_previous_text"] is False and kw["initial_prompt"] is None


def test_listen_yields_only_utterances_with_words() -> None:
    model = StandInModel(seg(" Faster.", 0.0, 1.0))
    stt = WhisperSTT(model=model)
    got = list(stt.listen([Audio.silence(1.0), voiced(), hiss()]))
    assert [t.text for t in got] == ["Faster."] and len(model.calls) == 1


def test_whisper_config_is_checked() -> None:
    with pytest.raises(SpeechError, match="beam_size"):
        WhisperConfig(beam_size=0)
    with pytest.raises(SpeechError, match="device"):
        WhisperSTT(device="tpu")


def test_a_model_folder_without_model_bin_is_refused(tmp_path: Any) -> None:
    stt = WhisperSTT(model_path=str(tmp_path))
    with pytest.raises(SpeechError, match=r"model\.bin"):
        stt.connect()
