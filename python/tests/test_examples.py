"""The examples of examples/python, at a size that takes seconds."""
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def run_example(name, *args):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    p = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / name), *args],
                       cwd=ROOT, env=env, capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_random_and_baselines(tmp_path):
    import dtec
    dtec.run(str(ROOT / "configs" / "paper.toml"), policy="avg", rounds=1, seed=1,
             out=tmp_path / "other")
    out = run_example("random_and_baselines.py", "--rounds", "1", "--out", str(tmp_path),
                      "--with", str(tmp_path / "other"))
    lines = out.splitlines()
    assert lines[1].startswith("| algorithm | reward")
    assert [l.split("|")[1].strip() for l in lines[3:]] == ["random", "avg2k", "dt-opt", "avg"]
    for name in ("random", "avg2k", "dt-opt"):
        assert json.loads((tmp_path / name / "run.json").read_text())["algorithm"] == name


def test_ddpg_torch(tmp_path):
    out = run_example("ddpg_torch.py", "--rounds", "1", "--num-envs", "2", "--eval-rounds", "1",
                      "--batch", "32", "--hidden", "16", "--updates-every", "4",
                      "--out", str(tmp_path / "ddpg"))
    assert "training round 1/1" in out
    run = json.loads((tmp_path / "ddpg" / "run.json").read_text())
    assert run["algorithm"] == "torch-ddpg" and run["rounds"] == 1
    assert (tmp_path / "ddpg" / "metrics.csv").read_text().count("\n") == 2
