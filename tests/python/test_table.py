"""Tables from DataFrames and dicts of arrays: float64 columns borrowed, kinds as a CSV file's."""
import gc

import numpy as np
import pandas as pd
import pytest

import volumetrics as vm


def address(array):
    return array.__array_interface__["data"][0]


def test_float64_columns_are_borrowed_not_copied(cars):
    t = vm.table(cars)
    for name in ["Price", "Power", "Weight"]:
        assert t._borrowed(name)
        assert t._address(name) == address(cars[name].to_numpy())
    # integers become float64: a copy, which the table holds
    assert t._address("Cylinders") != address(cars["Cylinders"].to_numpy())


def test_a_dataframe_over_a_2d_array_is_borrowed_with_its_stride():
    array = np.arange(30, dtype=np.float64).reshape(10, 3) + 0.5
    df = pd.DataFrame(array, columns=["a", "b", "c"])
    t = vm.table(df)
    assert t._borrowed("b")
    assert t._address("b") == address(array[:, 1])
    np.testing.assert_array_equal(t.values("b"), array[:, 1])


def test_the_table_keeps_the_borrowed_memory_alive():
    df = pd.DataFrame({"x": np.linspace(0.5, 9.5, 10), "y": np.arange(10) * 1.5})
    t = vm.table(df)
    del df
    gc.collect()
    np.testing.assert_array_equal(t.values("x"), np.linspace(0.5, 9.5, 10))


def test_kinds_missing_values_and_categories(cars):
    t = vm.table(cars)
    kinds = {c: t.kind(c) for c in t.columns}
    assert kinds == {"Price": "quantitative", "Power": "quantitative", "Weight": "quantitative", "Cylinders": "ordinal",
                     "Make": "nominal", "Registered": "time", "Body": "nominal"}
    assert t.categories("Make") == ["Alder", "Birch", "Cedar"]
    assert t.categories("Body") == ["coupe", "estate", "van"]  # sorted, as every source's
    assert np.isnan(t.values("Power")[[3, 17]]).all()
    info = vm.info(cars).set_index("name")
    assert info.loc["Power", "missing"] == 2
    assert info.loc["Registered", "min"] == pd.Timestamp(cars["Registered"].min()).timestamp()


def test_kinds_and_values_are_those_of_the_same_data_read_from_csv(cars, tmp_path):
    path = tmp_path / "cars.csv"
    cars.to_csv(path, index=False)
    from_csv, from_frame = vm.load(data=path), vm.table(cars)
    assert from_csv.columns == from_frame.columns
    for c in from_csv.columns:
        assert from_csv.kind(c) == from_frame.kind(c), c
        assert from_csv.categories(c) == from_frame.categories(c), c
        np.testing.assert_array_equal(from_csv.values(c), from_frame.values(c), err_msg=c)


def test_a_dict_of_numpy_arrays():
    t = vm.table({"x": np.array([1.5, 2.5, np.nan]), "n": np.array([1, 2, 3]), "s": np.array(["a", "b", "a"]),
                  "ok": np.array([True, False, True]), "d": np.array(["2020-01-02", "NaT", "1999-12-31"], dtype="datetime64[s]")})
    assert [t.kind(c) for c in t.columns] == ["quantitative", "quantitative", "nominal", "nominal", "time"]
    assert t.categories("ok") == ["False", "True"]
    assert t.values("d")[0] == pd.Timestamp("2020-01-02").timestamp() and np.isnan(t.values("d")[1])


def test_text_none_and_nan_are_missing():
    t = vm.table(pd.DataFrame({"s": ["a", None, "b", np.nan]}))
    assert t.categories("s") == ["a", "b"]
    assert np.isnan(t.values("s")[[1, 3]]).all()


def test_bad_tables_raise_value_errors():
    with pytest.raises(ValueError, match=r'column "x", row 1: expected a finite number or NaN \(missing\), got inf'):
        vm.table(pd.DataFrame({"x": [1.0, np.inf]}))
    with pytest.raises(ValueError, match="repeats"):
        vm.table(pd.DataFrame([[1.0, 2.0]], columns=["a", "a"]))
    with pytest.raises(ValueError, match="rows"):
        vm.table({"a": np.ones(3), "b": np.ones(4)})
    with pytest.raises(ValueError, match="shape"):
        vm.table({"a": np.ones((3, 2))})
    with pytest.raises(TypeError):
        vm.table([1, 2, 3])
