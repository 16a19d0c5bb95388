"""The OpenAI client against a real chat-completions server on 127.0.0.1 (started by the test).

Asserts what the SDK actually sent (path, key, model, messages, prompt content) and that every
failure (timeout, HTTP 500, a broken body, a refused connection) ends in a safe reply and a log
entry.
"""

from __future__ import annotations

import json
import socket
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("openai", reason="the openai SDK (extra [llm]) is not installed")

from bridge_hri.dialogue.log import SessionLog, read_log
from bridge_hri.dialogue.session import Session
from bridge_hri.errors import ConfigError
from bridge_hri.files import load_scene
from bridge_hri.interpret.base import DIDNT_CATCH, Context
from bridge_hri.interpret.factory import make_interpreter
from bridge_hri.interpret.llm import LLMInterpreter
from bridge_hri.llm.base import ChatMessage, LLMServerError, LLMTimeout
from bridge_hri.llm.openai_client import OpenAIClient

# A response is (status, body bytes, delay [s]) or a callable of the request body returning one.
Response = tuple[int, bytes, float]


def completion(text: str, model: str = "served-model") -> Response:
    body = {
        "id": "chatcmpl-1", "object": "chat.completion", "created": 0, "model": model,
        "choices": [{"index": 0, "finish_reason": "stop",
                     "message": {"role": "assistant", "content": text}}],
        "usage": {"prompt_tokens": 11, "completion_tokens": 7, "total_tokens": 18},
    }
    return 200, json.dumps(body).encode(), 0.0


@dataclass
class FakeServer:
    """A chat-completions endpoint that records requests and answers from a script."""

    responses: list[Response | Callable[[dict[str, Any]], Response]] = field(default_factory=list)
    requests: list[dict[str, Any]] = field(default_factory=list)
    release: threading.Event = field(default_factory=threading.Event)
    port: int = 0

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.port}/v1"


@pytest.fixture
def server() -> Iterator[FakeServer]:
    state = FakeServer()

    class Handler(BaseHTTPRequestHandler):
        def log_message(self, format: str, *args: Any) -> None:
            pass

        def do_POST(self) -> None:
            try:
                n = int(self.headers.get("Content-Length") or 0)
                body = json.loads(self.rfile.read(n) or b"{}")
                headers = {k.lower(): v for k, v in self.headers.items()}
                state.requests.append({"path": self.path, "headers": headers, "body": body})
                resp = state.responses.pop(0) if state.responses else completion("")
                status, payload, delay = resp(body) if callable(resp) else resp
                if delay:
                    state.release.wait(delay)
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(payload)))
                self.end_headers()
                self.wfile.write(payload)
            except OSError:
                pass  # the client gave up (timeout test)

    httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    state.port = httpd.server_address[1]
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield state
    finally:
        state.release.set()
        httpd.shutdown()
        httpd.server_close()
        thread.join(5)


def _session(server: FakeServer, tmp_path: Path, **client_opts: Any) -> tuple[Session, Path]:
    opts = {"timeout": 5.0, "max_retries": 0, **client_opts}
    client = OpenAIClient("gpt-test", base_url=server.base_url, api_key="sk-test", **opts)
    log_path = tmp_path / "session.jsonl"
    session = Session(load_scene("bathing"), LLMInterpreter(client, name="openai:gpt-test"),
                      log=SessionLog(log_path))
    return session, log_path


def test_sdk_sends_model_messages_prompt_and_key(server: FakeServer, tmp_path: Path) -> None:
    server.responses.append(completion("```yaml\nleft elbow:\n    force: 1/2.0\n```\n"
                                       "I'm pressing more gently on your elbow."))
    session, log_path = _session(server, tmp_path)
    turn = session.handle("Softer on my elbow.")
    session.interpreter.close()  # type: ignore[attr-defined]
    session.close()
    assert turn.changed and turn.spoken == "I'm pressing more gently on your elbow."
    assert turn.reply.modification.landmarks["left elbow"].force == pytest.approx(0.5)
    (req,) = server.requests
    assert req["path"] == "/v1/chat/completions"
    assert req["headers"]["authorization"] == "Bearer sk-test"
    body = req["body"]
    assert body["model"] == "gpt-test"
    assert body["temperature"] == 0
    assert [m["role"] for m in body["messages"]] == ["system", "user"]
    system, user = (m["content"] for m in body["messages"])
    assert "multiplier" in system and "clarification" in system
    assert "waypoint 3:\n    nearest landmark: left wrist" in user  # the sketch
    assert "left wrist, right wrist, left elbow, right elbow, left shoulder" in user  # landmarks
    assert user.rstrip().endswith("Softer on my elbow.")  # the utterance comes last
    assert read_log(log_path)[-1]["raw"].startswith("```yaml")


def test_second_request_carries_the_last_exchange(server: FakeServer, tmp_path: Path) -> None:
    server.responses += [completion("global:\n    velocity: 2.0\nI'm going twice as fast."),
                         completion("global:\n    velocity: 1.5\nA little faster still.")]
    session, _ = _session(server, tmp_path)
    session.handle("Go faster.")
    session.handle("A bit more.")
    session.interpreter.close()  # type: ignore[attr-defined]
    session.close()
    user = server.requests[1]["body"]["messages"][1]["content"]
    assert '"Go faster."' in user and "velocity: 2.0" in user and "twice as fast" in user
    # the fixed part is byte-identical across requests: a cacheable prefix
    assert (server.requests[0]["body"]["messages"][0]
            == server.requests[1]["body"]["messages"][0])


