"""The HTTP client: :class:`TerrainClient`.

Standard library only (``http.client``) plus numpy, so that it runs in a DCC tool's embedded
interpreter. Every route the client calls is a pure query (the POSTs too: heights, place,
profile and raycast compute answers and change nothing on the server), so every call is
idempotent and is retried on connection errors.
"""
from __future__ import annotations

import http.client
import json
import os
import re
import socket
import threading
import time
import urllib.parse
import weakref
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .errors import (
    BodyTooLarge,
    ConnectionFailed,
    ProtocolError,
    RequestTimeout,
    TerrainError,
    TooManyPoints,
    error_from_response,
)

__all__ = ["TerrainClient", "DEFAULT_URL", "DEFAULT_CHUNK"]

DEFAULT_URL = "http://127.0.0.1:8080"
#: Points per request when no ``max_points`` is given (the server's default limit is 1,000,000).
DEFAULT_CHUNK = 250_000

PointsLike = Union[np.ndarray, Sequence[Sequence[float]], Iterable[Sequence[float]]]
Json = Any

_USER_AGENT = "terrain-client-python/0.1"
# "2500 points is more than the 1000 allowed in one request (--max-points)"
_LIMIT_RE = re.compile(r"more than (?:the )?(\d+)")
# socket.timeout is TimeoutError only from Python 3.10 on (DCC tools embed older ones)
_TIMEOUTS = (TimeoutError, socket.timeout)


class _ConnectError(Exception):
    """Internal: connecting failed (always safe to retry)."""

    def __init__(self, cause: BaseException) -> None:
        super().__init__(str(cause))
        self.cause = cause


class _Conn:
    """One thread's keep-alive connection."""

    __slots__ = ("http", "pid", "used", "__weakref__")

    def __init__(self, conn: http.client.HTTPConnection) -> None:
        self.http = conn
        self.pid = os.getpid()
        self.used = 0  # answers read on the current socket


