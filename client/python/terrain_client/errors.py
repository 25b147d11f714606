"""Exceptions raised by :class:`terrain_client.TerrainClient`.

Everything the client raises on purpose derives from :class:`TerrainClientError`:

- :class:`TerrainError`: the server answered with an error (``.code``, ``.message``, ``.status``
  come from its ``{"error": {"code", "message"}}`` body); a few codes have subclasses.
- :class:`ConnectionFailed`: no answer at all (refused, reset, timed out) after the retries.
- :class:`ProtocolError`: an answer that is not what the API promises.
"""
from __future__ import annotations

from typing import Dict, Optional, Type

__all__ = [
    "TerrainClientError",
    "TerrainError",
    "InvalidRequest",
    "UnknownTerrain",
    "NoHeight",
    "OutOfBounds",
    "NoData",
    "TooManyPoints",
    "BodyTooLarge",
    "ConnectionFailed",
    "RequestTimeout",
    "ProtocolError",
    "error_from_response",
]


class TerrainClientError(Exception):
    """Base of every error this package raises."""


class TerrainError(TerrainClientError):
    """An error answer from the server.

    ``code`` is the server's snake_case code (``unknown_terrain``, ``invalid_parameter``, ...),
    or ``http_<status>`` when the body was not the API's error object (e.g. a proxy's page).
    """

    def __init__(self, code: str, message: str, status: int) -> None:
        super().__init__(f"{code} (HTTP {status}): {message}")
        self.code: str = code
        self.message: str = message
        self.status: int = status


class InvalidRequest(TerrainError):
    """400: ``invalid_json``, ``invalid_parameter`` or ``missing_parameter``."""


class UnknownTerrain(TerrainError):
    """404 ``unknown_terrain``: the server has no terrain of that name."""


class NoHeight(TerrainError):
    """404 on a single-point query: the point has no height (see the two subclasses)."""


class OutOfBounds(NoHeight):
    """404 ``out_of_bounds``: the point is outside the terrain."""


class NoData(NoHeight):
    """404 ``no_data``: the point lies on a hole (a no-data sample or a missing tile)."""


class TooManyPoints(TerrainError):
    """413 ``too_many_points``: more points than the server's ``--max-points``."""


class BodyTooLarge(TerrainError):
    """413 ``body_too_large``: a body past the server's ``--max-body-mb``; also any 413 whose body
    is not the API's error (code ``http_413``: a proxy's own limit, e.g. nginx's HTML page)."""


class ConnectionFailed(TerrainClientError):
    """The server could not be reached, or the connection broke, after all retries."""

    def __init__(self, message: str, url: str, attempts: int) -> None:
        super().__init__(message)
        self.url: str = url
        self.attempts: int = attempts


class RequestTimeout(ConnectionFailed):
    """The server accepted the request but did not answer within the client's timeout.

    Not retried. The timeout bounds each socket operation (connecting, each read or write), not
    a whole call.
    """


class ProtocolError(TerrainClientError):
    """The server's answer does not follow the API (wrong length or type, not JSON, a field missing...)."""


_BY_CODE: Dict[str, Type[TerrainError]] = {
    "invalid_json": InvalidRequest,
    "invalid_parameter": InvalidRequest,
    "missing_parameter": InvalidRequest,
    "unknown_terrain": UnknownTerrain,
    "out_of_bounds": OutOfBounds,
    "no_data": NoData,
    "too_many_points": TooManyPoints,
    "body_too_large": BodyTooLarge,
}


def error_from_response(status: int, body: bytes, reason: Optional[str] = None) -> TerrainError:
    """The exception for an error answer (``status`` >= 400) with that body."""
    import json

    code: Optional[str] = None
    message: Optional[str] = None
    try:
        err = json.loads(body.decode("utf-8"))["error"]
        if isinstance(err.get("code"), str):
            code = err["code"]
            message = str(err.get("message", ""))
    except (ValueError, KeyError, TypeError, AttributeError, UnicodeDecodeError):
        pass
    if code is None:
        text = body.decode("utf-8", "replace").strip()
        message = (text[:500] if text else (reason or "no error message"))
        code = f"http_{status}"
        if status == 413:  # a proxy's body limit: the client splits the batch as for the server's
            return BodyTooLarge(code, message, status)
    cls = _BY_CODE.get(code, TerrainError)
    return cls(code, message or "", status)
