"""The bundled smart home (the paper's section 4.1) and its TRUST-NAV dataset."""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def bundled_map_path() -> Path:
    return Path(str(files(__name__) / "smart_home.json"))


def bundled_dataset_path() -> Path:
    return Path(str(files(__name__) / "trust_nav.json"))
