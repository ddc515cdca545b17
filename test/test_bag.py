"""Recordings that survive: SIGKILL then bag-repair, a full disk, a read-only folder.

Every bag is checked with two independent readers: rosbags and the mcap library.
"""

from __future__ import annotations

import contextlib
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore
from std_msgs.msg import Float64

from ros_helpers import ros_context, spin_for, spin_until
from tlp_tether_sim.bag import MARKER, BagError, BagWriter, repair_bag

STORE = get_typestore(Stores.ROS2_JAZZY)
FLOAT = "std_msgs/msg/Float64"
LOSS_BOUND = 1.0  # s: the most a SIGKILL may lose (flush_period 0.5 s plus delivery)


def _values_rosbags(bag: Path) -> list[float]:
    with Reader(bag) as reader:
        return [STORE.deserialize_cdr(raw, c.msgtype).data for c, _, raw in reader.messages()]


def _count_mcap(bag: Path) -> int:
    (file,) = bag.glob("*.mcap")
    with open(file, "rb") as fh:
        return sum(1 for _ in make_reader(fh).iter_messages())


def _cdr(value: float) -> bytes:
    return bytes(STORE.serialize_cdr(STORE.types[FLOAT](data=value), FLOAT))


@contextlib.contextmanager
def _tmpfs(path: Path, options: str):
    """A small tmpfs at ``path`` (root only); skips the test where mounting is not allowed."""
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(path)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.strip()}); the simulated write "
                    "failure test covers the same path")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], check=False)


def test_sigkill_loses_at_most_the_last_second_and_bag_repair_restores_it(tmp_path):
    _sigkill_trials(tmp_path, 2)  # the command line's repair, then the function's


@pytest.mark.slow
def test_sigkill_five_times_at_random_moments(tmp_path):
    _sigkill_trials(tmp_path, 5)


