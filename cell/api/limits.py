"""Request body size limit: 413 with a clear JSON body, for declared and chunked bodies.

Starlette's own limit answers a declared Content-Length over the limit with plain text,
whatever the app says; this one answers JSON either way. A body announced too large is
refused before the app runs; a chunked one as soon as the bytes read pass the limit
(raised as an HTTPException inside the app, so FastAPI's body reading lets it through).
"""

from __future__ import annotations

from typing import Any

from fastapi import HTTPException
from starlette.datastructures import Headers
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send


def too_large(limit: int) -> dict[str, Any]:
    return {
        "error": "body_too_large",
        "detail": f"the request body is larger than {limit} bytes (api.max_body_bytes)",
        "limit_bytes": limit,
    }


class BodyTooLarge(HTTPException):
    def __init__(self, limit: int) -> None:
        super().__init__(status_code=413, detail=too_large(limit))


def _declared_length(scope: Scope) -> int | None:
    value = Headers(scope=scope).get("content-length")
    try:
        return None if value is None else int(value)
    except ValueError:
        return None


class BodyLimitMiddleware:
    def __init__(self, app: ASGIApp, limit: int) -> None:
        self.app = app
        self.limit = limit

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = _declared_length(scope)
        if declared is not None and declared > self.limit:
            await JSONResponse(too_large(self.limit), status_code=413)(scope, receive, send)
            return
        received = 0
        started = False

        async def limited_receive() -> Message:
            nonlocal received
            message = await receive()
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > self.limit:
                    raise BodyTooLarge(self.limit)
            return message

        async def tracking_send(message: Message) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, limited_receive, tracking_send)
        except BodyTooLarge:
            # Read outside the exception handlers (nothing in FastAPI does): answer here.
            if started:
                raise
            await JSONResponse(too_large(self.limit), status_code=413)(scope, receive, send)
