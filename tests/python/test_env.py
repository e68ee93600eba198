# The Gymnasium-shaped Env: a step loop reproduces run_episode exactly, a
# custom Python agent drives the ego, MODIA's DCs can be inspected.
import numpy as np
import pytest

import efsim


def drive(env, seed, agent):
    obs, info = env.reset(seed=seed)
    steps, rewards = 0, []
    while True:
        obs, reward, terminated, truncated, info = env.step(agent(obs))
        steps += 1
        rewards.append(reward)
        if terminated or truncated:
            return steps, rewards, terminated, truncated, info


@pytest.mark.parametrize("env_name,seed,policy", [("no-low-normal", 3, "modia"), ("no-high-aggressive", 2, "modia"),
                                                  ("no-high-aggressive", 2, "always-go")])
def test_step_loop_reproduces_run_episode(world, prior, env_name, seed, policy):
    ref = efsim.run_episode(world, env_name, seed, model=prior, policy=policy)
    env = efsim.Env(world, env_name, model=prior, policy=policy)
    steps, rewards, terminated, truncated, info = drive(env, seed, lambda obs: None)
    ep = env.episode()
    assert ep.trace_csv() == ref.trace_csv()
    assert ep.episode_json() == ref.episode_json()
    assert steps == len(ref.trace["t"])
    assert info["outcome"] == ref.outcome
    assert terminated == (ref.outcome in ("goal", "collision"))
    assert truncated == (ref.outcome in ("deadlock", "timeout"))
    assert rewards[-1] == {"goal": 1.0, "collision": -1.0}.get(ref.outcome, 0.0)
    assert all(r == 0.0 for r in rewards[:-1])


def test_external_actions_equal_to_modia_reproduce_it(world, prior):
    # Choosing MODIA's action ourselves (from a separate Modia fed the
    # observations) gives the same episode: the Env adds nothing of its own.
    ref = efsim.run_episode(world, "no-low-normal", 3, model=prior)
    modia = efsim.Modia(prior.pomdp, prior.policy)
    env = efsim.Env(world, "no-low-normal", model=prior)
    obs, _ = env.reset(seed=3)
    prev, t = 0, 0.0
    while True:
        observed = [(int(r[0]), int(r[6])) for r in obs["rivals"]]
        d = modia.step(t, prev, observed, env.stepper.released)
        obs, _, terminated, truncated, info = env.step(d["action"])
        prev, t = info["applied"], info["time"]
        if terminated or truncated:
            break
    # num_dcs is 0 in the trace when the Env's own MODIA was not consulted,
    # everything else equal.
    got, want = env.episode().trace, ref.trace
    for col in ("t", "x", "y", "speed", "action", "visibility"):
        np.testing.assert_array_equal(got[col], want[col], err_msg=col)


def test_always_stop_agent(world, prior):
    env = efsim.Env(world, "no-low-normal", model=prior)
    steps, rewards, terminated, truncated, info = drive(env, 0, lambda obs: 0)
    ep = env.episode()
    # Never leaves the line: it drives up to it (the stop-sign manoeuvre
    # applies go until the line), stops there for good, and the episode ends
    # without reaching the goal (deadlock or time limit), no reward.
    assert not terminated and truncated
    assert info["outcome"] in ("deadlock", "timeout")
    actions = ep.trace["action"].tolist()
    first_stop = actions.index(0)
    assert set(actions[first_stop:]) == {0}
    assert set(ep.trace["ego_pos"].tolist()) <= {0, 1}  # before / at, never inside
    assert ep.trace["speed"][-1] < 0.05
    assert ep.metrics["time_taken"] < ep.metrics["total_time"]
    assert sum(rewards) == 0.0


def test_observations_are_percepts_and_dcs_are_inspectable(world, prior):
    env = efsim.Env(world, "no-high-aggressive", model=prior)
    obs, info = env.reset(seed=2)
    assert set(obs) == set(env.observation_space)
    seen_dc = False
    while True:
        assert env.observation_space["visibility"].contains(obs["visibility"])
        assert obs["rivals"].shape[1] == 7 and obs["rivals_measured"].shape == (len(obs["rivals"]), 3)
        obs, _, terminated, truncated, info = env.step(None)
        d = info["decision"]
        assert d["action"] in (0, 1, 2) and info["applied"] in (0, 1, 2)
        for dc in d["dcs"]:
            seen_dc = True
            assert dc["values"].shape == (3,)
            belief = info["components"][dc["rival_id"]]["belief"]
            assert belief.shape == (prior.pomdp.num_states,)
            assert belief.sum() == pytest.approx(1.0)
            # The DC's wanted action is the QMDP action on its belief.
            assert dc["wanted"] == int(np.argmax(prior.policy.values(belief)))
        if terminated or truncated:
            break
    assert seen_dc


def test_bad_action_and_step_after_end(world, prior):
    env = efsim.Env(world, "no-low-normal", model=prior)
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="want 0 \\(stop\\), 1 \\(edge\\) or 2 \\(go\\), got 7"):
        env.step(7)
    drive(env, 0, lambda obs: 2)
    with pytest.raises(RuntimeError, match="advance\\(\\) after the episode ended"):
        env.stepper.advance(0)
