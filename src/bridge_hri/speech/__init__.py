"""Speech in and out (optional extra ``[speech]``): faster-whisper tiny.en, piper, espeak-ng.

Everything heavy is imported lazily by :mod:`bridge_hri.speech.factory`; this package imports only
numpy. Start with ``make_stt("whisper")`` / ``make_tts("piper")``, or the fakes in
:mod:`bridge_hri.speech.fake`.
"""

from bridge_hri.speech.base import (
    RATE_STT,
    Audio,
    SpeechError,
    SpeechToText,
    TextToSpeech,
    Transcript,
)
from bridge_hri.speech.factory import STT_NAMES, TTS_NAMES, make_source, make_stt, make_tts
from bridge_hri.speech.measure import measure_stt_rtf, measure_tts_ms

__all__ = [
    "RATE_STT",
    "STT_NAMES",
    "TTS_NAMES",
    "Audio",
    "SpeechError",
    "SpeechToText",
    "TextToSpeech",
    "Transcript",
    "make_source",
    "make_stt",
    "make_tts",
    "measure_stt_rtf",
    "measure_tts_ms",
]
