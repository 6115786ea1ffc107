"""pick, describe and info from Python: what pick --json, render --describe and info give for the same data."""
import json

import pytest

import volumetrics as vm

MAPPING = {"x": "Price", "y": "Power", "z": "Weight", "sand_colour1": "Make"}


@pytest.fixture()
def csv(cars, tmp_path):
    path = tmp_path / "cars.csv"
    cars.to_csv(path, index=False)
    return path


def cli_maps():
    return [f"--map={k}={v}" for k, v in MAPPING.items()]


def test_pick_a_record_as_pick_json(cars, csv, cli):
    for record in [0, 3, 42]:
        expected = json.loads(cli("pick", "--data", csv, *cli_maps(), "--record", record, "--json").stdout)
        assert vm.pick(cars, mapping=MAPPING, record=record) == expected
    assert expected["values"]["Make"] == cars["Make"][42]


def test_pick_at_a_pixel_as_pick_json(cars, csv, cli):
    seen = vm.pick(cars, mapping=MAPPING, record=5)
    x, y = seen["px"]
    expected = json.loads(cli("pick", "--data", csv, *cli_maps(), "--at", f"{x},{y}", "--json").stdout)
    got = vm.pick(cars, mapping=MAPPING, at=(x, y))
    assert got == expected and got["hit"]
    assert vm.pick(cars, mapping=MAPPING, at=(0, 0)) == {"hit": False}


def test_describe_as_render_describe(cars, csv, cli, tmp_path):
    cli("render", "--data", csv, *cli_maps(), "-o", tmp_path / "p.png", "--describe", tmp_path / "p.json")
    expected = json.loads((tmp_path / "p.json").read_text())
    got = vm.describe(cars, mapping=MAPPING)
    assert got["image"]["file"] == ""
    got["image"]["file"] = expected["image"]["file"]
    got["source"] = expected["source"]  # "DataFrame" and the CSV's path
    assert got == expected
    assert [a["dimension"] for a in got["axes"]] == ["Price", "Power", "Weight"]


def test_info_is_a_dataframe_of_what_info_prints(cars, csv, cli):
    info = vm.info(cars)
    assert list(info.columns) == ["name", "kind", "min", "max", "missing", "range", "categories"]
    text = cli("info", csv).stdout
    for row in info.itertuples():
        line = next(l for l in text.splitlines() if l.split() and l.split()[0] == row.name)
        assert row.kind in line and row.range in line and row.categories in line, line
    assert info.set_index("name").loc["Make", "categories"] == vm.info(vm.load(data=csv)).set_index("name").loc["Make", "categories"]


def test_load_reads_the_clis_sources(csv):
    t = vm.load(data=csv, kind={"Cylinders": "nominal"})
    assert t.kind("Cylinders") == "nominal" and t.rows == 60
    assert vm.load(records=7).rows == 7
    with pytest.raises(ValueError, match="--kind Nope=nominal"):
        vm.load(data=csv, kind={"Nope": "nominal"})
