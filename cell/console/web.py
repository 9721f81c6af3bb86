"""Serving the console: its static files at /, after every API route.

The console is plain HTML, CSS and ES modules shipped inside the package, so the service
that runs the cell serves its own operator page and nothing is fetched from the internet.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import FastAPI
from fastapi.staticfiles import StaticFiles

STATIC_DIR = Path(__file__).resolve().parent / "static"


def mount_console(app: FastAPI) -> None:
    if not (STATIC_DIR / "index.html").is_file():
        raise FileNotFoundError(f"console files missing: {STATIC_DIR / 'index.html'}")
    app.mount("/", StaticFiles(directory=STATIC_DIR, html=True), name="console")
