"""read_table / write_table: the C++ reader and writer, as DataFrames."""

import numpy as np
import pandas as pd
import pytest

import musco


def test_read_table_indexes_by_time_with_the_header_in_attrs(source):
    path = source / "data" / "rajagopal18" / "subject_walk_armless_coordinates.mot"
    df = musco.read_table(path)
    lines = path.read_text().splitlines()
    labels_at = lines.index("endheader") + 1  # the label line, then the data rows
    assert list(df.columns) == lines[labels_at].split("\t")[1:]
    assert df.index.name == "time"
    assert df.index.is_monotonic_increasing
    assert df.attrs["inDegrees"] in ("yes", "no")
    first = [float(v) for v in lines[labels_at + 1].split()]
    assert df.index[0] == first[0]
    assert df.iloc[0].tolist() == first[1:]
    assert len(df) == len(lines) - labels_at - 1


def test_write_then_read_is_exact(tmp_path):
    rng = np.random.default_rng(3)
    df = pd.DataFrame(rng.standard_normal((7, 3)), columns=["a", "b/c", "d|e"],
                      index=pd.Index(np.cumsum(rng.random(7)) + 0.1, name="time"))
    df.attrs = {"name": "random", "my_key": "my value", "inDegrees": "yes"}
    musco.write_table(df, tmp_path / "t.sto")
    back = musco.read_table(tmp_path / "t.sto")
    assert back.equals(df)
    assert back.attrs["name"] == "random"
    assert back.attrs["my_key"] == "my value"
    assert back.attrs["inDegrees"] == "yes"


def test_rewriting_a_written_file_gives_the_same_bytes(source, tmp_path):
    df = musco.read_table(source / "data" / "rajagopal18" / "subject_walk_armless_coordinates.mot")
    musco.write_table(df, tmp_path / "once.sto")
    musco.write_table(musco.read_table(tmp_path / "once.sto"), tmp_path / "twice.sto")
    assert (tmp_path / "once.sto").read_bytes() == (tmp_path / "twice.sto").read_bytes()
    assert (tmp_path / "once.sto").read_text() == musco.format_table(df)


def test_missing_file_raises_input_error_naming_it(tmp_path):
    with pytest.raises(musco.InputError) as info:
        musco.read_table(tmp_path / "nope.sto")
    assert info.value.file == str(tmp_path / "nope.sto")
    assert "nope.sto" in str(info.value)


def test_bad_cell_raises_input_error_with_line(tmp_path):
    path = tmp_path / "bad.sto"
    path.write_text("version=1\nendheader\ntime\tx\ty\n0\t1\t2\n0.1\t1\tabc\n")
    with pytest.raises(musco.InputError) as info:
        musco.read_table(path)
    assert info.value.file == str(path)
    assert info.value.line == 5
    assert "abc" in str(info.value) or "'y'" in str(info.value)
