"""OpenAI-compatible chat completions through the official ``openai`` SDK (extra ``[llm]``).

One client serves every server that speaks ``POST {base_url}/chat/completions``:

* OpenAI: ``OpenAIClient("gpt-4.1", api_key=...)`` (base_url None = api.openai.com).
* Azure OpenAI: either the v1 endpoint, ``base_url="https://RESOURCE.openai.azure.com/openai/v1/"``
  with ``model`` = your deployment name and the Azure key as ``api_key``; or the classic
  deployment API, ``azure_endpoint="https://RESOURCE.openai.azure.com"`` plus ``api_version``
  (e.g. "2024-10-21"), which uses the SDK's ``AzureOpenAI`` class.
* vLLM (``vllm serve MODEL``): ``base_url="http://HOST:8000/v1"``,
  ``grammar_param="guided_grammar"``.
* Ollama: ``base_url="http://localhost:11434/v1"``, model e.g. "qwen2.5:1.5b" (no key needed).
* llama.cpp's ``llama-server``: ``base_url="http://localhost:8080/v1"``,
  ``grammar_param="grammar"``.

Decoding is greedy (temperature 0) so the same prompt gives the same reply. The SDK is imported in
:meth:`connect`, never at module import. Environment variables are read by the CLI, not here.
"""

from __future__ import annotations

import time
from typing import Any

from bridge_hri.errors import BackendError, ConfigError
from bridge_hri.llm.base import (
    ChatMessage,
    ClientContext,
    Completion,
    LLMServerError,
    LLMTimeout,
)

NO_KEY = "no-key"  # sent to local servers that need no key (the SDK insists on one)


class OpenAIClient(ClientContext):
    """A chat-completions client.

    ``timeout`` is per attempt [s]; ``max_retries`` extra attempts on connection errors, 408, 409,
    429 and 5xx (the SDK's exponential backoff). ``grammar_param`` names the request field that
    carries a GBNF grammar on servers that accept one ("grammar" for llama.cpp, "guided_grammar"
    for vLLM); None drops grammars.
    """

    def __init__(
        self,
        model: str,
        *,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout: float = 30.0,
        max_retries: int = 2,
        temperature: float = 0.0,
        grammar_param: str | None = None,
        azure_endpoint: str | None = None,
        api_version: str | None = None,
    ) -> None:
        if not model:
            raise ConfigError("openai: a model name is required, e.g. openai:gpt-4.1")
        if timeout <= 0:
            raise ConfigError(f"openai: timeout must be > 0 seconds, got {timeout}")
        if max_retries < 0:
            raise ConfigError(f"openai: retries must be >= 0, got {max_retries}")
        if azure_endpoint and not api_version:
            raise ConfigError("openai: azure_endpoint needs api_version (e.g. 2024-10-21)")
        if base_url is None and azure_endpoint is None and not api_key:
            raise ConfigError("openai: no API key for api.openai.com; set OPENAI_API_KEY (or "
                              "--api-key-env NAME), or give --base-url of a local server")
        self.model = model
        self.base_url = base_url
        self.api_key = api_key
        self.timeout = timeout
        self.max_retries = max_retries
        self.temperature = temperature
        self.grammar_param = grammar_param
        self.azure_endpoint = azure_endpoint
        self.api_version = api_version
        self._client: Any = None

    def __repr__(self) -> str:
        where = self.azure_endpoint or self.base_url or "api.openai.com"
        return f"OpenAIClient(model={self.model!r}, at={where!r})"

    def connect(self) -> None:
        if self._client is not None:
            return
        try:
            import openai
        except ImportError:
            raise BackendError("the openai SDK is not installed: pip install 'bridge-hri[llm]'"
                               ) from None
        key = self.api_key or NO_KEY
        if self.azure_endpoint:
            self._client = openai.AzureOpenAI(
                azure_endpoint=self.azure_endpoint, api_version=self.api_version, api_key=key,
                timeout=self.timeout, max_retries=self.max_retries)
        else:
            self._client = openai.OpenAI(base_url=self.base_url, api_key=key,
                                         timeout=self.timeout, max_retries=self.max_retries)

    def close(self) -> None:
        if self._client is not None:
            self._client.close()
            self._client = None

    def complete(self, messages: list[ChatMessage], *, grammar: str | None = None,
                 max_tokens: int = 256) -> Completion:
        """One chat completion; raises LLMTimeout or LLMServerError, never an SDK exception."""
        self.connect()
        import openai

        extra: dict[str, Any] = {}
        if grammar is not None and self.grammar_param:
            extra[self.grammar_param] = grammar
        t0 = time.perf_counter()
        try:
            resp = self._client.chat.completions.create(
                model=self.model,
                messages=[m.as_dict() for m in messages],
                temperature=self.temperature,
                max_tokens=max_tokens,
                extra_body=extra or None,
            )
        except openai.APITimeoutError:
            raise LLMTimeout(f"{self.model}: no answer within {self.timeout:g} s "
                             f"({self.max_retries} retries)", model=self.model) from None
        except openai.APIStatusError as e:
            raise LLMServerError(f"{self.model}: HTTP {e.status_code}: {_short(e.message)}",
                                 model=self.model, status=e.status_code) from None
        except openai.APIConnectionError as e:
            where = self.azure_endpoint or self.base_url or "api.openai.com"
            raise LLMServerError(f"{self.model}: cannot reach {where}: {_short(str(e))}",
                                 model=self.model) from None
        except openai.OpenAIError as e:  # other SDK-side failures
            raise LLMServerError(f"{self.model}: {_short(str(e))}", model=self.model) from None
        except ValueError as e:  # a body that is not JSON (a proxy's HTML page, ...)
            raise LLMServerError(f"{self.model}: the response is not JSON: {_short(str(e))}",
                                 model=self.model) from None
        latency = time.perf_counter() - t0
        try:
            text = resp.choices[0].message.content or ""
        except (AttributeError, IndexError, TypeError):
            raise LLMServerError(f"{self.model}: the response holds no message "
                                 f"(choices[0].message.content)", model=self.model) from None
        if not isinstance(text, str):
            raise LLMServerError(f"{self.model}: the message content is not text",
                                 model=self.model)
        usage = getattr(resp, "usage", None)
        return Completion(
            text=text, latency_s=latency, model=getattr(resp, "model", None) or self.model,
            prompt_tokens=getattr(usage, "prompt_tokens", None),
            completion_tokens=getattr(usage, "completion_tokens", None),
        )


def _short(text: str, n: int = 200) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= n else text[: n - 3] + "..."
