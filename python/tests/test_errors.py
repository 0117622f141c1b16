"""Bad input raises ValueError (dtec.InputError for what the CLI reports as
bad input, with the CLI's message text)."""
import os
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


def test_unknown_algorithm_has_the_cli_message_with_the_python_name(config, dtec_binary,
                                                                   tmp_path):
    # The message lists the built-in names: a callable's run adds its row to
    # its own table only (a fresh interpreter all the same, so that nothing
    # run before can matter).
    code = ("import dtec, sys\n"
            "try:\n"
            f"    dtec.run({config!r}, policy='nope', rounds=1, out={str(tmp_path / 'r')!r})\n"
            "except dtec.InputError as e:\n"
            "    sys.stdout.write(str(e))\n")
    got = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    cli = cli_message(dtec_binary, "run", "--config", config, "--algorithm", "nope",
                      "--rounds", "1", "--out", str(tmp_path / "x"))
    assert cli.startswith("--algorithm: unknown algorithm 'nope'")
    assert got == "policy: " + cli[len("--algorithm: "):]
    with pytest.raises(dtec.InputError, match="^name: unknown algorithm 'nope'"):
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
    with pytest.raises(ValueError, match="^EdgeState::map_action: NaN in actor output at index 3$"):
        env.step(bad)
    assert env.slot == 0  # nothing was executed


def test_bad_seed_and_rounds(config):
    with pytest.raises(ValueError, match="seed"):
        dtec.Env(config, seed=-1)
    with pytest.raises(ValueError, match="rounds"):
        dtec.Env(config, rounds=0)
    with pytest.raises(dtec.InputError, match="too many for one run"):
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


def _message(call):
    with pytest.raises(dtec.InputError) as e:
        call()
    return str(e.value)


def test_messages_name_the_python_arguments_not_the_cli_flags(config, tmp_path):
    """The episode builder's checks name each argument as the Python call
    spells it (rounds, policy, profile; dtec.policy's name)."""
    out = str(tmp_path / "r")
    cases = [
        # dtec.run without rounds, as `dtec run` without --rounds
        (lambda: dtec.run(config, policy="avg2k", out=out),
         "rounds is required: a positive number of rounds"),
        (lambda: dtec.run(config, policy="avg2k", rounds=-2, out=out),
         "rounds=-2: expected a positive number of rounds"),
        (lambda: dtec.Env(config, rounds=0), "rounds is required"),
        (lambda: dtec.Env(config, rounds=30_000_000),
         "rounds=30000000: 3000000000 slots of 100 per round are too many for one run"),
        (lambda: dtec.run(config, policy="avg2k", rounds=30_000_000, out=out),
         "rounds=30000000: 3000000000 slots"),
        (lambda: dtec.run(config, policy="nope", rounds=1, out=out),
         "policy: unknown algorithm 'nope'"),
        (lambda: dtec.policy("nope", dtec.Env(config, rounds=1)),
         "name: unknown algorithm 'nope'"),
        (lambda: dtec.run(config, policy="avg2k", rounds=1, out=out, profile="fast"),
         "profile: unknown agent profile 'fast' (expected paper, tuned, feedback or gated)"),
        (lambda: dtec.policy("avg2k", dtec.Env(config, rounds=1), profile="fast"),
         "profile: unknown agent profile 'fast'"),
        # The run's memory pre-flight names rounds too.
        (lambda: dtec.run(config, policy="avg", rounds=20_000_000, out=out,
                          overrides={"system.users": 1024,
                                     "system.user_placement": "extend_uniform"}),
         "slots: rounds=20000000 x system.slots_per_round = 100)"),
    ]
    for call, says in cases:
        m = _message(call)
        assert says in m, m
        for flag in ("--rounds", "--algorithm", "--policy", "--profile"):
            assert flag not in m, m
    assert not (tmp_path / "r").exists()  # refused before anything is written


def test_a_bad_dtec_kernels_is_refused_at_import():
    env = dict(os.environ, DTEC_KERNELS="avx1024")
    p = subprocess.run([sys.executable, "-c", "import dtec"], capture_output=True, text=True,
                       env=env)
    assert p.returncode != 0
    assert ('ImportError: DTEC_KERNELS: unknown kernel path "avx1024"; expected avx512, avx2 '
            'or generic') in p.stderr, p.stderr