def test_timeout_gives_safe_reply_and_log_entry(server: FakeServer, tmp_path: Path) -> None:
    server.responses.append((200, completion("global:\n    velocity: 2.0\n")[1], 10.0))
    session, log_path = _session(server, tmp_path, timeout=0.3)
    before = session.trajectory
    turn = session.handle("Go faster.")
    session.interpreter.close()  # type: ignore[attr-defined]
    session.close()
    assert not turn.changed and turn.after is before
    assert turn.spoken == DIDNT_CATCH and turn.reply.confidence == 0.0
    assert turn.reply.error is not None and "no answer within" in turn.reply.error
    entry = read_log(log_path)[-1]
    assert entry["kind"] == "turn" and entry["error"] == turn.reply.error
    assert entry["changed"] is False


def test_http_500_gives_safe_reply_and_log_entry(server: FakeServer, tmp_path: Path) -> None:
    server.responses.append((500, b'{"error": {"message": "model crashed"}}', 0.0))
    session, log_path = _session(server, tmp_path)
    turn = session.handle("Go faster.")
    session.interpreter.close()  # type: ignore[attr-defined]
    session.close()
    assert not turn.changed and turn.spoken == DIDNT_CATCH
    assert turn.reply.error is not None and "HTTP 500" in turn.reply.error
    assert "HTTP 500" in read_log(log_path)[-1]["error"]


def test_retries_recover_from_a_500(server: FakeServer) -> None:
    server.responses += [(500, b'{"error": {"message": "busy"}}', 0.0),
                         completion("global:\n    force: 2.0\nPressing harder.")]
    with OpenAIClient("gpt-test", base_url=server.base_url, max_retries=1) as client:
        done = client.complete([ChatMessage("user", "hi")])  # type: ignore[attr-defined]
    assert done.text.startswith("global:") and len(server.requests) == 2
    assert done.model == "served-model" and done.completion_tokens == 7


def test_broken_body_is_a_server_error(server: FakeServer) -> None:
    server.responses.append((200, b'{"choices": []}', 0.0))
    client = OpenAIClient("gpt-test", base_url=server.base_url, max_retries=0)
    with pytest.raises(LLMServerError):
        client.complete([ChatMessage("user", "hi")])
    client.close()


def test_refused_connection_is_a_server_error() -> None:
    with socket.socket() as s:  # a port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    client = OpenAIClient("m", base_url=f"http://127.0.0.1:{port}/v1", max_retries=0, timeout=2)
    with pytest.raises(LLMServerError, match="cannot reach"):
        client.complete([ChatMessage("user", "hi")])
    client.close()


def test_timeout_error_type(server: FakeServer) -> None:
    server.responses.append((200, completion("")[1], 10.0))
    client = OpenAIClient("gpt-test", base_url=server.base_url, max_retries=0, timeout=0.2)
    with pytest.raises(LLMTimeout):
        client.complete([ChatMessage("user", "hi")])
    client.close()


def test_grammar_goes_in_the_named_field(server: FakeServer) -> None:
    server.responses.append(completion(""))
    client = OpenAIClient("m", base_url=server.base_url, grammar_param="grammar")
    client.complete([ChatMessage("user", "hi")], grammar='root ::= "x"', max_tokens=32)
    client.close()
    body = server.requests[0]["body"]
    assert body["grammar"] == 'root ::= "x"' and body["max_tokens"] == 32


def test_factory_builds_openai_interpreter_against_local_server(server: FakeServer) -> None:
    server.responses.append(completion("global:\n    velocity: 1/2.0\nSlowing down."))
    interp = make_interpreter("openai:qwen2.5:1.5b", base_url=server.base_url, timeout=5,
                              retries=0)
    reply = interp.interpret("Slower.", Context(load_scene("feeding")))
    interp.close()  # type: ignore[attr-defined]
    assert interp.name == "openai:qwen2.5:1.5b" and reply.changes
    assert server.requests[0]["body"]["model"] == "qwen2.5:1.5b"
    assert server.requests[0]["headers"]["authorization"] == "Bearer no-key"


def test_official_endpoint_without_key_is_a_config_error() -> None:
    with pytest.raises(ConfigError, match="OPENAI_API_KEY"):
        OpenAIClient("gpt-4.1")  # checked when built, before any request


def test_constructor_does_no_io() -> None:
    client = OpenAIClient("gpt-4.1", base_url="http://127.0.0.1:9/v1")
    assert client._client is None
    client.close()


@pytest.mark.live
def test_live_openai(tmp_path: Path) -> None:
    import os

    key = os.environ.get("OPENAI_API_KEY")
    if not key:
        pytest.skip("OPENAI_API_KEY is not set")
    interp = make_interpreter(os.environ.get("BRIDGE_OPENAI_MODEL", "openai:gpt-4.1"),
                              api_key=key, base_url=os.environ.get("OPENAI_BASE_URL"))
    reply = interp.interpret("Go a bit slower, please.", Context(load_scene("feeding")))
    interp.close()  # type: ignore[attr-defined]
    assert reply.error is None and reply.changes
    assert reply.modification.velocity < 1.0


def test_non_json_body_is_a_server_error(server: FakeServer) -> None:
    server.responses.append((200, b"<html>gateway</html>", 0.0))
    client = OpenAIClient("gpt-test", base_url=server.base_url, max_retries=0)
    with pytest.raises(LLMServerError):
        client.complete([ChatMessage("user", "hi")])
    client.close()
