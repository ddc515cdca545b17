"""Every file reader against hostile input: alias bombs, size and nesting, and a fuzz run of
random YAML structures and random bytes per reader (in-process, seeded, cheap enough for CI).

What each reader may do with any input: return, or raise ParameterError (FileError is one)
with a one-line message; nothing else, and never more memory than FUZZ_PEAK_BYTES.
"""

from __future__ import annotations

import math
import random
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
import yaml

from tlp_tether_sim.files import (MAX_ALIASES, MAX_DEPTH, MAX_FILE_BYTES, MAX_NODES, FileError,
                                  load_yaml, read_bytes, read_mapping)
from tlp_tether_sim.model import ParameterError
from tlp_tether_sim.model.presets import config_dir

#: Random inputs per reader (the brief of issue 27: at least 1000).
FUZZ_CASES = 1000
#: The default suite's share of them: the first ones of the same seeded sequence (the full
#: thousand are the ``slow`` twin) [-].
FUZZ_CASES_QUICK = 250
#: Most memory one reader may take for one input (tracemalloc peak) [bytes].
FUZZ_PEAK_BYTES = 64 * 2**20
#: Every this many-th input runs under tracemalloc (it slows the readers about threefold; every
#: input is measured: one in ten missed the bag reader asking for 3.8 GB on a damaged length).
FUZZ_MEMORY_EVERY = 1


def bomb(levels: int = 9, width: int = 9) -> str:
    """The "billion laughs" file: ``width``^``levels`` strings from a few hundred bytes."""
    lines = ["a0: &a0 [" + ",".join(["lol"] * width) + "]"]
    lines += [f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * width) + "]" for i in range(1, levels)]
    return "\n".join(lines) + "\n"


# ---- the loader ---------------------------------------------------------------------------
def test_an_alias_bomb_is_refused_before_it_is_built_in_bounded_memory():
    text = bomb()
    assert len(text) < 800  # 0.75 kB, 9^9 = 387 million strings once expanded
    tracemalloc.start()
    with pytest.raises(FileError, match=f"more than {MAX_NODES} YAML nodes"):
        load_yaml(text, "bomb.yaml")
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 2 * 2**20, peak


