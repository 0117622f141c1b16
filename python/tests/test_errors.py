"""Bad input raises ValueError (dtec.InputError for what the CLI reports as
bad input, with the CLI's message text)."""
import subprocess
import sys

import numpy as np
import pytest

import dtec


def cli_message(binary, *args):
    p = subprocess.run([binary, *args], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    line = p.stderr.strip().splitlines()[-1]
    assert line.startswith("dtec: ")
    return line[len("dtec: "):]


def test_unknown_override_key_has_the_cli_message(config, dtec_binary, tmp_path):
    with pytest.raises(dtec.InputError) as e:
        dtec.Env(config, overrides={"system.no_such_key": 1})
    assert isinstance(e.value, ValueError)
    expected = cli_message(dtec_binary, "run", "--config", config, "--algorithm", "avg2k",
                           "--rounds", "1", "--set", "system.no_such_key=1",
                           "--out", str(tmp_path / "x"))
    assert str(e.value) == expected


def test_bad_config_path_has_the_cli_message(dtec_binary, tmp_path):
    missing = str(tmp_path / "missing.toml")
    with pytest.raises(dtec.InputError) as e:
        dtec.Env(missing)
    assert str(e.value) == cli_message(dtec_binary, "run", "--config", missing, "--algorithm",
                                       "avg2k", "--rounds", "1", "--out", str(tmp_path / "x"))


def test_unknown_algorithm_has_the_cli_message(config, dtec_binary, tmp_path):
    # In a fresh interpreter: the message lists the accepted names, and the
    # Python policies that other tests ran by name are accepted here too.
    code = ("import dtec, sys\n"
            "try:\n"
            f"    dtec.run({config!r}, policy='nope', rounds=1, out={str(tmp_path / 'r')!r})\n"
            "except dtec.InputError as e:\n"
            "    sys.stdout.write(str(e))\n")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert got == cli_message(dtec_binary, "run", "--config", config, "--algorithm",
                                       "nope", "--rounds", "1", "--out", str(tmp_path / "x"))
    with pytest.raises(dtec.InputError, match="unknown algorithm 'nope'"):
        dtec.policy("nope", dtec.Env(config, rounds=1))


def test_bad_actions(config):
    env = dtec.Env(config, rounds=1)
    env.reset()
    n = env.action_dim
    with pytest.raises(ValueError, match=r"expected shape \(16,\), got \(15,\)"):
        env.step(np.zeros(n - 1, np.float32))
    with pytest.raises(ValueError, match="expected shape"):
        env.step(np.zeros((1, n), np.float32))
    with pytest.raises(ValueError, match="expected a float32 array, got dtype int64"):
        env.step(np.zeros(n, np.int64))
    bad = np.zeros(n, np.float32)
    bad[3] = np.nan
    with pytest.raises(ValueError, match="^DtecEnv::map_action: NaN in actor output at index 3$"):
        env.step(bad)
    assert env.slot == 0  # nothing was executed


def test_bad_seed_and_rounds(config):
    with pytest.raises(ValueError, match="seed"):
        dtec.Env(config, seed=-1)
    with pytest.raises(ValueError, match="rounds"):
        dtec.Env(config, rounds=0)
    with pytest.raises(dtec.InputError, match="too many for one episode"):
        dtec.Env(config, rounds=30_000_000)
    with pytest.raises(ValueError, match="seeds: expected 2 seeds, got 1"):
        dtec.VectorEnv(2, config, seeds=[1], rounds=1)


def test_vector_actions_shape(config):
    v = dtec.VectorEnv(2, config, rounds=1)
    v.reset()
    with pytest.raises(ValueError, match=r"expected shape \(2, 16\), got \(16,\)"):
        v.step(np.zeros(16, np.float32))


def test_callable_policy_name_checks(config, tmp_path):
    with pytest.raises(dtec.InputError, match="needs name="):
        dtec.run(config, policy=lambda o: np.zeros(16, np.float32), rounds=1, out=str(tmp_path / "a"))
    with pytest.raises(dtec.InputError, match="built-in"):
        dtec.run(config, policy=lambda o: np.zeros(16, np.float32), rounds=1,
                 out=str(tmp_path / "b"), name="avg2k")


def test_python_policy_names_are_not_built_in_names(config, tmp_path):
    dtec.run(config, policy=lambda o: np.zeros(16, np.float32), rounds=1, out=tmp_path / "a",
             name="zeros-agent")
    with pytest.raises(dtec.InputError, match="'zeros-agent' is a Python policy"):
        dtec.run(config, policy="zeros-agent", rounds=1, out=tmp_path / "b")
    with pytest.raises(dtec.InputError, match="'zeros-agent' is a Python policy"):
        dtec.policy("zeros-agent", dtec.Env(config, rounds=1))
