"""efsim from Python: worlds and episodes, a Gymnasium-shaped step-wise Env,
the planner (POMDP files, QMDP, belief updates, MODIA, learning, the
Experience Filter) and rendering to NumPy. A thin layer over the C++ libraries
(efsim._efsim); see README "Using efsim from C++ and Python".

    import efsim
    world = efsim.load_world("worlds/t_intersection.xml")
    ep = efsim.run_episode(world, "no-low-normal", seed=3)
    ep.outcome, ep.metrics["min_distance"], ep.trace["speed"]
"""
from ._efsim import (ACTIONS, AGGRESSIVENESS, POSITIONS, BeliefUpdater, Episode, History, Model, ModelFile,
                     Modia, Pomdp, QmdpPolicy, Stepper, World, experience_filter, learn, load_model,
                     load_model_file, load_pomdp, load_world, model_from_pomdp, parse_pomdp, prior_model,
                     read_histories, solve_qmdp, stop_uncontrolled, write_histories)
from ._efsim import _run_episode
from .env import Box, Discrete, Env, Sequence

__all__ = ["ACTIONS", "AGGRESSIVENESS", "POSITIONS", "BeliefUpdater", "Box", "Discrete", "Env", "Episode",
           "History", "Model", "ModelFile", "Modia", "Pomdp", "QmdpPolicy", "Sequence", "Stepper", "World",
           "experience_filter", "learn", "load_model", "load_model_file", "load_pomdp", "load_world",
           "model_from_pomdp", "parse_pomdp", "prior_model", "read_histories", "run_episode", "solve_qmdp",
           "stop_uncontrolled", "write_histories"]


def _as_world(world):
    return load_world(world) if isinstance(world, str) else world


def _as_model(model):
    if model is None:
        return prior_model()
    if isinstance(model, str):
        return load_model(model)
    if isinstance(model, Pomdp):
        return model_from_pomdp(model)
    return model


def run_episode(world, env, seed, model=None, policy="modia"):
    """One closed-loop episode, the same numbers as `efsim run`.

    world: a World or a world file path; env: e.g. "no-low-normal"; model: None
    (the prior), a JSON model file path, a Pomdp or a Model; policy: "modia" or
    "always-go". Returns an Episode (outcome, metrics, trace as NumPy arrays,
    history). Releases the GIL while the episode runs.
    """
    return _run_episode(_as_world(world), env, int(seed), _as_model(model), policy)