@pytest.mark.parametrize("text,words", [
    ("a: &a [*a]\n", "refers to its own parent"),
    ("&a {b: *a}\n", "refers to its own parent"),
    ("[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1), f"limit of {MAX_DEPTH} levels"),
    ("a: &a 1\nb: [" + ",".join(["*a"] * (MAX_ALIASES + 1)) + "]\n",
     f"more than {MAX_ALIASES} YAML alias uses"),
    ("a: " + "9" * 5000 + "\n", "a value YAML cannot build"),
    ("? [1, 2]\n: 3\n", "not valid YAML at line 1"),
    ("a: [unclosed\n", "not valid YAML at line 2"),
    ("a: 2001-13-45\n", "month must be in 1..12"),
    (b"a: \xff\xfe\n", "not UTF-8"),
])
def test_hostile_yaml_is_one_line_naming_the_file_and_the_limit(text, words):
    with pytest.raises(FileError, match=words) as err:
        load_yaml(text, "x.yaml")
    assert str(err.value).startswith("x.yaml: ") and "\n" not in str(err.value)


def test_aliases_within_the_bounds_load_as_yaml_says():
    doc = load_yaml("base: &b {x: 1}\nuse: {<<: *b, y: 2}\nlist: &l [1]\nmore: [*l, [*l]]\n",
                    "ok.yaml")
    assert doc == {"base": {"x": 1}, "use": {"x": 1, "y": 2}, "list": [1], "more": [[1], [[1]]]}
    # every shipped file loads as PyYAML's own safe loader loads it
    for path in sorted(config_dir().glob("*.yaml")):
        assert load_yaml(path.read_bytes(), str(path)) == yaml.safe_load(path.read_text())


def test_size_and_file_kind_are_checked_before_reading(tmp_path):
    with pytest.raises(FileError, match="not a regular file"):
        read_bytes("/dev/zero", "input")
    with pytest.raises(FileError, match="Is a directory"):
        read_bytes(tmp_path, "input")
    with pytest.raises(FileError, match="cannot read it"):
        read_bytes(tmp_path / "missing.yaml", "input")
    big = tmp_path / "big.yaml"
    with open(big, "wb") as fh:
        fh.truncate(MAX_FILE_BYTES + 1)  # sparse: no space used
    with pytest.raises(FileError, match=f"larger than the limit of {MAX_FILE_BYTES} bytes"):
        read_bytes(big, "input")
    (tmp_path / "list.yaml").write_text("- 1\n")
    with pytest.raises(FileError, match="expected a mapping, found list"):
        read_mapping(tmp_path / "list.yaml", "input", "a mapping")


# ---- the fuzz run -------------------------------------------------------------------------
def _random_value(rng: random.Random, depth: int = 0):
    """A random YAML-able value: nested lists and mappings of numbers (also nan, inf, huge),
    words, booleans and nulls."""
    kind = rng.random()
    if depth > 3 or kind < 0.45:
        return rng.choice([
            rng.randint(-10, 10), rng.uniform(-1e3, 1e3), rng.choice([math.nan, math.inf,
                                                                       -math.inf, 1e308, -0.0]),
            rng.choice(["", "x", "tendon", "nan", "1e999", "Hs", "jonswap", "a" * 70]),
            rng.choice([True, False, None]), 10**rng.randint(0, 30)])
    if kind < 0.75:
        return [_random_value(rng, depth + 1) for _ in range(rng.randint(0, 5))]
    return {_random_key(rng): _random_value(rng, depth + 1) for _ in range(rng.randint(0, 5))}


def _random_key(rng: random.Random):
    return rng.choice(["name", "x", "y", "source", "base", "tendons", "overrides", "platform",
                       "hull", "sea_states", "probability", "hours_per_year", "seeds",
                       "significant_wave_height", "peak_period", "duration", "surge", "heave",
                       "pitch", "profile", "masses", "columns", "mass", "z", "param", "values",
                       "set", "ros__parameters", "/**", "tension", "nodes", 1, 2.5, True, None])


def _mutate(rng: random.Random, doc):
    """``doc`` (a valid file's content) with one value somewhere replaced by a random one."""
    if isinstance(doc, dict) and doc and rng.random() < 0.8:
        key = rng.choice(list(doc))
        return {**doc, key: _mutate(rng, doc[key])}
    if isinstance(doc, list) and doc and rng.random() < 0.8:
        k = rng.randrange(len(doc))
        return doc[:k] + [_mutate(rng, doc[k])] + doc[k + 1:]
    return _random_value(rng)


def _inputs(rng: random.Random, valid: list, count: int):
    """``count`` file contents: a third mutated valid files, a third random structures, a
    third random bytes (some of them YAML-ish)."""
    for k in range(count):
        if k % 3 == 0 and valid:
            text = yaml.safe_dump(_mutate(rng, rng.choice(valid)), allow_unicode=True)
            yield text.encode("utf-8")
        elif k % 3 == 1:
            yield yaml.safe_dump(_random_value(rng)).encode("utf-8")
        else:
            size = rng.choice([0, 1, 8, 64, 512, 4096])
            alphabet = b"{}[]:,-&*! \n\t'\"#|>%@`abc019.e+" if rng.random() < 0.5 else None
            yield (bytes(rng.choice(alphabet) for _ in range(size)) if alphabet
                   else rng.randbytes(size))


def _shipped(*names: str) -> list:
    return [yaml.safe_load((config_dir() / n).read_text()) for n in names]


def _layout(path: Path):
    from tlp_tether_sim.model.layout import Layout

    return Layout.load(path)


def _scatter(path: Path):
    from tlp_tether_sim.assess import read_scatter

    return read_scatter(path)


def _rao(path: Path):
    from tlp_tether_sim.model.motion import RaoTable

    return RaoTable.load(path)


def _hull(path: Path):
    from tlp_tether_sim.model.hull import Hull

    return Hull.load(path)


def _parameters(path: Path):
    from tlp_tether_sim.model import load_parameter_file

    return load_parameter_file(path)


def _params_file_check(path: Path):
    from tlp_tether_sim.nodes.ros_parameters import params_file_error

    problem = params_file_error(["--params-file", str(path)])
    if problem is not None:  # the node prints it and exits 2
        assert "\n" not in problem
        raise ParameterError(problem)


def _current(path: Path):
    from tlp_tether_sim.model.current_table import read_current_table

    return read_current_table(path)


def _sweep(path: Path):
    from tlp_tether_sim.sweep import read_sweep_file

    return read_sweep_file(path)


def _csv(path: Path):
    from tlp_tether_sim.analysis.records import read_csv

    return read_csv(path)


def _bag(folder: Path):
    from tlp_tether_sim.analysis.records import read_bag

    return read_bag(folder)


def _repair(folder: Path):
    from tlp_tether_sim.bag import BagError, repair_bag

    try:
        return repair_bag(folder)
    except BagError as err:  # the command line answers it with exit 2
        raise ParameterError(str(err)) from None


def _csv_inputs(rng: random.Random, count: int):
    """CSV files of ``simulate`` with cells, rows and ends damaged, and random bytes."""
    from tlp_tether_sim.model.stepper import CSV_COLUMNS

    header = ",".join(CSV_COLUMNS)
    rows = [[f"{0.02 * (k + 1):.9g}"] + [f"{rng.uniform(-1, 1):.9g}"
                                          for _ in range(len(CSV_COLUMNS) - 1)]
            for k in range(20)]
    for k in range(count):
        if k % 4 == 3:
            yield rng.randbytes(rng.choice([0, 10, 500]))
            continue
        table = [list(r) for r in rows[:rng.randint(0, 20)]]
        for _ in range(rng.randint(0, 3)):
            if table:
                row = rng.choice(table)
                action = rng.random()
                if action < 0.4:
                    row[rng.randrange(len(row))] = rng.choice(["", "x", "nan", "inf", "1e999",
                                                               "0x10", "--1", "1,2"])
                elif action < 0.7 and len(row) > 1:
                    row.pop(rng.randrange(len(row)))
                else:
                    row.append("1")
        text = "\n".join([header if rng.random() < 0.9 else "time_s,x"]
                         + [",".join(r) for r in table]) + "\n"
        if rng.random() < 0.2:
            text = text[:rng.randrange(len(text) + 1)]
        yield text.encode("utf-8")


def _valid_bag(folder: Path) -> tuple[bytes, bytes]:
    """(storage bytes, metadata.yaml bytes) of a small real bag of tip displacements."""
    from rosbags.typesys import Stores, get_typestore

    from tlp_tether_sim.bag import BagWriter

    store = get_typestore(Stores.ROS2_JAZZY)
    kind = "geometry_msgs/msg/Vector3Stamped"
    w = BagWriter(folder, flush_period=1e9)
    w.add_topic("/tip_displacement", kind)
    for k in range(40):
        msg = store.types[kind](header=store.types["std_msgs/msg/Header"](
            stamp=store.types["builtin_interfaces/msg/Time"](sec=k, nanosec=0), frame_id="a"),
            vector=store.types["geometry_msgs/msg/Vector3"](x=0.1 * k, y=0.0, z=0.01))
        w.write("/tip_displacement", (k + 1) * 10**9, bytes(store.serialize_cdr(msg, kind)))
        if k % 10 == 9:
            w.flush()
    w.close()
    return (folder / f"{folder.name}.mcap").read_bytes(), (folder / "metadata.yaml").read_bytes()


def _bag_inputs(rng: random.Random, base: tuple[bytes, bytes], count: int):
    """(storage, metadata or None) pairs: the real bag truncated, with bytes flipped, its
    metadata damaged, missing or fuzzed, and random bytes."""
    mcap, meta = base
    doc = yaml.safe_load(meta)
    for k in range(count):
        data = mcap
        action = k % 4
        if action == 0:
            data = data[:rng.randrange(len(data) + 1)]
        elif action == 1:
            data = bytearray(data)
            for _ in range(rng.randint(1, 20)):
                data[rng.randrange(len(data))] = rng.randrange(256)
            data = bytes(data)
        elif action == 3:
            data = rng.randbytes(rng.choice([0, 16, 2000]))
        choice = rng.random()
        metadata = (meta if choice < 0.4 else None if choice < 0.55 else
                    yaml.safe_dump(_mutate(rng, doc)).encode() if choice < 0.9 else
                    rng.randbytes(100))
        yield data, metadata


READERS = {
    "layout": (_layout, tuple(p.name for p in sorted(config_dir().glob("*layout*.yaml")))),
    "scatter": (_scatter, ("scatter_example.yaml",)),
    "rao": (_rao, ("rao_example.yaml",)),
    "hull": (_hull, ("mit_nrel_tlp_hull.yaml",)),
    "parameters": (_parameters, ("tether.yaml", "tlp_tendon.yaml")),
    "params_file": (_params_file_check, ("tether.yaml",)),
    "current_table": (_current, ()),
    "sweep": (_sweep, ()),
    "csv": (_csv, ()),
    "bag": (_bag, ()),
    "bag_repair": (_repair, ()),
}
VALID_EXTRA = {
    "current_table": [{"profile": [[0, 1.0], [100, 0.5], [300, 0.0]]}],
    "sweep": [{"param": "significant_wave_height", "values": [9, 12], "seeds": 2,
               "duration": 60, "set": {"nodes": 20}}],
}


@pytest.mark.parametrize("name", list(READERS))
def test_fuzz_every_reader_returns_or_refuses_in_one_line_within_its_memory(tmp_path, name):
    _fuzz(tmp_path, name, FUZZ_CASES_QUICK)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(READERS))
