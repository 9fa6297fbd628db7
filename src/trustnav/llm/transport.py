"""The OpenAI SDK client, minus the retries of errors that will not change.

The SDK retries 408, 409, 429 and every 5xx with backoff. Some servers answer a request they
cannot serve (a response format they do not know, a prompt longer than their context) with a
500 whose body says so; retrying it only costs time. Errors the SDK already does not retry
(other 4xx) stay that way.
"""

from __future__ import annotations

import logging

import httpx2
from openai import AsyncOpenAI

log = logging.getLogger(__name__)

INVALID_REQUEST_MARKERS: tuple[str, ...] = (
    "input should be",  # pydantic's validation message (llama-cpp-python's server)
    "validation error",
    "extra inputs are not permitted",
    "field required",
    "unrecognized request argument",
    "invalid_request_error",
    "not supported",
    "unsupported",
    "context window",
    "context length",
    "maximum context",
)
"""Words in an error body that mean the request itself was refused, whatever its status code."""


def says_request_invalid(body: str) -> bool:
    lowered = body.lower()
    return any(marker in lowered for marker in INVALID_REQUEST_MARKERS)


class SteadyOpenAI(AsyncOpenAI):
    """AsyncOpenAI that does not retry a 5xx whose body says the request itself was invalid."""

    def _should_retry(self, response: httpx2.Response) -> bool:
        if response.status_code >= 500:
            try:
                body = response.text
            except httpx2.ResponseNotRead:
                body = ""
            if says_request_invalid(body):
                log.debug("not retrying %d: the request itself was refused", response.status_code)
                return False
        return super()._should_retry(response)