def _sigkill_trials(tmp_path, trials: int) -> None:
    """Kill the recorder ``trials`` times, each a seeded random 1.5-4 s after its first chunk
    reached the disk; the repaired bag holds every message sent up to the loss bound, in
    order, without a gap."""
    rng = random.Random(7)
    with ros_context() as (ctx, ex):
        node = __import__("rclpy.node", fromlist=["Node"]).Node("killer", context=ctx)
        ex.add_node(node)
        for trial in range(trials):
            # a topic per trial: a killed recorder's subscription lingers in DDS for a while
            pub = node.create_publisher(Float64, f"/rec_kill{trial}/tension", 1000)
            bag = tmp_path / f"bag{trial}"
            proc = subprocess.Popen(
                [sys.executable, "-m", "tlp_tether_sim.nodes.recorder", "--ros-args", "-r",
                 f"__ns:=/rec_kill{trial}", "-p", f"output:={bag}", "-p", "topics:=['tension']"],
                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            assert spin_until(ex, lambda: pub.get_subscription_count() > 0, 30)
            sent: list[tuple[float, int]] = []
            seq = 0
            storage = bag / f"{bag.name}.mcap"
            end = None
            deadline = time.monotonic() + 30
            while end is None or time.monotonic() < end:  # about 150 Hz
                pub.publish(Float64(data=float(seq)))
                sent.append((time.monotonic(), seq))
                seq += 1
                spin_for(ex, 0.005)
                # discovery can lag by seconds: the clock starts once a flushed chunk is on disk
                if end is None and storage.exists() and storage.stat().st_size > 200:
                    end = time.monotonic() + rng.uniform(1.5, 4.0)
                assert time.monotonic() < deadline, "the recorder never wrote a chunk"
            proc.send_signal(signal.SIGKILL)
            killed = time.monotonic()
            log, _ = proc.communicate(timeout=30)
            assert not (bag / "metadata.yaml").exists()  # a real crash: nothing was closed
            size = (bag / f"{bag.name}.mcap").stat().st_size
            if trial == 0:  # once through the command line, as a user would
                r = subprocess.run([sys.executable, "-m", "tlp_tether_sim", "bag-repair",
                                    str(bag)],
                                   capture_output=True, text=True, timeout=60)
                assert r.returncode == 0 and "repaired" in r.stdout, r.stderr
            else:
                assert repair_bag(bag)["repaired"]
            values = [int(v) for v in _values_rosbags(bag)]
            assert values, (f"trial {trial}: nothing recovered; {seq} sent; {size} B; "
                            f"recorder said: {log}")
            assert values == list(range(values[0], values[-1] + 1))  # no gap, in order
            last_needed = max(s for t, s in sent if t <= killed - LOSS_BOUND)
            assert values[-1] >= last_needed, (trial, values[-1], last_needed, seq)
            assert _count_mcap(bag) == len(values)
            assert (bag / f"{bag.name}.mcap.damaged").is_file()  # the original is kept
            assert repair_bag(bag)["repaired"] is False  # a second repair changes nothing


def _fill(writer: BagWriter, count: int, size: int = 2000) -> int:
    """Write ``count`` messages of about ``size`` bytes, flushing as the writer does."""
    payload = STORE.serialize_cdr(STORE.types["std_msgs/msg/String"](data="x" * size),
                                  "std_msgs/msg/String")
    done = 0
    for k in range(count):
        if not writer.write("/big", 1_000_000 * (k + 1), bytes(payload)):
            break
        done += 1
        if k % 20 == 19:
            writer.flush()
    return done


def _full_disk_checks(writer: BagWriter, bag: Path) -> None:
    done = _fill(writer, 10_000)
    assert writer.error is not None and "No space left" in writer.error
    assert done < 10_000  # the error came when it happened, not at close
    assert writer.safe > 0
    writer.close()
    # everything flushed before the failure is readable by both readers, with its metadata
    with Reader(bag) as reader:
        assert reader.message_count == writer.safe
    assert _count_mcap(bag) == writer.safe


def test_full_disk_is_an_error_when_it_happens_and_the_bag_stays_readable(tmp_path):
    with _tmpfs(tmp_path / "small", "size=256k") as mnt:
        bag = mnt / "run"
        writer = BagWriter(bag, flush_period=1e9)  # flushes only where _fill asks
        writer.add_topic("/big", "std_msgs/msg/String")
        _full_disk_checks(writer, bag)


def test_simulated_write_failure_keeps_what_was_flushed(tmp_path, monkeypatch):
    # the same failure without a small file system: the 30th write to the file fails
    bag = tmp_path / "run"
    writer = BagWriter(bag, flush_period=1e9)
    writer.add_topic("/big", "std_msgs/msg/String")
    bio = writer._writer.storage.bio
    real_write, calls = bio.write, [0]

    class Full:
        def __getattr__(self, name):
            return getattr(bio, name)

        def write(self, data):
            calls[0] += 1
            if calls[0] > 30:
                raise OSError(28, "No space left on device")
            return real_write(data)

    monkeypatch.setattr(writer._writer.storage, "bio", Full())
    _full_disk_checks(writer, bag)


def test_read_only_folder_is_a_clear_error(tmp_path):
    with _tmpfs(tmp_path / "ro", "ro,size=64k") as mnt:
        with pytest.raises(BagError, match="Read-only file system"):
            BagWriter(mnt / "run")
        proc = subprocess.run(
            [sys.executable, "-m", "tlp_tether_sim.nodes.recorder", "--ros-args",
             "-p", f"output:={mnt / 'run'}"], capture_output=True, text=True, timeout=60)
        assert proc.returncode == 2
        assert "cannot create the bag" in proc.stderr and "Traceback" not in proc.stderr


def test_overwrite_refuses_a_folder_with_foreign_files(tmp_path):
    from tlp_tether_sim.bag import remove_our_bag

    bag = tmp_path / "run"
    w = BagWriter(bag)
    w.add_topic("/t", FLOAT)
    w.write("/t", 1, _cdr(1.0))
    w.close()
    assert (bag / MARKER).is_file()
    (bag / "notes.txt").write_text("mine")
    with pytest.raises(BagError, match="notes.txt"):
        remove_our_bag(bag)
    assert (bag / "notes.txt").exists()
    (bag / "notes.txt").unlink()
    remove_our_bag(bag)
    assert not bag.exists()


def test_repair_of_a_truncated_sqlite3_bag(tmp_path):
    bag = tmp_path / "run"
    w = BagWriter(bag, storage="sqlite3", flush_period=1e9)
    w.add_topic("/t", FLOAT)
    for k in range(50):
        w.write("/t", k + 1, _cdr(float(k)))
        if k == 29:
            w.flush()
    w._writer.storage.conn.close()  # a crash: the last 20 were never committed
    w._writer = None
    res = repair_bag(bag)
    assert res["repaired"] and res["messages"] == 30
    assert _values_rosbags(bag) == [float(k) for k in range(30)]
