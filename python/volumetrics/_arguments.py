"""Python keyword arguments as the command line's flags, for the CLI's own parser to read.

``flag_name=value`` is ``--flag-name=value`` (a one-letter name is ``-x value``); ``True`` is the bare
flag, ``False`` and ``None`` leave it out; a list or tuple is one value joined by the flag's delimiter
where it has one (``at=(10, 20)`` is ``--at=10,20``), else the flag repeated (``scale=[...]``); a dict
is the flag repeated with ``KEY=VALUE`` (``scale={"Price": "log"}`` is ``--scale=Price=log``,
``range={"Day": ("2020", "2021")}`` is ``--range=Day=2020,2021``). ``mapping`` is ``--map`` per
feature (``None`` unmaps it) or, given as a path, ``--mapping``.
"""
import functools
import os

from . import _core


@functools.lru_cache(maxsize=None)
def _delimiters(command):
    """Per flag name as Python writes it (width, colour_map), the delimiter of its values ("" none)."""
    out = {}
    for longs, shorts, _takes_value, delimiter in _core._flags(command):
        for n in list(longs) + list(shorts):
            out[n.replace("-", "_")] = delimiter
    return out


def _text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # the shortest text that reads back as the same number
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    return str(value)


def _joined(value):
    return ",".join(_text(v) for v in value) if isinstance(value, (list, tuple)) else _text(value)


def _flag(name):
    return ("-" + name) if len(name) == 1 else ("--" + name.replace("_", "-"))


def arguments(command, options, mapping=None):
    """The command line (a list of words, without the program and command) for these options."""
    delimiters = _delimiters(command)
    words = []
    if mapping is not None:
        if isinstance(mapping, (str, os.PathLike)):
            words.append("--mapping=" + os.fspath(mapping))
        elif isinstance(mapping, dict):
            words += ["--map=" + f"{feature}={'none' if dim is None else _text(dim)}" for feature, dim in mapping.items()]
        else:
            raise TypeError(f"mapping: expected a dict of feature: dimension or a mapping file's path, got {type(mapping).__name__}")
    for name, value in options.items():
        if value is None or value is False:
            continue
        flag = _flag(name)
        if value is True:
            words.append(flag)
            continue
        if isinstance(value, dict):
            values = [f"{_text(k)}={_joined(v)}" for k, v in value.items()]
        elif isinstance(value, (list, tuple)):
            delimiter = delimiters.get(name, "")
            values = [delimiter.join(_text(v) for v in value)] if delimiter else [_text(v) for v in value]
        else:
            values = [_text(value)]
        for v in values:
            words += [flag, v] if len(name) == 1 else [f"{flag}={v}"]
    return words
