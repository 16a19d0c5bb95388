"""``make_interpreter(name)``: one place that maps an interpreter name to an object.

Names: ``local`` (offline: rules with a small learned frame model; ``local:rules`` the rules
alone), ``fake:FILE`` (replies from a YAML file),
``openai:MODEL`` (any OpenAI-compatible server; ``base_url`` for local ones), ``llama:PATH.gguf``
(embedded llama.cpp), ``hybrid:NAME`` (local first, then the interpreter NAME). Heavy SDKs are
imported only inside their branch. :func:`add_interpreter_args` / :func:`interpreter_from_args`
give every CLI verb the same flags; they are the only place that reads environment variables.
"""

from __future__ import annotations

import argparse
import importlib
import os
from typing import Any

from bridge_hri.errors import ConfigError
from bridge_hri.interpret.base import Interpreter

VALID = ("local", "local:rules", "fake:FILE", "openai:MODEL", "llama:PATH.gguf", "hybrid:NAME")
DEFAULT_INTERPRETER = "local"
DEFAULT_TIMEOUT_S = 30.0
DEFAULT_RETRIES = 2


def _unknown(name: str) -> ConfigError:
    return ConfigError(f"unknown interpreter '{name}'; valid: {', '.join(VALID)} "
                       f"(e.g. openai:gpt-4.1, llama:qwen2.5-1.5b-instruct-q4_k_m.gguf)")


def _optional(module: str, cls: str, what: str) -> Any:
    try:
        mod = importlib.import_module(module)
    except ModuleNotFoundError as e:
        if e.name is not None and module.startswith(e.name):
            raise ConfigError(f"the {what} interpreter is not available in this installation "
                              f"({module} is missing)") from None
        raise
    try:
        return getattr(mod, cls)
    except AttributeError:
        raise ConfigError(f"the {what} interpreter is not available ({module}.{cls} is missing)"
                          ) from None


def make_interpreter(name: str, **opts: Any) -> Interpreter:
    """The interpreter called ``name``.

    Options (ignored by names that do not use them): ``base_url``, ``api_key``, ``timeout`` [s],
    ``retries``, ``grammar_param``, ``azure_endpoint`` + ``api_version`` (openai, the classic
    Azure deployment API; Azure's v1 API needs only ``base_url``); ``n_ctx``, ``n_threads``,
    ``state_dir`` (llama); ``max_reasks`` (openai, llama).
    """
    name = name.strip()
    kind, _, arg = name.partition(":")
    kind = kind.lower()
    if kind == "local" and arg in ("", "rules"):
        local_cls = _optional("bridge_hri.interpret.local", "LocalInterpreter", "local")
        return local_cls(learned=False) if arg else local_cls()  # type: ignore[no-any-return]
    if kind == "hybrid":
        if not arg:
            raise ConfigError("hybrid needs the LLM interpreter to fall back on: hybrid:NAME, "
                              "e.g. hybrid:openai:gpt-4.1")
        hybrid_cls = _optional("bridge_hri.interpret.hybrid", "HybridInterpreter", "hybrid")
        local_cls = _optional("bridge_hri.interpret.local", "LocalInterpreter", "local")
        return hybrid_cls(local=local_cls(), llm=make_interpreter(arg, **opts))  # type: ignore[no-any-return]
    if kind == "fake":
        if not arg:
            raise ConfigError("fake needs a file: fake:FILE (a YAML mapping utterance -> reply)")
        from bridge_hri.interpret.fake import FakeInterpreter

        return FakeInterpreter.from_file(arg)
    from bridge_hri.interpret.llm import LLMInterpreter

    reasks = opts.get("max_reasks")
    max_reasks = 2 if reasks is None else int(reasks)
    if kind == "openai":
        if not arg:
            raise ConfigError("openai needs a model: openai:MODEL, e.g. openai:gpt-4.1")
        from bridge_hri.llm.openai_client import OpenAIClient

        client = OpenAIClient(
            arg,
            base_url=opts.get("base_url") or None,
            api_key=opts.get("api_key") or None,
            timeout=float(opts.get("timeout") or DEFAULT_TIMEOUT_S),
            max_retries=int(opts["retries"] if opts.get("retries") is not None
                            else DEFAULT_RETRIES),
            grammar_param=opts.get("grammar_param") or None,
            azure_endpoint=opts.get("azure_endpoint") or None,
            api_version=opts.get("api_version") or None,
        )
        return LLMInterpreter(client, max_reasks=max_reasks,
                              grammar=bool(client.grammar_param), name=f"openai:{arg}")
    if kind == "llama":
        if not arg:
            raise ConfigError("llama needs a model file: llama:PATH.gguf")
        from bridge_hri.llm.llama_client import LlamaClient, default_state_dir

        state_dir = opts.get("state_dir")
        lclient = LlamaClient(
            arg,
            n_ctx=int(opts.get("n_ctx") or 4096),
            n_threads=opts.get("n_threads"),
            state_dir=default_state_dir() if state_dir is None else (state_dir or None),
        )
        return LLMInterpreter(lclient, max_reasks=max_reasks, grammar=True, name=f"llama:{arg}")
    raise _unknown(name)


def add_interpreter_args(parser: argparse.ArgumentParser) -> None:
    """--interpreter and the flags of LLM backends, shared by chat, eval and demo."""
    g = parser.add_argument_group("interpreter")
    g.add_argument("--interpreter", "-i", default=DEFAULT_INTERPRETER, metavar="NAME",
                   help=f"one of {', '.join(VALID)} (default: {DEFAULT_INTERPRETER})")
    g.add_argument("--base-url", default=None, metavar="URL",
                   help="OpenAI-compatible server, e.g. http://localhost:11434/v1 (Ollama), "
                        "http://localhost:8080/v1 (llama.cpp), http://localhost:8000/v1 (vLLM), "
                        "https://RES.openai.azure.com/openai/v1/ (Azure); default: "
                        "$OPENAI_BASE_URL, else api.openai.com")
    g.add_argument("--api-key-env", default="OPENAI_API_KEY", metavar="VAR",
                   help="environment variable holding the API key (default: OPENAI_API_KEY)")
    g.add_argument("--timeout", type=float, default=DEFAULT_TIMEOUT_S, metavar="S",
                   help=f"seconds per LLM request (default: {DEFAULT_TIMEOUT_S:g})")
    g.add_argument("--retries", type=int, default=DEFAULT_RETRIES, metavar="N",
                   help=f"LLM request retries on timeouts and 5xx (default: {DEFAULT_RETRIES})")
    g.add_argument("--grammar-field", default=None, metavar="FIELD",
                   help="send the wire-format GBNF grammar in this request field: 'grammar' "
                        "for llama.cpp's server, 'guided_grammar' for vLLM (default: none)")


def interpreter_from_args(args: argparse.Namespace) -> Interpreter:
    """Build the interpreter the flags of :func:`add_interpreter_args` describe."""
    base_url = getattr(args, "base_url", None) or os.environ.get("OPENAI_BASE_URL") or None
    key_var = getattr(args, "api_key_env", None) or "OPENAI_API_KEY"
    return make_interpreter(
        args.interpreter,
        base_url=base_url,
        api_key=os.environ.get(key_var) or None,
        timeout=getattr(args, "timeout", DEFAULT_TIMEOUT_S),
        retries=getattr(args, "retries", DEFAULT_RETRIES),
        grammar_param=getattr(args, "grammar_field", None),
    )