def test_fuzz_every_reader_with_the_full_thousand_inputs(tmp_path, name):
    _fuzz(tmp_path, name, FUZZ_CASES)


def _fuzz(tmp_path: Path, name: str, cases: int) -> None:
    """The first ``cases`` inputs of ``name``'s seeded sequence, each returned or refused in one
    line, each under ``tracemalloc`` within :data:`FUZZ_PEAK_BYTES`."""
    reader, files = READERS[name]
    rng = random.Random(f"issue 27 {name}")  # seeded: the same inputs every run
    valid = _shipped(*files) + VALID_EXTRA.get(name, [])
    if name == "csv":
        inputs = _csv_inputs(rng, cases)
    elif name in ("bag", "bag_repair"):
        inputs = _bag_inputs(rng, _valid_bag(tmp_path / "valid"), cases)
    else:
        inputs = _inputs(rng, valid, cases)
    with pytest.raises(ParameterError):  # the first call imports what the reader needs
        reader(tmp_path / "missing")
    outcomes = {"ok": 0, "refused": 0}
    worst = 0
    start = time.perf_counter()
    for k, data in enumerate(inputs):
        if name in ("bag", "bag_repair"):
            path = tmp_path / f"bag{k}"
            path.mkdir()
            (path / "valid.mcap").write_bytes(data[0])  # the name its metadata gives
            if data[1] is not None:
                (path / "metadata.yaml").write_bytes(data[1])
            data = data[0]
        else:
            path = tmp_path / f"in{k}.{'csv' if name == 'csv' else 'yaml'}"
            path.write_bytes(data)
        measured = k % FUZZ_MEMORY_EVERY == 0
        if measured:
            tracemalloc.start()
        try:
            reader(path)
            outcomes["ok"] += 1
        except ParameterError as err:
            text = str(err)
            assert text and "\n" not in text and len(text) < 4000, (name, data[:200], text)
            outcomes["refused"] += 1
        except Exception as err:  # noqa: BLE001 - the failure this test looks for
            pytest.fail(f"{name}: {type(err).__name__}: {err} on input {data[:300]!r}")
        finally:
            if measured:
                worst = max(worst, tracemalloc.get_traced_memory()[1])
                tracemalloc.stop()
    elapsed = time.perf_counter() - start
    print(f"{name}: {cases} inputs in {elapsed:.1f} s, {outcomes}, peak {worst / 2**20:.1f} "
          "MiB")
    assert sum(outcomes.values()) == cases
    assert outcomes["refused"] > 0 and outcomes["ok"] > 0  # both sides of every check reached
    assert worst < FUZZ_PEAK_BYTES, worst