class TerrainClient:
    """A client of one terrain-server.

    ``url`` is the server's base URL (``http://host:port``, optionally with a path prefix;
    ``https`` works too). ``timeout`` (seconds) bounds connecting and each socket read or write.
    ``retries`` is how many times a call is tried again after a connection error (refused,
    reset, connect timeout), with a backoff of ``backoff`` seconds doubling each time; a
    keep-alive connection the server closed while idle is reopened at once without using up a
    retry. ``max_points`` caps the points sent in one request (default: 250,000, lowered
    automatically to the server's ``--max-points`` the first time it answers 413).

    One client may be shared by threads: each thread gets its own persistent connection.
    """

    def __init__(
        self,
        url: str = DEFAULT_URL,
        timeout: float = 30.0,
        retries: int = 2,
        max_points: Optional[int] = None,
        *,
        backoff: float = 0.05,
    ) -> None:
        parts = urllib.parse.urlsplit(url)
        if parts.scheme not in ("http", "https") or not parts.hostname:
            raise ValueError(f"server URL must be http://HOST[:PORT][/PREFIX], got {url!r}")
        if retries < 0:
            raise ValueError("retries must be >= 0")
        if max_points is not None and max_points < 1:
            raise ValueError("max_points must be >= 1")
        self.url: str = url.rstrip("/")
        self.timeout: float = timeout
        self.retries: int = retries
        self.backoff: float = backoff
        self._https = parts.scheme == "https"
        self._host: str = parts.hostname
        self._port: Optional[int] = parts.port
        self._prefix: str = parts.path.rstrip("/")
        self._chunk: int = int(max_points) if max_points is not None else DEFAULT_CHUNK
        self._local = threading.local()
        self._lock = threading.Lock()
        self._all: "weakref.WeakSet[_Conn]" = weakref.WeakSet()  # every thread's, while it lives

    # ------------------------------------------------------------------ public API

    @property
    def max_points(self) -> int:
        """Points sent in one request now (the given cap, or what the server's 413s taught)."""
        return self._chunk

    def terrains(self) -> List[Dict[str, Json]]:
        """Metadata of every terrain the server has (``GET /v1/terrains``)."""
        return list(_field(self._get_json("/v1/terrains"), "terrains", list))

    def terrain(self, terrain: str) -> Dict[str, Json]:
        """One terrain's metadata: size, bounds, height range, tiles, geo."""
        return dict(_object(self._get_json(self._terrain_path(terrain))))

    def height(self, terrain: str, x: float, z: float) -> float:
        """The height at local (x, z).

        Raises :class:`~terrain_client.OutOfBounds` or :class:`~terrain_client.NoData` (both
        :class:`~terrain_client.NoHeight`) where there is none.
        """
        query = urllib.parse.urlencode({"x": _num(x), "z": _num(z)})
        return float(_field(self._get_json(f"{self._terrain_path(terrain)}/height?{query}"), "height", float))

    def height_at(self, terrain: str, *, lat: float, lon: float) -> float:
        """The height at a WGS84 lat/lon (geo-referenced terrains only)."""
        query = urllib.parse.urlencode({"lat": _num(lat), "lon": _num(lon)})
        return float(_field(self._get_json(f"{self._terrain_path(terrain)}/height?{query}"), "height", float))

    def heights(self, terrain: str, points: PointsLike, *, lat_lon: bool = False) -> np.ndarray:
        """Heights of many points, in order, as a float64 array with NaN where there is none.

        ``points`` is an (N, 2) array or a list of pairs: (x, z), or (lat, lon) with
        ``lat_lon=True``. Local points go over the binary protocol (little-endian float64);
        lat/lon ones as JSON (a non-finite lat/lon gives NaN without being sent). Batches
        larger than :attr:`max_points` are split into several requests.
        """
        pts = _as_points(points)
        n = pts.shape[0]
        out = np.empty(n, dtype=np.float64)
        path = f"{self._terrain_path(terrain)}/heights"
        send = self._heights_latlon if lat_lon else self._heights_binary
        i = 0
        while i < n:
            chunk = self._chunk
            j = min(n, i + chunk)
            try:
                out[i:j] = send(path, pts[i:j])
            except (TooManyPoints, BodyTooLarge) as e:
                self._shrink(j - i, e)
                continue
            i = j
        return out

    def place(self, terrain: str, objects: Sequence[Mapping[str, Json]]) -> List[Dict[str, Json]]:
        """Put objects on the ground; one placement dict per object, in order.

        Each object is a dict as in the API (``id``, ``x``, ``z`` or ``lat``/``lon``,
        ``offset``, ``align``, ``radius``, ``max_slope_deg``); each answer has ``ok`` and either
        ``position``/``normal``/``slope_deg``/``rotation`` or a ``reason``.
        """
        return self._batch_json(f"{self._terrain_path(terrain)}/place", "objects", "placements", objects)

    def raycast(self, terrain: str, rays: Sequence[Mapping[str, Json]]) -> List[Dict[str, Json]]:
        """First hits of rays (``origin``, ``direction``, optional ``max_distance``) with the mesh.

        One dict per ray, in order: ``{"hit": False}`` or ``hit``/``position``/``distance``/``normal``.
        """
        return self._batch_json(f"{self._terrain_path(terrain)}/raycast", "rays", "hits", rays)

    def profile(
        self,
        terrain: str,
        path: PointsLike,
        *,
        spacing: Optional[float] = None,
        samples: Optional[int] = None,
        exact: Optional[bool] = None,
        lat_lon: bool = False,
    ) -> List[Dict[str, Json]]:
        """Heights along a polyline: a list of ``{"x", "z", "distance", "height", "kind"}``.

        ``path`` is a list of (x, z) pairs or an (N, 2) array, or (lat, lon) pairs with
        ``lat_lon=True`` (sampled along geodesics; a list of ``{"lat", "lon"}`` dicts works too).
        Give ``spacing`` (world units) or ``samples``; ``exact=True`` adds the cell-edge
        crossings. ``height`` is None where there is none.
        """
        seq: Any = path if isinstance(path, np.ndarray) else list(path)
        body_path: List[Json]
        if not isinstance(seq, np.ndarray) and seq and isinstance(seq[0], Mapping):
            body_path = [dict(p) for p in seq]
        else:
            pts = _as_points(seq)
            if lat_lon:
                body_path = [{"lat": a, "lon": b} for a, b in pts.tolist()]
            else:
                body_path = pts.tolist()
        body: Dict[str, Json] = {"path": body_path}
        if spacing is not None:
            body["spacing"] = spacing
        if samples is not None:
            body["samples"] = samples
        if exact is not None:
            body["exact"] = exact
        return list(_field(self._post_json(f"{self._terrain_path(terrain)}/profile", body), "samples", list))

    def ready(self) -> bool:
        """Whether the server answers ``/readyz`` with 200 (terrains loaded)."""
        status, _, _, _ = self._request("GET", "/readyz")
        return status == 200

    def close(self) -> None:
        """Close every connection this client opened (call it when no thread uses it any more)."""
        with self._lock:
            conns, self._all = list(self._all), weakref.WeakSet()
        for c in conns:
            c.http.close()
        self._local = threading.local()

    def __enter__(self) -> "TerrainClient":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"TerrainClient({self.url!r}, timeout={self.timeout}, retries={self.retries})"

    # ------------------------------------------------------------------ batches

    def _heights_binary(self, path: str, pts: np.ndarray) -> np.ndarray:
        body = np.ascontiguousarray(pts, dtype="<f8").tobytes()
        data = self._call("POST", path, body, "application/octet-stream", expect="application/octet-stream")
        if len(data) != 8 * pts.shape[0]:
            raise ProtocolError(f"expected {pts.shape[0]} float64 heights ({8 * pts.shape[0]} bytes), got {len(data)} bytes")
        return np.frombuffer(data, dtype="<f8")

    def _heights_latlon(self, path: str, pts: np.ndarray) -> np.ndarray:
        res = np.full(pts.shape[0], np.nan)
        ok = np.isfinite(pts).all(axis=1)
        sent = pts[ok]
        if sent.shape[0] == 0:
            return res
        body = {"points": [{"lat": a, "lon": b} for a, b in sent.tolist()]}
        got = _field(self._post_json(path, body), "heights", list)
        if len(got) != sent.shape[0]:
            raise ProtocolError(f"expected {sent.shape[0]} heights, got {len(got)}")
        if not all(h is None or isinstance(h, (int, float)) and not isinstance(h, bool) for h in got):
            raise ProtocolError('"heights" in the server\'s answer holds something other than numbers and nulls')
        res[ok] = np.array([np.nan if h is None else h for h in got], dtype=np.float64)
        return res

    def _batch_json(self, path: str, key: str, answer: str, items: Sequence[Mapping[str, Json]]) -> List[Dict[str, Json]]:
        items = list(items)
        out: List[Dict[str, Json]] = []
        i = 0
        while i < len(items):
            chunk = self._chunk
            part = items[i:i + chunk]
            try:
                got = _field(self._post_json(path, {key: part}), answer, list)
            except (TooManyPoints, BodyTooLarge) as e:
                self._shrink(len(part), e)
                continue
            if len(got) != len(part):
                raise ProtocolError(f"expected {len(part)} {answer}, got {len(got)}")
            out.extend(got)
            i += len(part)
        return out

    def _shrink(self, chunk: int, error: TerrainError) -> None:
        """Lower the chunk size after a 413 for a request of ``chunk`` items, or re-raise."""
        new = chunk // 2
        m = _LIMIT_RE.search(error.message) if isinstance(error, TooManyPoints) else None
        if m and 0 < int(m.group(1)) < chunk:
            new = int(m.group(1))
        if new < 1:
            raise error
        with self._lock:
            self._chunk = min(self._chunk, new)

    # ------------------------------------------------------------------ HTTP

    def _terrain_path(self, terrain: str) -> str:
        if not isinstance(terrain, str) or not terrain:
            raise ValueError(f"terrain must be a non-empty name, got {terrain!r}")
        return "/v1/terrains/" + urllib.parse.quote(terrain, safe="")

    def _get_json(self, path: str) -> Json:
        return _parse_json(self._call("GET", path))

    def _post_json(self, path: str, payload: Json) -> Json:
        try:
            body = json.dumps(payload, allow_nan=False, default=_json_default, separators=(",", ":")).encode()
        except ValueError as e:
            raise ValueError(f"cannot send this request as JSON (NaN or infinity in it?): {e}") from None
        return _parse_json(self._call("POST", path, body, "application/json"))

    def _call(self, method: str, path: str, body: Optional[bytes] = None, content_type: Optional[str] = None,
              expect: Optional[str] = None) -> bytes:
        """The body of a successful answer (of media type ``expect`` when given), else raises."""
        status, reason, data, answer_type = self._request(method, path, body, content_type)
        if status >= 400:
            raise error_from_response(status, data, reason)
        if expect is not None and answer_type.split(";", 1)[0].strip().lower() != expect:
            raise ProtocolError(f"expected a {expect} answer, got Content-Type {answer_type or 'none'!r}")
        return data

    def _conn(self) -> _Conn:
        c: Optional[_Conn] = getattr(self._local, "conn", None)
        if c is not None and c.pid != os.getpid():  # inherited across fork: never share a socket
            c = None
        if c is None:
            cls = http.client.HTTPSConnection if self._https else http.client.HTTPConnection
            c = _Conn(cls(self._host, self._port, timeout=self.timeout))
            # the thread's local storage holds the only strong reference: when the thread ends
            # (or a forked child replaces it) the connection is freed and its socket closed
            weakref.finalize(c, c.http.close)
            self._local.conn = c
            with self._lock:
                self._all.add(c)
        return c

    def _drop(self, c: _Conn) -> None:
        c.http.close()  # the next request reconnects
        c.used = 0

    def _request(self, method: str, path: str, body: Optional[bytes] = None,
                 content_type: Optional[str] = None) -> Tuple[int, str, bytes, str]:
        """One HTTP exchange with retries; (status, reason, body, Content-Type). Every route is idempotent."""
        headers = {"User-Agent": _USER_AGENT, "Accept": "application/json, application/octet-stream"}
        if content_type:
            headers["Content-Type"] = content_type
        target = self._prefix + path
        attempt = 0
        reopened = False
        while True:
            c = self._conn()
            reused = c.http.sock is not None and c.used > 0
            try:
                if c.http.sock is None:
                    try:
                        c.http.connect()
                    except OSError as e:
                        raise _ConnectError(e) from e
                c.http.request(method, target, body=body, headers=headers)
                resp = c.http.getresponse()
                data = resp.read()
                c.used += 1
                if resp.will_close:
                    self._drop(c)
                return resp.status, resp.reason, data, resp.getheader("Content-Type", "")
            except _ConnectError as e:
                self._drop(c)
                cause: BaseException = e.cause
            except _TIMEOUTS as e:  # the server took too long to answer: not retried
                self._drop(c)
                raise RequestTimeout(f"{method} {self.url}{path}: no answer within {self.timeout} s",
                                     self.url, attempt + 1) from e
            except (OSError, http.client.HTTPException) as e:
                self._drop(c)
                if reused and not reopened:  # a keep-alive connection closed by the server
                    reopened = True
                    continue
                cause = e
            except BaseException:
                self._drop(c)  # e.g. KeyboardInterrupt mid-request: never reuse a half-used socket
                raise
            if attempt >= self.retries:
                raise ConnectionFailed(f"{method} {self.url}{path}: {_describe(cause)} "
                                       f"(after {attempt + 1} attempt{'s' if attempt else ''})",
                                       self.url, attempt + 1) from cause
            time.sleep(min(self.backoff * (2 ** attempt), 2.0))
            attempt += 1


