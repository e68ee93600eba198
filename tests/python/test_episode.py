# efsim.run_episode gives the numbers efsim run writes, for the same seed.
import numpy as np
import pytest

import efsim
from conftest import WORLD, efsim_run


@pytest.mark.parametrize("env,seed,policy", [("no-low-normal", 3, "modia"), ("no-high-aggressive", 5, "modia"),
                                             ("yes-med-cautious", 1, "always-go")])
def test_metrics_equal_the_cli(tmp_path, world, prior, env, seed, policy):
    cli, trace_csv = efsim_run(tmp_path, env, seed, policy)
    ep = efsim.run_episode(world, env, seed, model=prior, policy=policy)
    assert ep.outcome == cli["outcome"]
    for k, v in cli["metrics"].items():
        assert ep.metrics[k] == (v if v is not None else np.inf), k
    # The whole files, byte for byte (same writer, same world path).
    assert ep.trace_csv() == trace_csv
    assert len(ep.trace["t"]) == trace_csv.count("\n") - 1
    assert ep.trace["t"].dtype == np.float64 and ep.trace["action"].dtype == np.int64


def test_world_path_and_default_model(tmp_path):
    cli, _ = efsim_run(tmp_path, "no-low-normal", 0)
    ep = efsim.run_episode(WORLD, "no-low-normal", 0)  # path and prior by default
    assert ep.episode_json() == (tmp_path / "no-low-normal-0-modia" / "episode.json").read_text()
    assert ep.metrics["min_distance"] == cli["metrics"]["min_distance"]


def test_environments_listed(world):
    envs = world.environments()
    assert len(envs) == 18 and envs[1] == "no-low-normal"


def test_errors_raise_with_the_library_messages(world):
    with pytest.raises(ValueError, match="bad density 'huge'"):
        efsim.run_episode(world, "no-huge-normal", 0)
    with pytest.raises(ValueError, match="unknown ego policy 'random'"):
        efsim.run_episode(world, "no-low-normal", 0, policy="random")
    with pytest.raises(RuntimeError, match="nowhere.xml"):
        efsim.load_world("nowhere.xml")
