"""Text-to-speech with the ``espeak-ng`` program: robotic, but about 20 ms a sentence and no model.

It is the fallback voice when piper is not installed, and the voice that synthesises test and
benchmark clips for speech-to-text. The text goes in on stdin (never as an argument, so a
sentence that starts with "-" is not an option) and the WAV comes back on stdout.
"""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass

from bridge_hri.speech.audio import wav_from_bytes
from bridge_hri.speech.base import Audio, SpeechError
from bridge_hri.speech.speaker import SpeaksMixin

BINARY = "espeak-ng"
INSTALL_HINT = "apt-get install espeak-ng"


def espeak_path() -> str | None:
    """Where the espeak-ng program is, or None."""
    return shutil.which(BINARY)


@dataclass(frozen=True)
class EspeakConfig:
    """How espeak-ng speaks."""

    voice: str = "en-us"  # an espeak-ng voice name (``espeak-ng --voices=en``)
    words_per_minute: int = 160  # espeak's -s; 175 is its default, a little slower is clearer
    pitch: int = 50  # 0-99
    amplitude: int = 100  # 0-200
    timeout_s: float = 10.0  # [s] per sentence

    def __post_init__(self) -> None:
        if not 80 <= self.words_per_minute <= 450:
            raise SpeechError(f"words_per_minute must be in [80, 450], got "
                              f"{self.words_per_minute}", backend=BINARY)
        if not 0 <= self.pitch <= 99 or not 0 <= self.amplitude <= 200:
            raise SpeechError(f"pitch must be in [0, 99] and amplitude in [0, 200], got "
                              f"{self.pitch}, {self.amplitude}", backend=BINARY)


class EspeakTTS(SpeaksMixin):
    """:class:`~bridge_hri.speech.base.TextToSpeech` through the espeak-ng binary."""

    name = "espeak"

    def __init__(self, config: EspeakConfig | None = None, *, binary: str | None = None) -> None:
        self.config = config or EspeakConfig()
        self._binary_arg = binary
        self.binary: str | None = None

    def connect(self) -> None:
        """Find the binary; a SpeechError says how to install it."""
        if self.binary is not None:
            return
        found = shutil.which(self._binary_arg) if self._binary_arg else espeak_path()
        if found is None:
            raise SpeechError(f"{self._binary_arg or BINARY} not found on PATH: {INSTALL_HINT}",
                              backend=BINARY)
        self.binary = found

    def close(self) -> None:
        """Stop a background speaker, if one was started."""
        self._close_speaker()

    def command(self) -> list[str]:
        """The argument list (text goes on stdin)."""
        self.connect()
        c = self.config
        assert self.binary is not None
        return [self.binary, "-v", c.voice, "-s", str(c.words_per_minute), "-p", str(c.pitch),
                "-a", str(c.amplitude), "--stdout", "--stdin"]

    def synthesize(self, text: str) -> Audio:
        """``text`` as audio at espeak's rate (22 050 Hz)."""
        if not text.strip():
            return Audio.silence(0.0, 22_050)
        try:
            done = subprocess.run(self.command(), input=text.encode("utf-8"), capture_output=True,
                                  timeout=self.config.timeout_s, check=False)
        except (OSError, subprocess.TimeoutExpired) as e:
            raise SpeechError(f"could not run: {e}", backend=BINARY) from e
        if done.returncode != 0 or not done.stdout:
            err = done.stderr.decode("utf-8", "replace").strip() or f"exit {done.returncode}"
            raise SpeechError(f"failed on {text!r}: {err}", backend=BINARY)
        return wav_from_bytes(done.stdout, source=BINARY)
