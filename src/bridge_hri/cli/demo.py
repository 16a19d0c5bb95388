"""``bridge demo`` (a scripted conversation with a simulated robot: the main job) and
``bridge run`` (the same loop, utterances typed live while the robot moves)."""

from __future__ import annotations

import argparse
import queue
import sys
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from bridge_hri.cli.common import add_verb
from bridge_hri.errors import BackendError, ConfigError

STRATEGIES = ("bidirectional", "unidirectional", "baseline")
DEFAULT_OUT = "bridge-demo-out"
FAST_SCALE = 10.0  # simulated seconds per real second by default in the demo


def _interpreter_args(p: argparse.ArgumentParser) -> None:
    try:
        from bridge_hri.interpret.factory import add_interpreter_args
    except ModuleNotFoundError:  # the pipeline's factory is not installed: the flag alone
        p.add_argument("--interpreter", "-i", default="local", metavar="NAME")
        return
    add_interpreter_args(p)


def _common(p: argparse.ArgumentParser, *, scale: float) -> None:
    _interpreter_args(p)
    p.add_argument("--strategy", choices=STRATEGIES, default="bidirectional",
                   help="study strategy: BRIDGE, the silent ablation, or no modification")
    p.add_argument("--robot", default="sim", metavar="NAME",
                   help="robot backend: sim (kinematic simulator, default), mujoco (Stretch 3 in "
                        "MuJoCo, extra [sim]), ros2 (an arm driver over ROS 2 topics, extra [ros]) "
                        "or fake")
    p.add_argument("--speak", action="store_true",
                   help="say the robot's sentences (or write WAVs into --out when there is no "
                        "loudspeaker); never holds up the motion")
    p.add_argument("--voice", default="auto", metavar="TTS",
                   help="text-to-speech: auto (piper, else espeak-ng), piper, espeak, fake")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--realtime", dest="time_scale", action="store_const", const=1.0,
                   help="simulated time runs at wall-clock speed")
    g.add_argument("--fast", dest="time_scale", action="store_const", const=FAST_SCALE,
                   help=f"simulated time runs {FAST_SCALE:g}x faster than the wall clock")
    g.add_argument("--time-scale", dest="time_scale", type=float, metavar="X",
                   help="simulated seconds per wall-clock second")
    p.set_defaults(time_scale=scale)


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    p = add_verb(
        sub, "demo", "scripted conversation with a simulated robot: dialogue, log and Figure 6",
        ["bridge demo", "bridge demo scratching --out out/ --realtime",
         "bridge demo bathing --speak", "bridge demo --listen commands.wav",
         "bridge demo feeding --interpreter openai:gpt-4.1", "bridge demo --script my-lines.txt"],
        description="Run a task in simulation while a scripted person talks to the robot, as in "
                    "the study: each utterance pauses the motion, is interpreted and spliced into "
                    "the running trajectory. Writes DIR/session.jsonl and DIR/progress.png.")
    p.add_argument("scenario", nargs="?", default="scratching",
                   help="built-in scenario or trajectory file (default: scratching)")
    p.add_argument("--out", default=DEFAULT_OUT, metavar="DIR",
                   help=f"where session.jsonl and progress.png go (default: ./{DEFAULT_OUT})")
    p.add_argument("--script", default=None, metavar="FILE",
                   help="lines 'PROGRESS TEXT' (e.g. '0.25 Go slower.') instead of the built-in "
                        "script")
    p.add_argument("--listen", default=None, metavar="FILE.wav|mic",
                   help="take utterances from speech instead of the script (needs the [speech] "
                        "extra): a WAV file's utterances are said at the script's progress "
                        "points, the microphone's as each one ends")
    p.add_argument("--stt", default="whisper", metavar="NAME",
                   help="speech-to-text for --listen (default: whisper, the bundled tiny.en)")
    _common(p, scale=FAST_SCALE)
    p.set_defaults(func=run_demo)

    q = add_verb(
        sub, "run", "run a trajectory on a robot and change it by typing while it moves",
        ["bridge run scratching", "bridge run my-trajectory.yaml --robot sim --strategy baseline",
         "printf 'Go slower.\\nStop.\\n' | bridge run feeding --fast"],
        description="Utterances are read line by line from stdin while the robot moves. "
                    "'/undo' undoes the last change, '/start' runs the current trajectory again, "
                    "'quit' or end of input stops the robot and ends.")
    q.add_argument("trajectory", help="built-in scenario name or trajectory file")
    q.add_argument("--out", default=None, metavar="DIR",
                   help="also write session.jsonl and progress.png here")
    _common(q, scale=1.0)
    q.set_defaults(func=run_live)


