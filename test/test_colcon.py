"""The package as a ROS workspace builds it: colcon list/build, then start the installed node."""

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from geometry_msgs.msg import Vector3Stamped

from ros_helpers import TIMEOUT_SCALE, Probe, ros_context, spin_until

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
COLCON = shutil.which("colcon", path=str(BIN)) or shutil.which("colcon")

pytestmark = pytest.mark.skipif(COLCON is None, reason="colcon is not installed")


def _copy_sources(dest: Path) -> None:
    """Copy the files git tracks (the package as committed, without local build products)."""
    try:
        files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True,
                               check=True).stdout.split()
    except (OSError, subprocess.CalledProcessError):
        files = [str(p.relative_to(ROOT)) for p in ROOT.rglob("*") if p.is_file()
                 and not any(part.startswith((".", "build", "install", "log")) for part in
                             p.relative_to(ROOT).parts)]
    for f in files:
        target = dest / f
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / f, target)


#: Where colcon installs the package in a workspace (``python3.X`` of this interpreter).
INSTALLED = (Path("install") / "tlp_tether_sim" / "lib"
             / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
             / "tlp_tether_sim")


def _seed_kernels(ws: Path) -> None:
    """Put this tree's numba cache (index and data files, and the sources' stamp) where the
    install will be, before the build: the installed sources are byte-identical copies with
    their times kept, which is all numba's index checks, so the install's warm-up loads every
    kernel instead of compiling it (about 120 CPU s). A cache here that is cold or stale only
    costs that time: the warm-up then compiles."""
    package = ROOT / "tlp_tether_sim"
    for folder in package.rglob("__pycache__"):
        for f in [*folder.glob("*.nbi"), *folder.glob("*.nbc"), *folder.glob("*.sha1")]:
            target = ws / INSTALLED / f.relative_to(package)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, target)


def _build(ws: Path, *, seeded: bool) -> Path:
    _copy_sources(ws / "src" / "tlp_tether_sim")
    if seeded:
        _seed_kernels(ws)
    env = dict(os.environ, PATH=f"{BIN}{os.pathsep}{os.environ['PATH']}")
    listed = subprocess.run([COLCON, "list"], cwd=ws, capture_output=True, text=True, env=env,
                            timeout=120)
    assert "(ros.ament_python)" in listed.stdout, listed.stdout + listed.stderr
    # the packages' own output too (colcon keeps it only on failure otherwise)
    build = subprocess.run([COLCON, "build", "--event-handlers", "console_direct+"], cwd=ws,
                           capture_output=True, text=True, env=env,
                           timeout=600 * TIMEOUT_SCALE)  # only a hung build waits it out
    assert build.returncode == 0, build.stdout + build.stderr
    (ws / "build_output.txt").write_text(build.stdout)
    return ws


@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    """``colcon build`` as a user runs it, its warm-up on the install included, with the
    kernels this tree has compiled seeded into the install (:func:`_seed_kernels`)."""
    return _build(tmp_path_factory.mktemp("ws"), seeded=True)


def _installed_env(ws: Path) -> dict:
    prefix = ws / "install" / "tlp_tether_sim"
    site = next(prefix.glob("lib/python*/site-packages"))
    env = dict(os.environ)
    env["AMENT_PREFIX_PATH"] = os.pathsep.join(filter(None, [str(prefix),
                                                             env.get("AMENT_PREFIX_PATH")]))
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(site), env.get("PYTHONPATH")]))
    return env


def test_colcon_installs_executables_where_ros2_run_finds_them(workspace):
    env = _installed_env(workspace)
    # what `ros2 run tlp_tether_sim simulator` does: ament index -> <prefix>/lib/<pkg>/<exe>
    code = ("import os; from ament_index_python.packages import get_package_prefix, "
            "get_package_share_directory as s; p = get_package_prefix('tlp_tether_sim'); "
            "print(os.path.join(p, 'lib', 'tlp_tether_sim')); print(s('tlp_tether_sim'))")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout.split()
    lib, share = Path(out[0]), Path(out[1])
    for exe in ("simulator", "controller", "monitor"):
        assert os.access(lib / exe, os.X_OK), exe
    assert (share / "config" / "tether.yaml").is_file()
    assert (share / "package.xml").is_file()
    assert (share / "launch" / "tether.launch.py").is_file()


def test_installed_simulator_starts_and_publishes(workspace):
    env = _installed_env(workspace)
    exe = workspace / "install" / "tlp_tether_sim" / "lib" / "tlp_tether_sim" / "simulator"
    proc = subprocess.Popen([str(exe), "--ros-args", "-r", "__ns:=/colcon_check",
                             "-p", "real_time_factor:=5.0"], env=env, cwd=workspace,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        with ros_context() as (ctx, ex):
            probe = Probe(ctx, {"/colcon_check/tip_displacement": Vector3Stamped})
            ex.add_node(probe)
            # the kernels were compiled by the build: the first start loads them
            received = spin_until(
                ex, lambda: len(probe.msgs["/colcon_check/tip_displacement"]) > 5 or
                proc.poll() is not None, 180) and proc.poll() is None
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
    assert received, out
    assert proc.returncode == 0, out
    assert "preset 'tether'" in out
    assert "compiling" not in out  # a cold cache would have been announced
    assert str(workspace / "install") in subprocess.run(
        [sys.executable, "-c", "import tlp_tether_sim; print(tlp_tether_sim.__file__)"],
        env=env, cwd=workspace, capture_output=True, text=True).stdout


COMPILES = """
from numba.core import event
compiled = []
class Count(event.Listener):
    def on_start(self, e):
        compiled.append(e.data["dispatcher"].py_func.__module__)
    def on_end(self, e):
        pass
event.register("numba:compile", Count())
from tlp_tether_sim._numba_cache import cold
from tlp_tether_sim.warm import warm
was_cold = cold()
warm()
print(was_cold, sorted({m for m in compiled if m.startswith("tlp_tether_sim")}))
"""


def _compiled_by_a_new_process(ws: Path) -> str:
    env = _installed_env(ws)
    env.pop("NUMBA_CACHE_DIR", None)
    out = subprocess.run([sys.executable, "-c", COMPILES], env=env, cwd=ws,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    return out.stdout.split("\n")[-2]


def test_colcon_build_warms_the_install_and_a_new_process_compiles_nothing(workspace):
    # setup.py's install step ran warm() on the installed copy (it says so in colcon's log);
    # a new process then loads every kernel of every entry point and compiles none
    log = (workspace / "build_output.txt").read_text()
    assert "numba kernels compiled or loaded in" in log, log[-2000:]
    assert _compiled_by_a_new_process(workspace) == "False []"


@pytest.mark.slow
def test_colcon_build_compiles_the_kernels_into_the_install(tmp_path):
    # the full version (about 120 CPU s): from no cache at all, the install's warm-up compiles
    # every kernel into the install and colcon's record lists the cache files
    ws = _build(tmp_path, seeded=False)
    assert _compiled_by_a_new_process(ws) == "False []"
    record = (ws / "build" / "tlp_tether_sim" / "install.log").read_text()
    assert ".nbi" in record  # colcon knows the cache files it installed
