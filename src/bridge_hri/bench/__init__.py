"""Benchmarks behind ``bridge bench``: each module adds keys to one JSON object.

A bench module defines ``run(quick: bool) -> dict[str, object]``; :data:`MODULES` lists them
in order.
Missing modules (an optional part not installed) are skipped; a module reports ``None`` for a key
it cannot measure here.
"""

MODULES = (
    "bridge_hri.bench.core",  # apply_ms
    "bridge_hri.bench.interpret",  # local_interpret_ms_p50/p99, llm_interpret_ms_p50
    "bridge_hri.bench.runtime",  # stop_latency_ms_*, utterance_to_motion_ms_p50, jitter, stt
)
