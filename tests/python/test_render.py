"""render(): the CLI's picture, byte for byte, for the same data and flags; errors are ValueErrors with the CLI's text."""
import threading

import numpy as np
import pytest

import volumetrics as vm
from conftest import cli_error

MAPPING = {"x": "Price", "y": "Power", "z": "Weight", "colour1": "Make", "colour2": "Body", "size": "Cylinders", "shape": "Registered"}


def test_a_dataframe_draws_the_clis_picture_of_its_csv(cars, cli, tmp_path):
    csv, out = tmp_path / "cars.csv", tmp_path / "cli.png"
    cars.to_csv(csv, index=False)
    maps = [f"--map={k}={v}" for k, v in MAPPING.items()]
    cli("render", "--data", csv, *maps, "--glyph", "diamond", "--width", 320, "--height", 240, "--azimuth", -20, "-o", out)
    picture = vm.render(cars, mapping=MAPPING, glyph="diamond", width=320, height=240, azimuth=-20)
    picture.save(tmp_path / "python.png")
    assert (tmp_path / "python.png").read_bytes() == out.read_bytes()
    assert picture._repr_png_() == out.read_bytes()


def test_the_default_mapping_and_the_generator_are_the_clis(cars, cli, tmp_path):
    csv = tmp_path / "cars.csv"
    cars.to_csv(csv, index=False)
    cli("render", "--data", csv, "--width", 200, "--height", 150, "-o", tmp_path / "default.png")
    assert vm.render(cars, width=200, height=150)._repr_png_() == (tmp_path / "default.png").read_bytes()
    cli("render", "-n", 80, "--seed", 3, "--width", 200, "--height", 150, "--mode", "nav", "--no-legend", "-o", tmp_path / "2sphere.png")
    picture = vm.render(records=80, seed=3, width=200, height=150, mode="nav", no_legend=True)
    assert picture._repr_png_() == (tmp_path / "2sphere.png").read_bytes()


def test_to_numpy_is_the_picture_as_height_by_width_by_rgba():
    picture = vm.render(records=30, width=64, height=48)
    a = picture.to_numpy()
    assert a.shape == (48, 64, 4) and a.dtype == np.uint8
    assert (a[..., :3].sum(axis=2) > 0).sum() > 100  # glyphs, grid and labels drawn
    assert not a.flags.writeable
    np.testing.assert_array_equal(a, vm.render(records=30, width=64, height=48).to_numpy())


def test_bad_options_raise_the_clis_message(cars, cli, tmp_path):
    csv = tmp_path / "cars.csv"
    cars.to_csv(csv, index=False)
    cases = [
        ({"width": 0}, ["--width=0"]),
        ({"mapping": {"x": "Nope"}}, ["--map=x=Nope"]),
        ({"glyph": "teapot"}, ["--glyph=teapot"]),
        ({"shading": "flat"}, ["--shading=flat"]),
        ({"scale": {"Price": "cubic"}, "mapping": {"x": "Price"}}, ["--scale=Price=cubic", "--map=x=Price"]),
        ({"where": "Nope > 3"}, ["--where=Nope > 3"]),
        ({"fov": 30}, ["--fov=30"]),
    ]
    for options, flags in cases:
        expected = cli_error(cli("render", "--data", csv, *flags, "-o", tmp_path / "x.png", check=False))
        mapping = options.pop("mapping", None)
        with pytest.raises(ValueError) as e:
            vm.render(cars, mapping=mapping, **options)
        assert str(e.value) == expected, options


def test_flags_that_write_files_are_refused():
    with pytest.raises(ValueError, match=r"--out: render\(\) returns the picture; save it with picture.save"):
        vm.render(records=10, out="x.png")
    with pytest.raises(ValueError, match="--orbit"):
        vm.render(records=10, orbit=4)
    with pytest.raises(ValueError, match="--data: reads a source, and the table is given"):
        vm.render({"x": np.arange(10.0)}, data="2sphere")
    with pytest.raises(ValueError, match="--widht"):
        vm.render(records=10, widht=30)
    with pytest.raises(ValueError, match=r"save x\.svg"):
        vm.render(records=10, width=20, height=20).save("x.svg")


def test_rendering_releases_the_gil():
    done, counted = threading.Event(), [0]

    def draw():
        vm.render(records=3000, width=800, height=600, resolution=96)
        done.set()

    thread = threading.Thread(target=draw)
    thread.start()
    while not done.is_set():
        counted[0] += 1
    thread.join()
    # with the GIL held for the render the loop would stand still until it ends
    assert counted[0] > 10000
