"""A small TOML writer for mission dictionaries (the mission-file schema as nested dicts).

Only what mission files use: tables, arrays of tables, strings, booleans, numbers, offset
date-times (written as ISO 8601 strings) and arrays of them. The text goes through the same loader and validation as a file
(``load_mission_string``), so a dict mission gets exactly the file's checks and messages.
"""

from __future__ import annotations

import datetime
import json
import math
import numbers
import re
from typing import Any, List, Mapping, Sequence

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k: Any) -> str:
    if not isinstance(k, str):
        raise TypeError(f"mission dict keys must be strings, got {k!r}")
    return k if _BARE.match(k) else json.dumps(k, ensure_ascii=False)


def _is_table(v: Any) -> bool:
    return isinstance(v, Mapping)


def _is_table_array(v: Any) -> bool:
    return (isinstance(v, Sequence) and not isinstance(v, (str, bytes)) and len(v) > 0
            and all(_is_table(x) for x in v))


def _value(v: Any, path: str) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        f = float(v)
        if math.isnan(f):
            return "nan"
        if math.isinf(f):
            return "inf" if f > 0 else "-inf"
        return repr(f)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, datetime.datetime):  # e.g. launch.epoch_utc read back by tomllib
        if v.tzinfo is None:
            raise TypeError(f"{path}: a date-time needs a time zone (as the mission file does)")
        return json.dumps(v.isoformat(), ensure_ascii=False)
    if isinstance(v, Mapping):  # a table inside an array: inline
        return "{ " + ", ".join(f"{_key(k)} = {_value(x, path + '.' + str(k))}" for k, x in v.items()) + " }"
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # numpy arrays and scalars
        return _value(v.tolist(), path)
    if isinstance(v, Sequence) and not isinstance(v, (bytes, bytearray)):
        return "[" + ", ".join(_value(x, path) for x in v) + "]"
    raise TypeError(f"{path}: cannot write {type(v).__name__} value {v!r} to a mission file")


def _write_table(lines: List[str], table: Mapping[str, Any], path: str, header: str) -> None:
    scalars = [(k, v) for k, v in table.items() if not _is_table(v) and not _is_table_array(v)]
    subtables = [(k, v) for k, v in table.items() if _is_table(v)]
    arrays = [(k, v) for k, v in table.items() if _is_table_array(v)]
    if header:
        lines.append("")
        lines.append(header)
    for k, v in scalars:
        if v is None:
            continue  # None = leave the key out (use the default)
        lines.append(f"{_key(k)} = {_value(v, (path + '.' if path else '') + k)}")
    for k, v in subtables:
        sub = f"{path}.{_key(k)}" if path else _key(k)
        _write_table(lines, v, sub, f"[{sub}]")
    for k, v in arrays:
        sub = f"{path}.{_key(k)}" if path else _key(k)
        for element in v:
            _write_table(lines, element, sub, f"[[{sub}]]")


def dumps(mission: Mapping[str, Any]) -> str:
    """TOML text of a mission dictionary (keys and units as in a mission file).

    ``None`` values are left out, so the loader applies its default. Raises TypeError for a
    value TOML cannot hold.
    """
    if not isinstance(mission, Mapping):
        raise TypeError(f"a mission dict must be a mapping, got {type(mission).__name__}")
    lines: List[str] = []
    _write_table(lines, mission, "", "")
    return "\n".join(lines).lstrip("\n") + "\n"
