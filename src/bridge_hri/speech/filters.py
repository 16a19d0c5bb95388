"""Drop what Whisper "hears" in silence: the quiet room that becomes "Thanks for watching."

Whisper was trained on subtitled video, so on silence, breath or hum it tends to emit the credits
("Thanks for watching", "Subtitles by ...", "you", "Thank you.", music notes) or to loop one phrase.
A robot that acts on speech must not act on those. Three checks, cheapest first:

1. **Signal energy** (:func:`gate`): a near-silent clip never reaches the model (microseconds).
2. **Model confidence per segment** (:func:`judge`): Whisper's own no-speech rule
   (``no_speech_prob`` high *and* ``avg_logprob`` low), a compression ratio that means a loop,
   and the loudness of the segment's own stretch of audio.
3. **Known phrases**: credits lines are always dropped; polite fillers ("thank you", "bye") only
   when the evidence for speech is weak, since a person may really say them.

Short real commands ("Stop.", "Faster.") carry speech energy and pass; stop words are never
dropped once the clip has sound in it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from bridge_hri.speech.audio import energy
from bridge_hri.speech.base import Audio, SpeechError


@dataclass(frozen=True)
class Segment:
    """One recognised stretch, backend-neutral (faster-whisper's fields, times [s] in the clip)."""

    text: str
    start_s: float
    end_s: float
    no_speech_prob: float = 0.0  # the model's P(no speech)
    avg_logprob: float = 0.0  # mean token log-probability (0 = certain)
    compression_ratio: float = 1.0  # gzip ratio of the text; > 2.4 means a repetition loop


@dataclass(frozen=True)
class FilterConfig:
    """Thresholds of the hallucination filter."""

    silence_dbfs: float = -45.0  # [dBFS] loudest 30 ms frame below this: near-silence, no model
    min_active_s: float = 0.06  # [s] time above silence_dbfs needed to call the model at all
    weak_dbfs: float = -33.0  # [dBFS] a segment whose loudest frame is below this is weak evidence
    no_speech_prob: float = 0.6  # Whisper's rule: drop when above this ...
    logprob: float = -1.0  # ... and avg_logprob below this
    compression_ratio: float = 2.4  # above this the text is a loop
    filler_no_speech_prob: float = 0.5  # a filler phrase with P(no speech) above this is dropped
    filler_logprob: float = -1.0  # ... or with avg_logprob below this

    def __post_init__(self) -> None:
        if not self.silence_dbfs <= self.weak_dbfs <= 0:
            raise SpeechError(
                f"need silence_dbfs <= weak_dbfs <= 0 dBFS, got {self.silence_dbfs}, "
                f"{self.weak_dbfs}", backend="filter")
        if not 0 <= self.no_speech_prob <= 1 or not 0 <= self.filler_no_speech_prob <= 1:
            raise SpeechError("no-speech probabilities must lie in [0, 1]", backend="filter")


#: Lines from video credits: never a command to a robot, dropped whatever the energy.
CREDITS = (
    "thanks for watching", "thank you for watching", "thanks for listening",
    "thank you for listening", "please subscribe", "like and subscribe", "subscribe to",
    "subtitles by", "subtitle by", "subtitled by", "subtitles made by", "captions by",
    "captioned by", "transcribed by", "transcript by", "translated by", "amara.org", "www.",
    ".com", "subs by", "see you in the next video", "see you next time", "in this video",
    "my channel",
)
#: Said in real life too: dropped only when the evidence for speech is weak.
FILLERS = frozenset({
    "thank you", "thank you very much", "thank you so much", "thanks", "bye", "bye bye",
    "goodbye", "okay", "ok", "oh", "so", "hmm", "i'm sorry", "sorry", "yeah", "right", "all right",
    "well", "mm", "mhm",
})
#: Never a useful utterance on their own (Whisper's typical output for a cough or a breath).
NOISE_WORDS = frozenset({"you", "the", "i", "a", "uh", "um", "ah", "eh", "huh", "and", "it", "but"})
#: Safety: an utterance with these words is kept whenever the clip has sound.
PROTECTED = re.compile(r"\b(stop|halt|freeze|ouch|ow|enough|hurts?|pain)\b")

_TAGS = re.compile(r"\[[^\]]*\]|\([^)]*\)|\*[^*]*\*|<[^>]*>")
_MUSIC = re.compile(r"[♪♫♬♩🎵🎶]")
_PUNCT = re.compile(r"[^\w\s'.]|(?<!\w)\.|\.(?!\w)")


def normalize(text: str) -> str:
    """Lowercase words only: tags, music notes and punctuation removed, spaces collapsed.
    ("[Music] Go SLOWER!" -> "go slower"; keeps dots inside words such as "amara.org")."""
    t = _MUSIC.sub(" ", _TAGS.sub(" ", text)).lower()
    return " ".join(_PUNCT.sub(" ", t).split())


def collapse_repeats(text: str, min_count: int = 3) -> tuple[str, int]:
    """Text with runs of ``min_count``+ back-to-back copies of a 1-8 word phrase cut to one copy,
    and the word length of the longest phrase so collapsed (0 when none). Whisper loops like
    "I'm going to go. I'm going to go. I'm going to go." are found this way."""
    words = normalize(text).split()
    longest = 0
    for n in range(8, 0, -1):
        out: list[str] = []
        i = 0
        while i < len(words):
            unit = words[i:i + n]
            count = 1
            while len(unit) == n and words[i + count * n:i + (count + 1) * n] == unit:
                count += 1
            if count >= min_count and len(unit) == n:
                out.extend(unit)
                longest = max(longest, n)
                i += count * n
            else:
                out.append(words[i])
                i += 1
        words = out
    return " ".join(words), longest


def gate(audio: Audio, config: FilterConfig | None = None) -> str:
    """Why ``audio`` is too quiet to transcribe ("" when it has sound worth a model call)."""
    c = config or FilterConfig()
    e = energy(audio, c.silence_dbfs)
    if e.duration_s == 0:
        return "silence: empty clip"
    if e.peak_dbfs < c.silence_dbfs:
        return f"silence: loudest frame {e.peak_dbfs:.1f} dBFS < {c.silence_dbfs:.0f} dBFS"
    if e.active_s < c.min_active_s:
        return f"silence: {e.active_s * 1000:.0f} ms above {c.silence_dbfs:.0f} dBFS"
    return ""


def judge(segment: Segment, audio: Audio | None = None, config: FilterConfig | None = None) -> str:
    """Why ``segment`` is a hallucination ("" to keep it). ``audio`` is the clip the segment's
    times refer to; without it the energy checks are skipped."""
    c = config or FilterConfig()
    words = normalize(segment.text)
    if not words:
        return "no words (tags or music notes only)"
    lowered = segment.text.lower()
    if any(p in words or p in lowered for p in CREDITS):
        return f"known hallucination: {words!r}"
    peak = 0.0
    if audio is not None:
        part = audio.slice(segment.start_s, max(segment.end_s, segment.start_s + 0.03))
        peak = energy(part, c.silence_dbfs).peak_dbfs if len(part) else 0.0
        if peak < c.silence_dbfs:
            return f"silent stretch: loudest frame {peak:.1f} dBFS"
    if PROTECTED.search(words):
        return ""
    if segment.no_speech_prob > c.no_speech_prob and segment.avg_logprob < c.logprob:
        return (f"no speech: p={segment.no_speech_prob:.2f}, "
                f"logprob={segment.avg_logprob:.2f}")
    collapsed, unit = collapse_repeats(words)
    if segment.compression_ratio > c.compression_ratio or unit >= 3:
        return f"repetition loop: {collapsed!r}"
    if words in NOISE_WORDS:
        return f"noise word: {words!r}"
    if words in FILLERS and (
        peak < c.weak_dbfs or segment.no_speech_prob > c.filler_no_speech_prob
        or segment.avg_logprob < c.filler_logprob
    ):
        return f"filler on weak evidence: {words!r}"
    return ""


@dataclass(frozen=True)
class Verdict:
    """The filter's result for one clip: the kept segments and why the others went."""

    kept: tuple[Segment, ...]
    dropped: tuple[tuple[Segment, str], ...]

    @property
    def text(self) -> str:
        """The kept segments' text joined, with repetition runs collapsed ("stop stop stop" ->
        one "stop"), in the model's own casing."""
        joined = " ".join(s.text.strip() for s in self.kept).strip()
        if not joined:
            return ""
        collapsed, unit = collapse_repeats(joined)
        text = collapsed if unit else joined
        return text[:1].upper() + text[1:]

    @property
    def reason(self) -> str:
        """Why nothing was kept ("" when something was)."""
        if self.kept or not self.dropped:
            return ""
        return "; ".join(r for _, r in self.dropped)


def filter_segments(segments: list[Segment], audio: Audio | None = None,
                    config: FilterConfig | None = None) -> Verdict:
    """Split ``segments`` into kept and dropped (with reasons)."""
    kept: list[Segment] = []
    dropped: list[tuple[Segment, str]] = []
    for s in segments:
        why = judge(s, audio, config)
        if why:
            dropped.append((s, why))
        else:
            kept.append(s)
    return Verdict(tuple(kept), tuple(dropped))
