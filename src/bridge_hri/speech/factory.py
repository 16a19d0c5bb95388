"""``make_stt`` / ``make_tts``: a backend from a name, heavy imports only inside the chosen branch.

Names (an optional ``:ARG`` after the name):

- speech-to-text: ``whisper`` (bundled tiny.en), ``whisper:MODEL_DIR``, ``fake`` (scripted, empty),
  ``fake:one|two|three`` (those texts in order).
- audio sources (:func:`make_source`): ``mic`` / ``mic:DEVICE`` (live microphone), or a WAV path.
- text-to-speech: ``piper`` (bundled joe voice; falls back to espeak when piper or the voice is not
  installed), ``piper:VOICE.onnx``, ``espeak``, ``espeak:VOICE``, ``fake``, and ``auto``
  (piper, else espeak, else fake).

Nothing is loaded here: the caller's ``connect()`` does that.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable
from pathlib import Path

from bridge_hri.errors import ConfigError
from bridge_hri.speech.base import Audio, SpeechError, SpeechToText, TextToSpeech

STT_NAMES = ("whisper", "fake")
TTS_NAMES = ("piper", "espeak", "fake", "auto")

_log = logging.getLogger(__name__)


def _split(name: str) -> tuple[str, str]:
    head, _, arg = name.strip().partition(":")
    return head.lower(), arg


def make_stt(name: str = "whisper", **options: object) -> SpeechToText:
    """A speech-to-text backend by name; ``options`` go to its config (e.g. ``beam_size=2``)."""
    kind, arg = _split(name)
    if kind == "whisper":
        from bridge_hri.speech.whisper import WhisperConfig, WhisperSTT

        if arg:
            options = {**options, "model_path": arg}
        try:
            return WhisperSTT(WhisperConfig(**options))  # type: ignore[arg-type]
        except TypeError as e:
            raise ConfigError(f"bad option for whisper: {e}") from e
    if kind == "fake":
        from bridge_hri.speech.fake import ScriptedSTT

        return ScriptedSTT([t.strip() for t in arg.split("|")] if arg else ())
    raise ConfigError(f"unknown speech-to-text {name!r}; valid: {', '.join(STT_NAMES)} "
                      "(whisper:MODEL_DIR, fake:TEXT|TEXT)")


def make_tts(name: str = "piper", *, fallback: bool = True,
             note: Callable[[str], None] | None = None) -> TextToSpeech:
    """A text-to-speech backend by name. With ``fallback``, a missing piper becomes espeak-ng and
    ``note`` (default: the log) is told why."""
    tell = note or _log.info
    kind, arg = _split(name)
    if kind in ("piper", "auto"):
        from bridge_hri.speech import piper

        if piper.available() or (arg and kind == "piper"):
            return piper.PiperTTS(piper.PiperConfig(model_path=arg or None))
        if not fallback and kind == "piper":
            raise SpeechError(f"not installed: {piper.INSTALL_HINT}", backend="piper")
        from bridge_hri.speech.espeak import EspeakTTS, espeak_path

        if espeak_path() is not None:
            tell(f"piper or its voice is not installed ({piper.INSTALL_HINT}); "
                 "speaking with espeak-ng instead")
            return EspeakTTS()
        if kind == "auto":
            from bridge_hri.speech.fake import RecordingTTS

            tell("neither piper nor espeak-ng is installed; sentences are recorded, not spoken")
            return RecordingTTS()
        raise SpeechError(f"not installed ({piper.INSTALL_HINT}), and no espeak-ng to fall back "
                          "on (apt-get install espeak-ng)", backend="piper")
    if kind == "espeak":
        from bridge_hri.speech.espeak import EspeakConfig, EspeakTTS

        return EspeakTTS(EspeakConfig(voice=arg) if arg else None)
    if kind == "fake":
        from bridge_hri.speech.fake import RecordingTTS

        return RecordingTTS()
    raise ConfigError(f"unknown text-to-speech {name!r}; valid: {', '.join(TTS_NAMES)} "
                      "(piper:VOICE.onnx, espeak:VOICE)")


def make_source(spec: str) -> Iterable[Audio]:
    """Utterances to transcribe, from ``--listen SPEC``: ``mic`` (default input), ``mic:DEVICE``
    (a sounddevice index or name), or a WAV file cut at its pauses. A missing file is a
    ConfigError; the microphone's errors come when iteration opens it."""
    kind, arg = _split(spec)
    if kind == "mic":
        from bridge_hri.speech.devices import Microphone

        device: int | str | None = int(arg) if arg.isdigit() else (arg or None)
        return Microphone(device=device)
    if not Path(spec).is_file():
        raise ConfigError(f"--listen takes 'mic', 'mic:DEVICE' or a WAV file; {spec!r} is neither")
    from bridge_hri.speech.endpoint import file_source

    return file_source(spec)