# building --------------------------------------------------------------------------------------
def _interpreter(args: argparse.Namespace) -> Any:
    try:
        from bridge_hri.interpret.factory import interpreter_from_args
    except ModuleNotFoundError as e:
        raise BackendError(f"no interpreter factory in this installation ({e.name})") from None
    return interpreter_from_args(args)


def _speaker(args: argparse.Namespace, out_dir: Path | None) -> Any:
    if not args.speak:
        return None
    try:
        from bridge_hri.speech.factory import make_tts
        from bridge_hri.speech.speaker import Speaker
    except ModuleNotFoundError as e:
        raise BackendError(f"speech is not available ({e.name}): "
                           "pip install 'bridge-hri[speech]'") from None
    notes: list[str] = []
    tts = make_tts(args.voice, note=notes.append)
    tts.connect()
    for n in notes:
        print(f"speech: {n}", file=sys.stderr)
    return Speaker(tts, out_dir=out_dir)


def _stt(stt_name: str) -> Any:
    try:
        from bridge_hri.speech.factory import make_stt
    except ModuleNotFoundError as e:
        raise BackendError(f"speech is not available ({e.name}): "
                           "pip install 'bridge-hri[speech]'") from None
    if stt_name.startswith("whisper"):
        from bridge_hri.speech import whisper

        if not whisper.available():
            raise BackendError(f"--listen needs speech-to-text: {whisper.INSTALL_HINT}")
    stt = make_stt(stt_name)
    stt.connect()
    return stt


def _heard_from_file(listen: str, stt: Any) -> list[tuple[str, float]]:
    """(text, seconds to transcribe) for each utterance in a WAV file (a fake STT: its script)."""
    source: Iterable[Any] | None = None
    if getattr(stt, "name", "") != "fake":
        if not Path(listen).is_file():
            raise ConfigError(f"--listen: no such file '{listen}' (give a WAV file or 'mic')")
        from bridge_hri.speech.endpoint import file_source

        source = file_source(listen)
    return [(t.text, t.latency_s) for t in stt.listen(source)]


def _mic_texts(stt: Any, executor: Any) -> Iterable[str]:
    """Texts heard on the microphone as each utterance ends; the robot slows to rest as soon as
    speech starts. The microphone opens here (errors surface now); the returned generator runs in
    the reader thread."""
    from bridge_hri.runtime.listen import SpeechInput
    from bridge_hri.speech.devices import Microphone

    mic = Microphone()
    mic.connect()
    rate = int(getattr(mic, "device_rate", getattr(mic, "_device_rate", mic.rate)))
    src = SpeechInput(stt, mic.blocks(), rate, on_start=executor.pause,
                      on_nothing=executor.resume)

    def texts() -> Iterable[str]:
        try:
            yield from src.texts()
        finally:
            mic.close()

    return texts()


def _paced(texts: list[str], slots: Sequence[float]) -> tuple[Any, ...]:
    """Heard utterances placed on the script's progress points (evenly after the last one)."""
    from bridge_hri.runtime.script import Line

    points = list(slots)
    extra = len(texts) - len(points)
    if extra > 0:
        last = points[-1] if points else 0.05
        points += [last + (0.95 - last) * (k + 1) / (extra + 1) for k in range(extra)]
    return tuple(Line(at, text) for at, text in zip(points, texts))


def _rig(args: argparse.Namespace, ref: str, out_dir: Path | None, *,
         tty: bool | None = None) -> Any:
    from bridge_hri.files import load_scene
    from bridge_hri.runtime.console import Console
    from bridge_hri.runtime.driver import build_rig

    if not args.time_scale > 0:
        raise ConfigError(f"--time-scale must be > 0, got {args.time_scale}")
    scene = load_scene(ref)
    interpreter = _interpreter(args)
    speaker = _speaker(args, out_dir)
    return build_rig(scene, interpreter, robot=args.robot, strategy=args.strategy,
                     time_scale=args.time_scale,
                     log_path=None if out_dir is None else out_dir / "session.jsonl",
                     speaker=speaker, console=Console(tty=tty))


