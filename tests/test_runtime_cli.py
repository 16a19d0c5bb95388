"""``bridge demo`` and ``bridge run`` end to end through the CLI entry point."""

from __future__ import annotations

import io
import json
import sys
from pathlib import Path

import pytest

from bridge_hri.cli.main import main

REPLIES = {
    "Move further up my arm.": "left elbow:\n    attract: 2.0\nI'm moving up your arm.",
    "A bit more.": "left elbow:\n    attract: 1.5\nA bit further up.",
    "Press a bit harder.": "global:\n    force: 1.5\nPressing a bit harder.",
    "Hmm, that doesn't feel right.":
        "global:\n    clarification: true\nWhat should I change: position, speed or pressure?",
    "It's too rough.": "global:\n    force: 1/1.5\nI'll be gentler.",
    "Stop.": "global:\n    stop: true\nStopping.",
}


def fake_interpreter(tmp_path: Path) -> str:
    path = tmp_path / "replies.json"
    path.write_text(json.dumps(REPLIES), encoding="utf-8")
    return f"fake:{path}"


def events(path: Path) -> list[dict[str, object]]:
    return [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]


def check_outputs(out: Path) -> list[dict[str, object]]:
    log = events(out / "session.jsonl")
    kinds = [e["kind"] for e in log]
    assert kinds[0] == "session" and kinds[-1] == "runtime.end"
    turns = [e for e in log if e["kind"] == "turn"]
    assert [t["utterance"] for t in turns] == list(REPLIES)
    assert turns[-1]["stop"] is True
    assert (out / "progress.csv").is_file()
    from bridge_hri.files import load_scene

    final = load_scene(out / "final.yaml")  # the edited trajectory, loadable again
    assert len(final.trajectory) == len(load_scene("scratching").trajectory)
    return log


def test_demo_with_a_scripted_interpreter(tmp_path: Path, capsys: pytest.CaptureFixture[str]
                                          ) -> None:
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "you:   Move further up my arm." in printed
    assert "robot: I'm moving up your arm." in printed
    assert "to robot.stop()" in printed and "\r" not in printed  # plain lines off a TTY
    log = check_outputs(out)
    end = log[-1]
    assert end["phase"] == "stopped"
    assert 0.75 <= float(end["progress"]) <= 0.9  # type: ignore[arg-type]
    assert float(end["closest_to_goal_m"]) < 0.05  # type: ignore[arg-type]  # reached the goal
    pytest.importorskip("matplotlib", reason="matplotlib is not installed: no figure")
    assert (out / "progress.png").stat().st_size > 10_000


def test_demo_with_the_default_interpreter(tmp_path: Path) -> None:
    pytest.importorskip("bridge_hri.interpret.local", reason="local interpreter not installed")
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out)]) == 0
    log = events(out / "session.jsonl")
    turns = [e for e in log if e["kind"] == "turn"]
    assert [t["utterance"] for t in turns] == list(REPLIES)
    assert turns[0]["changed"] is True and turns[-1]["stop"] is True
    assert log[-1]["phase"] == "stopped"
    pytest.importorskip("matplotlib", reason="matplotlib is not installed: no figure")
    assert (out / "progress.png").is_file()


def test_demo_without_matplotlib_writes_csv(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path),
                 "--time-scale", "20"]) == 0
    assert not (out / "progress.png").exists()
    assert (out / "progress.csv").read_text().startswith("progress,time_s,proximity_m")
    assert "matplotlib is not installed" in capsys.readouterr().out


def test_demo_speaks_every_sentence(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("bridge_hri.speech.speaker", reason="speech package not installed")
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path),
                 "--speak", "--voice", "fake"]) == 0
    line = next(ln for ln in capsys.readouterr().out.splitlines() if ln.startswith("speech:"))
    played = int(line.split()[1])
    wavs = sorted(out.glob("say-*.wav"))
    assert played + len(wavs) == len(REPLIES)  # each sentence played, or written without a speaker


def test_demo_listen_without_speech_says_how_to_install(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    whisper = pytest.importorskip("bridge_hri.speech.whisper", reason="speech package missing")
    monkeypatch.setattr(whisper, "available", lambda: False)
    wav = tmp_path / "a.wav"
    wav.write_bytes(b"")
    assert main(["demo", "--out", str(tmp_path / "o"), "--listen", str(wav)]) == 2
    assert "pip install 'bridge-hri[speech]'" in capsys.readouterr().err


def test_demo_listen_with_scripted_speech(tmp_path: Path) -> None:
    pytest.importorskip("bridge_hri.speech.factory", reason="speech package missing")
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path),
                 "--listen", "commands.wav", "--stt", "fake:Press a bit harder.|Stop."]) == 0
    turns = [e for e in events(out / "session.jsonl") if e["kind"] == "turn"]
    assert [t["utterance"] for t in turns] == ["Press a bit harder.", "Stop."]


