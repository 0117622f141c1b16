"""The default configuration is the paper's, packaged with dtec (next to
__init__.py), and never read from the current directory; an explicit
relative path is read from the current directory, as before."""
import os
import pathlib

import numpy as np
import pytest

import dtec

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_packaged_config_is_configs_paper_toml():
    packaged = pathlib.Path(dtec.DEFAULT_CONFIG)
    assert packaged == pathlib.Path(dtec.__file__).resolve().parent / "configs" / "paper.toml"
    assert packaged.read_bytes() == (ROOT / "configs" / "paper.toml").read_bytes()


def test_the_defaults_work_from_any_directory(config, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # no configs/ here
    env = dtec.Env(rounds=1)
    obs, info = env.reset(seed=1)
    same = dtec.Env(config, rounds=1)
    assert env.config_toml == same.config_toml
    assert np.array_equal(obs, same.reset(seed=1)[0]) and info["seed"] == 1
    venv = dtec.VectorEnv(2, rounds=1)
    assert venv.reset()[0].shape == (2, env.state_dim)
    s = dtec.run(policy="avg2k", rounds=1, out="r")
    assert pathlib.Path(s["dir"]).resolve() == (tmp_path / "r").resolve()


def test_explicit_relative_paths_are_read_from_the_current_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(dtec.InputError, match="^configs/paper.toml: no such file$"):
        dtec.Env("configs/paper.toml")
    os.mkdir("configs")
    text = (ROOT / "configs" / "paper.toml").read_text().replace("users = 4 ", "users = 3 ", 1)
    pathlib.Path("configs/paper.toml").write_text(text)
    assert dtec.Env("configs/paper.toml", rounds=1).users == 3
    assert dtec.Env(rounds=1).users == 4
