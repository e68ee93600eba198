#!/usr/bin/python3
"""Steps per second from Python: efsim.run_episode (the loop in C++) against
the Gymnasium-shaped Env driven by MODIA (one Python call per 0.05 s step).
    PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_step.py [EPISODES]
"""
import sys
import time

import efsim

episodes = int(sys.argv[1]) if len(sys.argv) > 1 else 20
world = efsim.load_world("worlds/t_intersection.xml")
prior = efsim.prior_model()
t = time.perf_counter()
n = sum(len(efsim.run_episode(world, "no-high-aggressive", s, model=prior).trace["t"]) for s in range(episodes))
a = time.perf_counter() - t
env = efsim.Env(world, "no-high-aggressive", model=prior)
t = time.perf_counter()
m = 0
for s in range(episodes):
    env.reset(seed=s)
    while True:
        _, _, terminated, truncated, _ = env.step(None)
        m += 1
        if terminated or truncated:
            break
b = time.perf_counter() - t
print(f"no-high-aggressive, {episodes} seeds: run_episode {n / a:.0f} steps/s, Env.step(None) {m / b:.0f} steps/s "
      f"({m} steps)")
