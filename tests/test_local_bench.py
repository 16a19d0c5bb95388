"""The interpretation bench reports the three keys; the LLM figure is None without a model."""

from __future__ import annotations

import pytest

from bridge_hri.bench import interpret


def test_bench_keys(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("BRIDGE_GGUF", raising=False)
    out = interpret.run(quick=True)
    assert set(out) == {"local_interpret_ms_p50", "local_interpret_ms_p99", "llm_interpret_ms_p50"}
    assert out["llm_interpret_ms_p50"] is None
    p50, p99 = out["local_interpret_ms_p50"], out["local_interpret_ms_p99"]
    assert isinstance(p50, float) and isinstance(p99, float) and 0 < p50 <= p99