def test_demo_bad_inputs(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "nowhere", "--out", str(tmp_path)]) == 2
    assert main(["demo", "--out", str(tmp_path), "--robot", "stretch"]) == 2
    err = capsys.readouterr().err
    assert "not a built-in scenario" in err and "not available yet" in err


def test_run_reads_stdin_while_moving(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                      capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("Press a bit harder.\n\n/undo\nquit\n"))
    out = tmp_path / "out"
    assert main(["run", "scratching", "--interpreter", fake_interpreter(tmp_path), "--fast",
                 "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "robot: Pressing a bit harder." in printed
    assert "undone" in printed
    log = events(out / "session.jsonl")
    assert [e["kind"] for e in log if e["kind"] in ("turn", "undo")] == ["turn", "undo"]
    assert log[-1]["phase"] == "stopped"  # quit stops the robot


def test_run_ends_at_end_of_input(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                  capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys, "stdin", io.StringIO("Stop.\n"))
    assert main(["run", "feeding", "--interpreter", fake_interpreter(tmp_path)]) == 0
    printed = capsys.readouterr().out
    assert "robot: Stopping" in printed and "motion stopped at 0%" in printed


@pytest.mark.slow
def test_demo_listens_to_a_wav_through_whisper(tmp_path: Path) -> None:
    """espeak-ng says two commands into a WAV; faster-whisper reads them back into the demo."""
    whisper = pytest.importorskip("bridge_hri.speech.whisper", reason="speech package missing")
    from bridge_hri.speech.espeak import espeak_path

    if not whisper.available() or espeak_path() is None:
        pytest.skip("needs the [speech] extra (faster-whisper + tiny.en) and espeak-ng")
    from bridge_hri.speech.audio import resample, write_wav
    from bridge_hri.speech.base import Audio
    from bridge_hri.speech.factory import make_tts

    tts = make_tts("espeak")
    tts.connect()
    parts = [Audio.silence(0.5)]
    for text in ("Press a bit harder.", "Stop."):
        parts += [resample(tts.synthesize(text), 16_000), Audio.silence(1.2)]
    wav = write_wav(tmp_path / "commands.wav", parts[0].concat(*parts[1:]))
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path),
                 "--listen", str(wav)]) == 0
    turns = [e for e in events(out / "session.jsonl") if e["kind"] == "turn"]
    assert [str(t["utterance"]).lower().strip(" .!") for t in turns] == ["press a bit harder",
                                                                         "stop"]
    assert turns[-1]["stop"] is True


class FakeMicrophone:
    """Two bursts of noise, as if someone said two things, then the stream ends."""

    rate = 16_000

    def __init__(self, *args: object, **kw: object) -> None:
        self.closed = False

    def connect(self) -> None:
        pass

    def blocks(self) -> object:
        import numpy as np

        rng = np.random.default_rng(0)
        quiet = np.zeros(int(0.9 * self.rate), dtype=np.float32)
        loud = (0.3 * rng.standard_normal(int(0.6 * self.rate))).astype(np.float32)
        stream = np.concatenate([quiet, loud, quiet, loud, quiet])
        return (stream[i:i + 480] for i in range(0, len(stream), 480))

    def close(self) -> None:
        self.closed = True


def test_demo_listens_on_a_microphone(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    devices = pytest.importorskip("bridge_hri.speech.devices", reason="speech package missing")
    monkeypatch.setattr(devices, "Microphone", FakeMicrophone)
    out = tmp_path / "out"
    assert main(["demo", "--out", str(out), "--interpreter", fake_interpreter(tmp_path),
                 "--listen", "mic", "--stt", "fake:Press a bit harder.|Stop."]) == 0
    log = events(out / "session.jsonl")
    assert [t["utterance"] for t in log if t["kind"] == "turn"] == ["Press a bit harder.", "Stop."]
    # the robot pauses on speech onset; the fake microphone streams faster than real time, so
    # the second onset may fall inside the first pause (pausing is idempotent): at least one
    paused = [e for e in log if e["kind"] == "runtime.executor" and e["event"] == "paused"]
    assert paused
