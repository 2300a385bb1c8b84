"""YAML loading that remembers where every value came from.

PyYAML's composer keeps the position of every node; we build plain Python data from
the node tree ourselves and record the 1-based line of each mapping key and sequence
item under its path, so that validation can say ``FILE:LINE: field: problem``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from fossen_cli.errors import VehicleFileError

__all__ = ["Located", "load_located", "dotted"]

PathT = tuple  # tuple of str keys and int indices


def dotted(path: PathT) -> str:
    """``('states', 2, 'name')`` → ``states[2].name``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


@dataclass
class Located:
    """Data of one YAML document plus the line of every path in it."""

    file: str
    data: Any
    lines: dict = field(default_factory=dict)

    def line(self, path: PathT) -> int | None:
        """Line of ``path``, or of its nearest ancestor that has one."""
        path = tuple(path)
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return self.lines.get((), None)

    def error(self, path: PathT, message: str) -> VehicleFileError:
        """An error at ``path`` (to be raised by the caller)."""
        return VehicleFileError(self.file, self.line(path), dotted(path), message)


def _convert(loader: yaml.SafeLoader, node: yaml.Node, path: PathT, loc: Located) -> Any:
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        out: dict = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, (str, int, float, bool)):
                raise VehicleFileError(
                    loc.file, key_node.start_mark.line + 1, dotted(path), "keys must be plain names"
                )
            key = str(key)
            if key in out:
                raise VehicleFileError(
                    loc.file,
                    key_node.start_mark.line + 1,
                    dotted(path + (key,)),
                    "duplicate key (YAML would silently keep only the last one)",
                )
            loc.lines[path + (key,)] = key_node.start_mark.line + 1
            out[key] = _convert(loader, value_node, path + (key,), loc)
        return out
    if isinstance(node, yaml.SequenceNode):
        items = []
        for i, item in enumerate(node.value):
            loc.lines[path + (i,)] = item.start_mark.line + 1
            items.append(_convert(loader, item, path + (i,), loc))
        return items
    return loader.construct_object(node, deep=True)


def load_located(path: Path, shown_as: str | None = None) -> Located:
    """Read one YAML document from ``path`` with line numbers.

    Raises
    ------
    VehicleFileError
        On unreadable files, YAML syntax errors, several documents in one file.
    """
    name = shown_as or str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise VehicleFileError(name, None, "", f"cannot read file ({exc.__class__.__name__})") from None
    loc = Located(name, None)
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise VehicleFileError(name, 1, "", "file is empty")
        loc.lines[()] = node.start_mark.line + 1
        loc.data = _convert(loader, node, (), loc)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = exc.problem or exc.context or "syntax error"
        raise VehicleFileError(name, line, "", f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as exc:
        raise VehicleFileError(name, None, "", f"YAML error: {exc}") from None
    finally:
        loader.dispose()
    return loc
