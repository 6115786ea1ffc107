"""Shared by the Python tests: the CLI the build made (VOLUMETRICS_CLI, set by ctest) and a small
DataFrame of every kind of column."""
import os
import subprocess

import numpy as np
import pandas as pd
import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("VOLUMETRICS_CLI")
    if not path:
        pytest.skip("VOLUMETRICS_CLI is not set (ctest sets it to the build's volumetrics)")

    def run(*args, check=True):
        r = subprocess.run([path, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"volumetrics {' '.join(map(str, args))}: exit {r.returncode}\n{r.stderr}")
        return r

    return run


@pytest.fixture()
def cars():
    """60 records: numbers, an ordinal, text, a categorical, dates and missing values."""
    rng = np.random.default_rng(7)
    n = 60
    df = pd.DataFrame(
        {
            "Price": rng.uniform(1000, 9000, n).round(2),
            "Power": rng.normal(80, 20, n),
            "Weight": rng.uniform(800, 2000, n),
            "Cylinders": rng.choice([4, 6, 8], n),
            "Make": rng.choice(["Alder", "Birch", "Cedar"], n),
            "Registered": pd.to_datetime("2001-01-01") + pd.to_timedelta(rng.integers(0, 4000, n), unit="D"),
        }
    )
    df.loc[[3, 17], "Power"] = np.nan
    df["Body"] = pd.Categorical(rng.choice(["van", "coupe", "estate"], n))
    return df


def cli_error(result):
    """The message of `volumetrics: error: MESSAGE` on the CLI's standard error."""
    first = result.stderr.splitlines()[0]
    prefix = "volumetrics: error: "
    assert first.startswith(prefix), result.stderr
    return first[len(prefix):]