# ---------------------------------------------------------------------- helpers

def _as_points(points: PointsLike) -> np.ndarray:
    """An (N, 2) C-contiguous float64 array from an array or a sequence of pairs."""
    if not isinstance(points, np.ndarray) and not hasattr(points, "__len__"):
        points = list(points)
    arr = np.asarray(points, dtype=np.float64)
    if arr.size == 0:
        return np.empty((0, 2), dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"points must be N pairs (an N x 2 array), got shape {arr.shape}")
    return np.ascontiguousarray(arr)


def _num(v: float) -> str:
    """A coordinate for a query string (round-trip exact)."""
    return repr(float(v))


def _json_default(o: object) -> Json:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, (set, frozenset)):
        return list(o)
    raise TypeError(f"{type(o).__name__} is not JSON serializable")


def _object(answer: Json) -> Dict[str, Json]:
    """The answer if it is a JSON object, else :class:`ProtocolError`."""
    if not isinstance(answer, dict):
        raise ProtocolError(f"the server's answer is not a JSON object: {json.dumps(answer)[:200]}")
    return answer


def _field(answer: Json, name: str, kind: type) -> Any:
    """``answer[name]`` if it is a ``kind`` (float: any number), else :class:`ProtocolError`
    naming the field."""
    value = _object(answer).get(name)
    kinds = (int, float) if kind is float else kind
    if not isinstance(value, kinds) or isinstance(value, bool):
        what = {float: "a number", list: "a list", dict: "an object"}.get(kind, kind.__name__)
        got = "missing" if name not in answer else f"{json.dumps(value)[:100]}, not {what}"
        raise ProtocolError(f'"{name}" in the server\'s answer is {got}')
    return value


def _parse_json(data: bytes) -> Json:
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise ProtocolError(f"the server's answer is not JSON: {data[:200]!r}") from e


def _describe(e: BaseException) -> str:
    if isinstance(e, ConnectionRefusedError):
        return "connection refused (is terrain-server running there?)"
    if isinstance(e, socket.gaierror):
        return f"cannot resolve host ({e})"
    if isinstance(e, _TIMEOUTS):
        return "timed out connecting"
    return f"{type(e).__name__}: {e}" if str(e) else type(e).__name__
