# Shared fixtures of the Python suite (run by CTest: python3 -m pytest tests/python
# with PYTHONPATH=<build>/python, EFSIM_BINARY and EFSIM_SOURCE_DIR set).
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("EFSIM_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
WORLD = os.path.join(SOURCE_DIR, "worlds", "t_intersection.xml")


@pytest.fixture(scope="session")
def world():
    import efsim
    return efsim.load_world(WORLD)


@pytest.fixture(scope="session")
def prior():
    import efsim
    return efsim.prior_model()


def efsim_run(tmp_path, env, seed, policy="modia"):
    """efsim run for (env, seed): (episode.json as a dict, trace.csv text)."""
    out = tmp_path / f"{env}-{seed}-{policy}"
    subprocess.run([os.environ["EFSIM_BINARY"], "run", "--world", WORLD, "--env", env, "--seed", str(seed),
                    "--policy", policy, "--out", str(out)], check=True, capture_output=True)
    return json.loads((out / "episode.json").read_text()), (out / "trace.csv").read_text()