@pytest.mark.parametrize("name,command", [
    ("layout", ["modes", "--layout", "{path}"]),
    ("scatter", ["assess", "fatigue", "--scatter", "{path}", "--out", "{tmp}/o"]),
    ("sweep", ["sweep", "--file", "{path}", "--out", "{tmp}/o"]),
    ("parameters", ["modes", "--config", "{path}"]),
    ("csv", ["plot", "{path}", "--out", "{tmp}/o"]),
])
def test_fuzzed_files_refused_in_process_exit_2_in_one_line_on_the_command_line(tmp_path, name,
                                                                                command):
    from cli_helpers import cli  # the command's entry in-process (test_hostile: one process)

    reader, files = READERS[name]
    rng = random.Random(f"issue 27 command line {name}")
    inputs = (_csv_inputs(rng, 40) if name == "csv"
              else _inputs(rng, _shipped(*files) + VALID_EXTRA.get(name, []), 40))
    tried = 0
    for k, data in enumerate(inputs):
        path = tmp_path / f"in{k}.{'csv' if name == 'csv' else 'yaml'}"
        path.write_bytes(data)
        try:
            reader(path)
            continue  # accepted: it would run; the in-process fuzz covers it
        except ParameterError as err:
            message = str(err)
        args = [a.format(path=path, tmp=tmp_path) for a in command]
        r = cli(*args, timeout=240, cwd=Path(__file__).resolve().parents[1])
        lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
        assert r.returncode == 2 and lines == [f"error: {message}"], (data[:200], r.stderr)
        tried += 1
        if tried == 2:
            break
    assert tried == 2


