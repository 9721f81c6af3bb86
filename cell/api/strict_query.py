"""Unknown query parameters are refused, as the OpenAPI declares them.

FastAPI ignores a query parameter a route does not declare, so `GET /jobs?limt=5` would
answer the first page as if nothing were wrong. The client's typo gets a 422 naming it.
"""

from __future__ import annotations

from fastapi.dependencies.models import Dependant
from fastapi.exceptions import RequestValidationError
from fastapi.routing import APIRoute
from starlette.requests import HTTPConnection


def _names(dependant: Dependant) -> frozenset[str]:
    names = {param.alias for param in dependant.query_params}
    for sub in dependant.dependencies:
        names |= _names(sub)
    return frozenset(names)


async def reject_unknown_query(connection: HTTPConnection) -> None:
    route = connection.scope.get("route")
    if not isinstance(route, APIRoute):
        return
    unknown = sorted(set(connection.query_params) - _names(route.dependant))
    if unknown:
        problem = {"msg": "unknown query parameter", "type": "extra_forbidden"}
        raise RequestValidationError([{**problem, "loc": ("query", name)} for name in unknown])
