"""The README documents what the code has (parameters, commands) and CI runs its test command."""

from pathlib import Path

from tlp_tether_sim.model.parameters import SPECS
from tlp_tether_sim.studies import STUDIES

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_every_model_parameter_is_documented_with_its_unit():
    for spec in SPECS:
        row = next((line for line in README.splitlines() if line.startswith(f"| `{spec.name}` |")), None)
        assert row is not None, spec.name
        assert f"| {spec.unit} |" in row, spec.name


def test_every_study_is_documented():
    for name in STUDIES:
        assert f"`{name}`" in README


def test_ci_runs_the_readme_test_command():
    assert "bash scripts/test.sh" in README
    assert "bash scripts/test.sh" in (ROOT / ".ci" / "run").read_text()
    assert "bash scripts/live.sh" in README


def test_launch_file_is_valid_python():
    source = (ROOT / "launch" / "tether.launch.py").read_text()
    compile(source, "tether.launch.py", "exec")
    assert "generate_launch_description" in source
