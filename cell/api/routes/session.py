"""Who am I: the holder of the presented token and its role (the console shows both)."""

from __future__ import annotations

from fastapi import APIRouter
from pydantic import BaseModel

from cell.api.auth import Viewer
from cell.api.routes.deps import Svc
from cell.settings import Role

router = APIRouter(tags=["session"])


class SessionOut(BaseModel):
    name: str
    role: Role
    default_plan: str
    """The plan the console preselects."""


@router.get("/session", response_model=SessionOut)
async def who_am_i(svc: Svc, who: Viewer) -> SessionOut:
    """The token's holder and role; 401 without a valid token."""
    return SessionOut(name=who.name, role=who.role, default_plan=svc.settings.default_plan)
