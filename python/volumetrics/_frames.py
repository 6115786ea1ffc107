"""Tables from pandas DataFrames and dicts of numpy arrays, their float64 columns not copied.

Each column becomes one of the kinds a CSV file of the same values would give:
float64 (and other numbers, converted to float64) -> quantitative, or ordinal when its values are
whole numbers of 3 to 12 levels with at least 5 values per level; NaN -> missing;
datetime64 -> time (seconds since 1970-01-01 UTC; naive times are taken as UTC; NaT -> missing);
pandas Categorical, strings, objects and booleans -> nominal (None and NaN -> missing).
"""
import numpy as np

from . import _core

_NS_PER_S = 10**9


def _pandas():
    import pandas

    return pandas


def _category(name, codes, categories):
    """codes (-1 missing) into categories given as texts; texts that repeat (1 and "1") merged."""
    texts = [str(c) for c in categories]
    if len(set(texts)) != len(texts):
        unique, inverse = np.unique(np.array(texts, dtype=object), return_inverse=True)
        codes = np.where(codes >= 0, inverse[np.maximum(codes, 0)], -1)
        texts = list(unique)
    return ("category", name, np.ascontiguousarray(codes, dtype=np.int64), texts)


def _text(name, values):
    codes, uniques = _pandas().factorize(values, use_na_sentinel=True)
    return _category(name, codes, list(uniques))


def _seconds(name, values):
    """datetime64 values as float64 seconds since 1970 UTC, NaN where missing (whole seconds exact)."""
    pd = _pandas()
    if isinstance(values, pd.Series) and getattr(values.dtype, "tz", None) is not None:
        values = values.dt.tz_convert("UTC").dt.tz_localize(None)
    ns = np.asarray(values).astype("datetime64[ns]").view(np.int64)
    missing = ns == np.iinfo(np.int64).min
    seconds = (ns // _NS_PER_S).astype(np.float64) + (ns % _NS_PER_S).astype(np.float64) / _NS_PER_S
    seconds[missing] = np.nan
    return ("time", name, seconds)


def _numbers(name, array):
    if array.dtype != np.float64:
        array = array.astype(np.float64)  # a copy: integers and float32 are not float64 memory
    if array.shape[0] > 1 and array.strides[0] <= 0:
        array = np.ascontiguousarray(array)
    return ("number", name, array)


def _column(name, values):
    pd = _pandas()
    if isinstance(values, pd.Series):
        dtype = values.dtype
        if isinstance(dtype, pd.CategoricalDtype):
            return _category(name, values.cat.codes.to_numpy(), list(dtype.categories))
        if pd.api.types.is_datetime64_any_dtype(dtype):
            return _seconds(name, values)
        if pd.api.types.is_bool_dtype(dtype) or pd.api.types.is_string_dtype(dtype) or dtype == object:
            return _text(name, values)
        if pd.api.types.is_extension_array_dtype(dtype):  # nullable Int64, Float64: pd.NA -> NaN
            return _numbers(name, values.to_numpy(dtype=np.float64, na_value=np.nan))
        values = values.to_numpy()  # float64: a view of the DataFrame's memory
    array = np.asarray(values)
    if array.ndim != 1:
        raise ValueError(f"column {name!r}: expected one value per row, got an array of shape {array.shape}")
    kind = array.dtype.kind
    if kind in "fiu":
        return _numbers(name, array)
    if kind == "M":
        return _seconds(name, array)
    if kind in "bOUS":
        return _text(name, array)
    raise ValueError(f"column {name!r}: cannot read values of dtype {array.dtype} (numbers, datetime64, text or categories)")


def table(data, source=None):
    """A volumetrics.Table from a pandas DataFrame or a dict of one-dimensional arrays (a Table is
    returned as it is). float64 columns are borrowed, not copied: the table keeps their arrays alive."""
    if isinstance(data, _core.Table):
        return data
    pd = _pandas()
    if isinstance(data, pd.DataFrame):
        names = [str(c) for c in data.columns]
        columns = [data.iloc[:, i] for i in range(data.shape[1])]
        source = source or "DataFrame"
    elif isinstance(data, dict):
        names = [str(k) for k in data]
        columns = list(data.values())
        source = source or "dict"
    else:
        raise TypeError(f"expected a pandas DataFrame, a dict of arrays or a volumetrics.Table, got {type(data).__name__}")
    seen = set()
    for n in names:
        if n in seen:
            raise ValueError(f"{source}: the column name {n!r} repeats; give each column its own name")
        seen.add(n)
    return _core.Table._from_columns(source, [_column(n, c) for n, c in zip(names, columns)])
