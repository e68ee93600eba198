"""A Gymnasium-shaped environment over efsim's step-wise episode (no
dependency on gymnasium: Debian 12 has no package). Same reset/step contract
as gymnasium.Env; the spaces are small descriptive classes with the same
fields (n, low/high/shape/dtype) and contains()/sample().

Observation (what the ego perceives, nothing from ground truth):
    visibility            float in [0, 1], share of sight samples visible
    clear_line_of_sight   bool
    ego_position          int, 0 before / 1 at / 2 inside / 3 after (the junction)
    rivals                int64 array (n, 7), one row per perceived rival, by id:
                          id, ego_pos, rival_pos, blocking (0 yes/1 no),
                          aggressiveness (0..2), line of sight (0 yes/1 no),
                          observation index (the POMDP's o, 0..191)
    rivals_measured       float64 array (n, 3): noisy x, y (m), speed (m/s)
Action: Discrete(3), 0 stop / 1 edge / 2 go, or None to let the built-in
policy (MODIA or always-go) choose; then info["decision"] holds every DC.
Reward: REWARD_GOAL on reaching the goal, REWARD_COLLISION on a collision,
0 otherwise (the simulator's own outcome; shape your own from info).
terminated: goal or collision. truncated: deadlock or the time limit.
"""
import random as _random

import numpy as np

from . import _efsim

REWARD_GOAL = 1.0
REWARD_COLLISION = -1.0


class Discrete:
    """Integers 0 .. n-1 (gymnasium.spaces.Discrete's fields)."""

    def __init__(self, n, labels=()):
        self.n, self.labels, self.shape, self.dtype = n, tuple(labels), (), np.int64

    def contains(self, x):
        return isinstance(x, (int, np.integer)) and 0 <= int(x) < self.n

    def sample(self, rng=_random):
        return rng.randrange(self.n)

    def __repr__(self):
        return f"Discrete({self.n})"


class Box:
    """Arrays in [low, high] of a shape (gymnasium.spaces.Box's fields)."""

    def __init__(self, low, high, shape=(), dtype=np.float64):
        self.low, self.high, self.shape, self.dtype = low, high, tuple(shape), dtype

    def contains(self, x):
        a = np.asarray(x)
        return a.shape == self.shape and bool(np.all(a >= self.low)) and bool(np.all(a <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {np.dtype(self.dtype).name})"


class Sequence:
    """A variable number of rows, each described by `row` (one per perceived rival)."""

    def __init__(self, row, dtype):
        self.row, self.dtype = row, dtype

    def contains(self, x):
        a = np.asarray(x)
        return a.ndim == 2 and a.shape[1] == len(self.row)

    def __repr__(self):
        return f"Sequence({self.row})"


class Env:
    """efsim's T-intersection as a Gymnasium-style Env driving the ego.

    env = efsim.Env("worlds/t_intersection.xml", "no-low-normal")
    obs, info = env.reset(seed=3)
    while True:
        obs, reward, terminated, truncated, info = env.step(None)  # MODIA drives
        if terminated or truncated: break
    """

    metadata = {"render_modes": ["rgb_array"]}
    action_space = Discrete(3, _efsim.ACTIONS)
    observation_space = {
        "visibility": Box(0.0, 1.0),
        "clear_line_of_sight": Discrete(2),
        "ego_position": Discrete(4, _efsim.POSITIONS),
        "rivals": Sequence(("id", "ego_pos", "rival_pos", "blocking", "aggressiveness", "line_of_sight",
                            "observation"), np.int64),
        "rivals_measured": Sequence(("x", "y", "speed"), np.float64),
    }

    def __init__(self, world, env, model=None, policy="modia", render_size=(640, 360)):
        from . import _as_model, _as_world
        self.world = _as_world(world)
        self.env = env
        self.model = _as_model(model)
        self.policy = policy
        self.render_size = render_size
        self.stepper = None
        self._seed = 0
        self.world.environments()  # noqa: B018 (fail early on a bad world)

    def reset(self, seed=None, options=None):
        """Starts an episode; seed as efsim run --seed (None: the next one)."""
        if seed is not None:
            self._seed = int(seed)
        else:
            self._seed += 1
        self.stepper = _efsim.Stepper(self.world, self.env, self._seed, self.model, self.policy)
        return self.stepper.observe(), {"seed": self._seed, "time": self.stepper.time}

    def step(self, action):
        """One 0.05 s step. action: 0/1/2 or None (the built-in policy decides)."""
        if self.stepper is None:
            raise RuntimeError("Env.step() before reset()")
        info = {}
        if action is None:
            decision = self.stepper.decide()
            action = self.stepper.policy_action()
            info["decision"] = decision
            info["components"] = self.stepper.components
        elif not self.action_space.contains(action):
            raise ValueError(f"action: want 0 (stop), 1 (edge) or 2 (go), got {action!r}")
        info["applied"] = self.stepper.advance(int(action))
        info["time"] = self.stepper.time
        done = self.stepper.done
        outcome = self.stepper.outcome if done else None
        info["outcome"] = outcome
        terminated = outcome in ("goal", "collision")
        truncated = outcome in ("deadlock", "timeout")
        reward = REWARD_GOAL if outcome == "goal" else REWARD_COLLISION if outcome == "collision" else 0.0
        if done:
            info["metrics"] = self.stepper.metrics
            obs = self.stepper.last_observation()  # nothing is sensed after the end
        else:
            obs = self.stepper.observe()
        return obs, reward, terminated, truncated, info

    def episode(self):
        """The episode so far as an efsim.Episode (metrics, trace, history)."""
        return self.stepper.episode()

    def render(self):
        """The current frame as an RGBA uint8 array (height, width, 4)."""
        w, h = self.render_size
        return self.stepper.render(w, h)

    def close(self):
        self.stepper = None
