"""All-or-nothing file writes, for every file the package writes (campaign records and
manifests, plots, NPZ, KML/GeoJSON, saved missions): the content goes to a temporary beside the
target, is flushed to disk (fsync) and renamed over the target, so that an interrupted or failed
write leaves the previous file (or none) and no temporary."""

from __future__ import annotations

import os
import re
from typing import Callable

_TEMPORARY = re.compile(r"^\..+\.\d+\.tmp$")  # write_atomic's ".<name>.<pid>.tmp"


def write_atomic(path: str, write: Callable[[str], None]) -> None:
    """Calls ``write(temporary)``, then puts the temporary in place of `path`; on any failure
    the temporary is removed and `path` is untouched."""
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + f".{os.getpid()}.tmp")
    try:
        write(tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_text(path: str, text: str) -> None:
    """`text` into `path` (UTF-8), all or nothing (write_atomic)."""
    def write(p: str) -> None:
        with open(p, "w", encoding="utf-8") as f:
            f.write(text)
    write_atomic(path, write)


def remove_temporaries(folder: str) -> None:
    """Removes write_atomic's temporaries from `folder`: what a process killed in mid-write (a
    signal it cannot handle, such as SIGKILL) left there. Call it only where no other process
    is writing (a campaign folder is one campaign's at a time)."""
    for name in os.listdir(folder):
        if _TEMPORARY.match(name):
            os.remove(os.path.join(folder, name))
