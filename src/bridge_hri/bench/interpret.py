"""Interpretation speed: the local interpreter per utterance, and the embedded LLM where built.

A fixed list of utterances (plain, graded, scoped, staged, multi-change, speech-damaged, unclear,
small talk, stop) is run on every built-in scenario. The embedded-LLM figure needs ``BRIDGE_GGUF``
(a GGUF path; read here, at the edge) and ``llama_cpp``; otherwise it is ``None``.
"""

from __future__ import annotations

import importlib.util
import os
import statistics
import time

from bridge_hri.files import load_scene, scenario_names
from bridge_hri.interpret.base import Context

UTTERANCES = (
    "Go faster.", "Slow down a little.", "Softer on my elbow, please.", "Way too rough.",
    "Higher up my arm.", "Stay away from my wrist.", "Slower and gentler.",
    "Faster but less pressure.", "Go slower when you move away from me.",
    "A tiny bit faster near my wrist.", "Press twenty percent harder.", "Be more jen tell.",
    "Go fast or.", "This doesn't feel good.", "I'm happy today.", "Stop!", "Stop here.",
    "Move a bit to the left.", "Closer to the mug.", "Not so fast on the way back.",
    "Could you be a bit more gentle around my forearm?", "That's perfect, thank you.",
)


def _percentile(xs: list[float], q: float) -> float:
    s = sorted(xs)
    i = min(len(s) - 1, max(0, round(q * (len(s) - 1))))
    return s[i]


def _llm_ms(utterances: list[str], quick: bool) -> float | None:
    path = os.environ.get("BRIDGE_GGUF")
    if not path or importlib.util.find_spec("llama_cpp") is None:
        return None
    try:
        from bridge_hri.interpret.factory import make_interpreter
        llm = make_interpreter(f"llama:{path}")
        connect = getattr(llm, "connect", None)
        if callable(connect):
            connect()  # loads the model and the cached prompt prefix; not timed
    except Exception:
        return None
    ctx = Context(load_scene("bathing"))
    times: list[float] = []
    try:
        for u in utterances[: 3 if quick else 8]:
            t0 = time.perf_counter()
            llm.interpret(u, ctx)
            times.append((time.perf_counter() - t0) * 1000.0)
    finally:
        close = getattr(llm, "close", None)
        if callable(close):
            close()
    return round(statistics.median(times), 1) if times else None


def run(quick: bool) -> dict[str, object]:
    from bridge_hri.interpret.local import LocalInterpreter

    interp = LocalInterpreter()
    contexts = [Context(load_scene(n)) for n in scenario_names()]
    for ctx in contexts:  # warm the per-scene caches and the regex engine
        interp.interpret("go faster", ctx)
    reps = 2 if quick else 20
    times: list[float] = []
    for _ in range(reps):
        for ctx in contexts:
            for u in UTTERANCES:
                t0 = time.perf_counter()
                interp.interpret(u, ctx)
                times.append((time.perf_counter() - t0) * 1000.0)
    return {
        "local_interpret_ms_p50": round(_percentile(times, 0.5), 3),
        "local_interpret_ms_p99": round(_percentile(times, 0.99), 3),
        "llm_interpret_ms_p50": _llm_ms(list(UTTERANCES), quick),
    }
