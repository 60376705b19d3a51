"""File helpers shared by every entry point: atomic writes and typed YAML loading."""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path
from typing import TypeVar

from drake_cpg.errors import InputError

T = TypeVar("T")


def atomic_write(path: str | os.PathLike, data: bytes | str) -> Path:
    """Writes `data` to `path` through a temporary file in the same folder and a rename,
    so a reader never sees a half-written file and a failure leaves the old file intact."""
    path = Path(path)
    if path.parent and not path.parent.exists():
        path.parent.mkdir(parents=True, exist_ok=True)
    payload = data.encode() if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(payload)
        # mkstemp makes the file private; give it the permissions a plain open() would.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def load_yaml_typed(path: str | os.PathLike | None, schema: type[T], *,
                    data: str | None = None, defaults: T | None = None) -> T:
    """Loads a dataclass from a YAML file (and/or a YAML string applied after it).

    Drake's `yaml_load_typed` does the typing: unknown keys and wrong types fail. Its
    exceptions are turned into one-line InputErrors naming the file.
    """
    from pydrake.common.yaml import yaml_load_typed

    value = defaults if defaults is not None else schema()
    sources = []
    if path is not None:
        p = Path(path)
        if not p.is_file():
            raise InputError(f"config file not found: {p}")
        sources.append((str(p), dict(filename=str(p))))
    if data is not None:
        sources.append(("override", dict(data=data)))
    for name, kwargs in sources:
        try:
            value = yaml_load_typed(schema=schema, defaults=value, **kwargs)
        except Exception as e:  # Drake raises RuntimeError/TypeError with multi-line text
            first = " ".join(str(e).split())
            raise InputError(f"{name}: {first}") from e
    return value


def require_finite(name: str, value: float, *, positive: bool = False,
                   nonnegative: bool = False, lo: float | None = None,
                   hi: float | None = None) -> float:
    """Checks one scalar parameter and names it in the error."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise InputError(f"{name} must be finite, got {value!r}")
    if positive and v <= 0:
        raise InputError(f"{name} must be > 0, got {v:g}")
    if nonnegative and v < 0:
        raise InputError(f"{name} must be >= 0, got {v:g}")
    if lo is not None and v < lo:
        raise InputError(f"{name} must be >= {lo:g}, got {v:g}")
    if hi is not None and v > hi:
        raise InputError(f"{name} must be <= {hi:g}, got {v:g}")
    return v
