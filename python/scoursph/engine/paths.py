"""Checks of the directories a run writes to, made before the scene is built, so an output
directory that cannot be one fails as a config error naming the flag instead of as a traceback
after the particles are made."""
from __future__ import annotations

import os
from pathlib import Path

from ..errors import ConfigError


def _nearest_existing(path: Path) -> Path:
    """``path`` or its closest ancestor that exists (the directory a mkdir -p would start in)."""
    p = path
    while not os.path.lexists(p) and p != p.parent:
        p = p.parent
    return p


def check_output_dir(path: str | os.PathLike, key: str = "--out") -> None:
    """Refuse an output directory that exists as something else than a directory, lies under
    a file, lies on a file system without storage (/proc, /sys: statvfs reports no blocks) or
    under a directory this process cannot write to; ConfigError naming ``key``."""
    path = Path(path)
    base = _nearest_existing(path.absolute())
    if base != path.absolute() and not base.is_dir():
        raise ConfigError(f"{key}: {path} lies under {base}, which is a file, not a directory")
    if not base.is_dir():
        raise ConfigError(f"{key}: {path} exists and is not a directory")
    try:
        blocks = os.statvfs(base).f_blocks
    except OSError as e:
        raise ConfigError(f"{key}: {path}: {e.strerror}") from None
    if blocks == 0:
        raise ConfigError(f"{key}: {path} lies on a kernel file system without storage (like /proc or /sys), "
                          f"which holds no output")
    if not os.access(base, os.W_OK | os.X_OK):
        raise ConfigError(f"{key}: {path}: cannot create files in {base} (permission denied)")
