"""One settings object from defaults, a TOML or YAML file, and FLEXCELL_ environment."""

from __future__ import annotations

from pathlib import Path

import pytest

from cell.settings import ConfigError, load_settings


def test_defaults_bind_localhost_and_close_cors() -> None:
    s = load_settings()
    assert s.api.host == "127.0.0.1"
    assert all(e.host == "127.0.0.1" for e in (s.devices.arm.rapid, s.devices.gripper))
    assert s.api.cors_origins == []
    assert s.resolved_database_url().startswith("sqlite:///")
    assert s.grasp.gripper.centre_offset_mm == 131.0
    assert s.solver.solver.value == "highs"


def test_toml_file_then_env_override(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    config = tmp_path / "cell.toml"
    config.write_text(
        '[devices.arm.rapid]\nhost = "127.0.0.1"\nport = 1400\n'
        '[[api.tokens]]\nname = "ops"\nrole = "operator"\ntoken = "a-long-enough-token"\n'
    )
    monkeypatch.setenv("FLEXCELL_DEVICES__ARM__RAPID__PORT", "1500")
    monkeypatch.setenv("FLEXCELL_DATABASE_URL", "postgresql+psycopg://db/flexcell")
    s = load_settings(config)
    assert s.devices.arm.rapid.port == 1500
    assert s.api.tokens[0].role == "operator"
    assert s.api.tokens[0].token.get_secret_value() == "a-long-enough-token"
    assert "a-long-enough-token" not in repr(s)
    assert s.resolved_database_url() == "postgresql+psycopg://db/flexcell"


def test_yaml_file(tmp_path: Path) -> None:
    config = tmp_path / "cell.yaml"
    config.write_text("supervisor:\n  grasp_retries: 2\nsim:\n  seed: 7\n")
    s = load_settings(config)
    assert (s.supervisor.grasp_retries, s.sim.seed) == (2, 7)


@pytest.mark.parametrize(
    ("name", "text", "message"),
    [
        ("c.toml", "devices = [", "not valid TOML"),
        ("c.yaml", "- a\n- b\n", "top level must be a mapping"),
        ("c.ini", "x=1", "must end in .toml"),
    ],
)
def test_bad_files_name_the_problem(tmp_path: Path, name: str, text: str, message: str) -> None:
    path = tmp_path / name
    path.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load_settings(path)


def test_unknown_keys_and_short_tokens_are_refused(tmp_path: Path) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("devices:\n  robot: {port: 1}\n")
    with pytest.raises(ValueError, match="robot"):
        load_settings(path)
    path.write_text("api:\n  tokens: [{name: a, role: admin, token: short}]\n")
    with pytest.raises(ValueError, match="at least 16"):
        load_settings(path)
    with pytest.raises(ConfigError, match="cannot read"):
        load_settings(tmp_path / "missing.yaml")


def test_relative_paths_in_a_file_name_files_beside_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    config_dir = tmp_path / "etc"
    config_dir.mkdir()
    config = config_dir / "cell.toml"
    config.write_text(
        'data_dir = "state"\n'
        f'plan_dir = "{tmp_path / "plans"}"\n'
        "[devices.gripper]\n"
        'program = "programs/gripper.dmc"\n'
        "[devices.camera]\n"
        'kind = "opencv"\n'
        'calibration_file = "../calibration/webcam.yaml"\n'
    )
    elsewhere = tmp_path / "run"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    settings = load_settings(config)
    assert settings.data_dir == config_dir / "state"
    assert settings.plan_dir == tmp_path / "plans"
    assert settings.devices.gripper.program == config_dir / "programs" / "gripper.dmc"
    assert settings.devices.camera.calibration_file == config_dir / "../calibration/webcam.yaml"
    # The environment's paths are the shell's: relative to where the service starts.
    monkeypatch.setenv("FLEXCELL_DATA_DIR", "var2")
    assert load_settings(config).data_dir == Path("var2")