def _report(rig: Any, summary: Any, out_dir: Path | None) -> None:
    con = rig.console
    error = rig.executor.error
    con.line(f"motion {summary.phase} at {summary.progress * 100:.0f}% of the task after "
             f"{summary.turns} utterances (trajectory version {summary.version})")
    if summary.closest_to_goal_m is not None and rig.goal is not None:
        con.line(f"closest approach to the {rig.goal.name}: {summary.closest_to_goal_m * 100:.1f}"
                 " cm")
    if summary.jitter_ms_p99 is not None:
        con.line(f"control period jitter p99: {summary.jitter_ms_p99:.2f} ms (wall clock)")
    if out_dir is not None:
        con.line(f"log:  {out_dir / 'session.jsonl'}")
        con.line(f"edited trajectory: {out_dir / 'final.yaml'}")
        if summary.plot is not None:
            con.line(f"plot: {summary.plot.png or summary.plot.csv}" +
                     ("" if summary.plot.png else f"  ({summary.plot.message})"))
    if rig.speaker is not None:
        said = list(getattr(rig.speaker, "said", []))
        played = sum(1 for s in said if s.played)
        written = [s.path for s in said if s.path is not None]
        failed = [s.error for s in said if s.error and s.error != "interrupted"]
        where = f" in {written[0].parent}" if written else ""
        con.line(f"speech: {played} sentences played, {len(written)} written as WAV{where}"
                 + (f"; failed: {failed[0]}" if failed else ""))
    if error is not None:
        raise BackendError(f"the control loop failed and the robot was stopped: {error}")


# verbs -----------------------------------------------------------------------------------------
def run_demo(args: argparse.Namespace) -> int:
    from bridge_hri.runtime import driver
    from bridge_hri.runtime.script import read_script, script_for

    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    stt = _stt(args.stt) if args.listen else None
    rig = _rig(args, args.scenario, out_dir)
    lines = read_script(args.script) if args.script else script_for(rig.scene.name)
    rig.console.line(f"bridge demo: {rig.scene.name or args.scenario} on robot '{args.robot}', "
                     f"interpreter {getattr(rig.session.interpreter, 'name', '?')}, "
                     f"strategy {args.strategy}, time x{args.time_scale:g}")
    live: Iterable[str] | None = None
    if stt is not None and args.listen == "mic":
        live = _mic_texts(stt, rig.executor)
    elif stt is not None:
        heard = _heard_from_file(args.listen, stt)
        for text, took in heard:
            rig.console.line(f"heard: {text!r} (speech-to-text {took * 1000:.0f} ms)")
        lines = _paced([t for t, _ in heard], [ln.at for ln in lines])
    driver.start(rig)
    try:
        if live is not None:
            inbox: queue.Queue[str | None] = queue.Queue()
            source = driver.reader(live, inbox)
            if driver.run_source(rig, inbox, until_done=True, at_end="finish",
                               source=source) == "error":
                raise BackendError(f"speech input failed: {source.error}")
        else:
            driver.run_script(rig, lines)
    finally:
        summary = _wind_up(rig, out_dir, args.strategy, "demo interrupted")
    _report(rig, summary, out_dir)
    return 0


def _wind_up(rig: Any, out_dir: Path | None, strategy: str, why: str) -> Any:
    """Stop the robot if it still moves (``why`` goes in the log), then write the outputs."""
    from bridge_hri.runtime import driver

    if not rig.executor.done:
        rig.executor.stop(why)
    return driver.finish(rig, out_dir, title=f"{rig.scene.name}: {strategy}")


def run_live(args: argparse.Namespace) -> int:
    from bridge_hri.runtime import driver

    out_dir = None if args.out is None else Path(args.out)
    rig = _rig(args, args.trajectory, out_dir, tty=False)  # a \r line would eat typed input
    rig.console.line(f"bridge run: {rig.scene.name or args.trajectory} on robot '{args.robot}' "
                     f"({rig.scene.trajectory.duration:.1f} s); type to change the motion, "
                     "'quit' to end")
    inbox: queue.Queue[str | None] = queue.Queue()
    driver.start(rig)
    source = driver.reader(sys.stdin, inbox)
    try:
        driver.run_source(rig, inbox, until_done=False, at_end="stop", source=source)
    finally:
        summary = _wind_up(rig, out_dir, args.strategy, "run ended")
    _report(rig, summary, out_dir)
    return 0
