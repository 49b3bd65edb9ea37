"""Present a single-file bag as a rosbag2 bag directory (metadata.yaml + the .mcap).

``ros2 bag`` opens a single ``.mcap`` directly (its metadata comes from the
``rosbag2`` record); readers that require the directory layout, such as the
``rosbags`` library, get it from :func:`export_rosbag2_dir`.
"""
from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Union

from . import _metadata
from .reader import BagReader


def export_rosbag2_dir(mcap_path: Union[str, Path], out_dir: Union[str, Path], link: bool = True) -> Path:
    """Create ``out_dir`` holding metadata.yaml and the bag (hard link if possible, else copy).

    The bag must be finalised (use :func:`~deploy_planner.recording.reader.recover` first
    otherwise). Returns ``out_dir``.
    """
    src = Path(mcap_path)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=False)
    with BagReader(src) as bag:
        meta = bag.metadata()
        if meta is None:
            raise ValueError(f"{src} has no rosbag2 metadata record")
    target = out / src.name
    if link:
        try:
            os.link(src, target)
        except OSError:
            shutil.copy2(src, target)
    else:
        shutil.copy2(src, target)
    meta = dict(meta, relative_file_paths=[src.name])
    (out / "metadata.yaml").write_text(_metadata.dump_metadata_yaml(meta), encoding="utf-8")
    return out
