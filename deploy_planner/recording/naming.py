"""Bag file names: ``bags/<UTC stamp>_<manifest id>.mcap``."""
from __future__ import annotations

import re
from datetime import datetime, timezone
from pathlib import Path
from typing import Optional, Union

_UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")


def bag_path(manifest_id: str, when: Optional[datetime] = None,
             directory: Union[str, Path] = "bags") -> Path:
    """``<directory>/<YYYYmmddTHHMMSSZ>_<manifest id>.mcap``.

    The stamp is UTC (``when`` or now; a naive ``when`` is taken as UTC). The
    id is reduced to ``[A-Za-z0-9._-]`` (other runs become ``_``), at most 64
    characters, so any manifest id gives a portable file name.
    """
    when = datetime.now(timezone.utc) if when is None else when
    if when.tzinfo is None:
        when = when.replace(tzinfo=timezone.utc)
    stamp = when.astimezone(timezone.utc).strftime("%Y%m%dT%H%M%SZ")
    safe = _UNSAFE.sub("_", manifest_id).strip("._")[:64] or "manifest"
    return Path(directory) / f"{stamp}_{safe}.mcap"