def test_an_npz_is_judged_by_its_members_headers_before_it_is_unpacked(tmp_path):
    import io
    import zipfile

    from numpy.lib import format as npy

    from tlp_tether_sim.files import MAX_NPZ_BYTES, read_npz

    # a header declaring 2**40 float64 (8 TiB), and a real zip bomb: 320 MB of zeros in 0.3 MB
    declared, bomb, good = tmp_path / "declared.npz", tmp_path / "bomb.npz", tmp_path / "ok.npz"
    with zipfile.ZipFile(declared, "w", zipfile.ZIP_DEFLATED) as z:
        head = io.BytesIO()
        npy.write_array_header_1_0(head, {"descr": "<f8", "fortran_order": False,
                                          "shape": (2**40,)})
        z.writestr("omega.npy", head.getvalue() + b"\0" * 64)
    with zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED) as z:
        body = io.BytesIO()
        np.save(body, np.zeros(MAX_NPZ_BYTES // 8 + 1))
        z.writestr("omega.npy", body.getvalue())
    assert bomb.stat().st_size < 2**20
    for path in (declared, bomb):
        with pytest.raises(FileError, match="more than the limit"):
            read_npz(path, "panel data")
    np.savez_compressed(good, omega=np.arange(3.0))
    assert np.array_equal(read_npz(good, "panel data")["omega"], np.arange(3.0))
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04 not a zip")
    with pytest.raises(FileError, match="not a readable .npz"):
        read_npz(tmp_path / "junk.npz", "panel data")
