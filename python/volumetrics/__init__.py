"""Volumetrics from Python: tables from pandas DataFrames, pictures of volume-rendered glyphs.

    import pandas as pd, volumetrics as vm
    df = pd.read_csv("birds.csv")
    picture = vm.render(df, mapping={"x": "Wingspan", "colour1": "Species"}, glyph="diamond", width=800, height=600)
    picture                      # Jupyter shows it (_repr_png_)
    picture.to_numpy()           # (600, 800, 4) uint8, RGBA
    vm.pick(df, at=(400, 300), mapping={...})   # the record drawn at a pixel, as pick --json gives it
    vm.describe(df, mapping={...})              # axes, ticks, legend, records drawn, as render --describe
    vm.info(df)                                 # a DataFrame: per column its kind, range, missing count

Every keyword argument is a flag of the command line's render (or pick) by its name
(``colour_map="viridis"`` is ``--colour-map viridis``; see ``volumetrics render --help``): the same
names, defaults, checks and messages. Bad input raises ValueError with the command line's message.
The first argument is a DataFrame, a dict of arrays, a Table, or None for the command line's sources
(``data="file.csv"``, the 2sphere generator with ``records=`` and ``seed=``).
"""
import json
import os
import tempfile

from . import _core
from ._arguments import arguments
from ._frames import table
from ._core import Picture, Table

__all__ = ["Picture", "Table", "table", "load", "render", "describe", "pick", "info"]
__version__ = "0.1.0"


def _png(self):
    """The picture's PNG bytes, as save() writes them (Jupyter shows a picture by them)."""
    with tempfile.TemporaryDirectory(prefix="volumetrics-") as folder:
        path = os.path.join(folder, "picture.png")
        self.save(path)
        with open(path, "rb") as f:
            return f.read()


Picture._repr_png_ = _png
Picture.png = _png


def _table_of(data):
    return None if data is None else table(data)


def load(data=None, **options):
    """A Table from the command line's sources: a CSV or SQLite file, a postgresql:// URI, or the
    2sphere generator (records=, seed=); kind={"COLUMN": "nominal"} overrides a column's kind."""
    return _core._load(arguments("load", dict(options, data=data)))


def render(data=None, /, mapping=None, **options):
    """The picture render draws: a Picture (to_numpy(), save(path), shown inline by Jupyter)."""
    return _core._render(_table_of(data), arguments("render", options, mapping))


def describe(data=None, /, mapping=None, **options):
    """What the picture shows, as render --describe writes it: axes and their ticks, the legend,
    the records drawn and not drawn by reason, the camera."""
    return json.loads(_core._describe(_table_of(data), arguments("render", options, mapping)))


def pick(data=None, /, mapping=None, **options):
    """What pick --json prints: the record at a pixel (at=(PX, PY)), or where a record is seen
    (record=N), with its values."""
    return json.loads(_core._pick(_table_of(data), arguments("pick", options, mapping)))


def info(data):
    """Per column what volumetrics info prints, as a pandas DataFrame: name, kind, min, max
    (seconds since 1970 for a time column), missing, range (the text info prints) and categories."""
    import pandas as pd

    t = table(data) if not isinstance(data, (str, os.PathLike)) else load(data)
    return pd.DataFrame(_core._info_rows(t), columns=["name", "kind", "min", "max", "missing", "range", "categories"])
