"""Speech timings for ``bridge bench``: speech-to-text real-time factor and TTS time per sentence.

The clips are synthesised with espeak-ng, so the figure needs no recordings: each is one of
:data:`COMMANDS` with 0.2 s of silence either side, as the endpointer cuts a live utterance.
"""

from __future__ import annotations

import time

from bridge_hri.speech.audio import resample
from bridge_hri.speech.base import RATE_STT, Audio, SpeechError, SpeechToText, TextToSpeech

#: Utterances of the kind the study's participants said (short commands and complaints).
COMMANDS = (
    "Go slower.",
    "Press a bit harder.",
    "Stop.",
    "Move further up my arm.",
    "That is too much pressure on my wrist.",
    "Can you go a little faster please?",
    "Spend more time near my elbow.",
    "Not there, a bit lower, closer to my hand.",
)
PAD_S = 0.2  # [s] silence around each clip


def speech_clips(tts: TextToSpeech, texts: tuple[str, ...] = COMMANDS) -> list[Audio]:
    """Each text spoken by ``tts`` at 16 kHz with :data:`PAD_S` of silence either side."""
    pad = Audio.silence(PAD_S, RATE_STT)
    return [pad.concat(resample(tts.synthesize(t), RATE_STT), pad) for t in texts]


def measure_stt_rtf(quick: bool = True, stt: SpeechToText | None = None) -> float | None:
    """Seconds of tiny.en transcription per second of audio (lower is faster; < 1 is faster than
    real time), over espeak-ng clips of :data:`COMMANDS` (3 when ``quick``, else all 8, after one
    warm-up). None when faster-whisper, the bundled model or espeak-ng is missing."""
    from bridge_hri.speech import whisper
    from bridge_hri.speech.espeak import EspeakTTS, espeak_path

    if espeak_path() is None or (stt is None and not whisper.available()):
        return None
    try:
        recogniser = stt if stt is not None else whisper.WhisperSTT()
        recogniser.connect()
        clips = speech_clips(EspeakTTS(), COMMANDS[:3] if quick else COMMANDS)
        recogniser.transcribe(clips[0])  # warm-up: first-call allocations
        spent = 0.0
        for clip in clips:
            t0 = time.perf_counter()
            recogniser.transcribe(clip)
            spent += time.perf_counter() - t0
    except SpeechError:
        return None
    return spent / sum(c.duration for c in clips)


def measure_tts_ms(name: str = "espeak", quick: bool = True) -> float | None:
    """Milliseconds of synthesis per sentence of :data:`COMMANDS` for TTS ``name`` (no
    fallback), after one warm-up; None when that backend is not installed."""
    from bridge_hri.speech.factory import make_tts

    texts = COMMANDS[:3] if quick else COMMANDS
    try:
        tts = make_tts(name, fallback=False)
        tts.connect()
        tts.synthesize(texts[0])
        t0 = time.perf_counter()
        for t in texts:
            tts.synthesize(t)
        spent = time.perf_counter() - t0
        tts.close()
    except SpeechError:
        return None
    return 1000.0 * spent / len(texts)
