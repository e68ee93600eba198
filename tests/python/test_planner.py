# The planner from Python: .pomdp round trip, QMDP, belief updates, learning
# and the Experience Filter, against the C++ results they wrap.
import numpy as np
import pytest

import efsim


def test_pomdp_round_trip_and_qmdp(tmp_path):
    m = efsim.stop_uncontrolled()
    assert (m.num_states, m.num_actions, m.num_observations) == (192, 3, 192)
    path = tmp_path / "prior.pomdp"
    m.save(str(path))
    back = efsim.load_pomdp(str(path))
    assert back.to_text() == m.to_text()
    p1, p2 = efsim.solve_qmdp(m), efsim.solve_qmdp(back)
    np.testing.assert_array_equal(p1.alpha, p2.alpha)
    b = efsim.BeliefUpdater.uniform(m.num_states)
    assert p1.action(b) == int(np.argmax(p1.values(b)))
    with pytest.raises(RuntimeError, match="x.pomdp:1"):
        efsim.parse_pomdp("garbage: 1\n", "x.pomdp")


def test_belief_update_is_bayes(tmp_path):
    # Two states, one action, two observations, hand-computed posterior.
    text = ("discount: 0.9\nvalues: reward\nstates: 2\nactions: 1\nobservations: 2\n"
            "T: * : 0 : 0 0.5\nT: * : 0 : 1 0.5\nT: * : 1 : 1 1.0\n"
            "O: * : 0 : 0 0.8\nO: * : 0 : 1 0.2\nO: * : 1 : 0 0.3\nO: * : 1 : 1 0.7\nR: * : * : * : * 0\n")
    m = efsim.parse_pomdp(text, "two.pomdp")
    u = efsim.BeliefUpdater(m)
    post, fallback = u.update(np.array([1.0, 0.0]), 0, 0)
    # prediction (0.5, 0.5); times Z(o=0) (0.8, 0.3) -> (0.4, 0.15) / 0.55
    np.testing.assert_allclose(post, [0.4 / 0.55, 0.15 / 0.55])
    assert not fallback
    np.testing.assert_allclose(u.predict(np.array([1.0, 0.0]), 0), [0.5, 0.5])


def test_learn_and_filter(world, prior):
    hist = {env: [efsim.run_episode(world, env, s, model=prior).history for s in range(2)]
            for env in ("no-low-normal", "no-high-normal")}
    learned = [efsim.learn(env, h) for env, h in hist.items()]
    assert all(f.kind == "learned" and f.num_transitions > 0 for f in learned)
    weights, model = efsim.experience_filter(learned, "no-med-normal")
    # Medium density lies nearer low than high (Gaussian kernel over the
    # environments' coordinates): more weight on low, summing to 1.
    assert weights.sum() == pytest.approx(1.0)
    assert weights[0] > weights[1] > 0
    assert model.kind == "filtered" and model.env == "no-med-normal"
    weights, _ = efsim.experience_filter(learned, "no-low-normal", method="nearest")
    np.testing.assert_array_equal(weights, [1.0, 0.0])
    pomdp = model.to_pomdp()
    ep = efsim.run_episode(world, "no-med-normal", 0, model=pomdp)
    assert ep.outcome in ("goal", "collision", "deadlock", "timeout")
    with pytest.raises(ValueError, match="unknown filter method .bogus."):
        efsim.experience_filter(learned, "no-low-normal", method="bogus")


def test_render_frame(world, prior):
    env = efsim.Env(world, "no-low-normal", model=prior, render_size=(320, 180))
    env.reset(seed=0)
    for _ in range(20):
        env.step(None)
    img = env.render()
    assert img.shape == (180, 320, 4) and img.dtype == np.uint8
    assert len(np.unique(img.reshape(-1, 4), axis=0)) > 3  # road, buildings, cars: not a blank frame
