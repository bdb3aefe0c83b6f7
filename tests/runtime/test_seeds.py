"""wbm_gen.runtime.seeds: one episode seed per (run seed, task key, episode), the perception's stream apart."""

from __future__ import annotations

import numpy as np

from wbm_gen.runtime.seeds import episode_seed, layout_generator, perception_generator, task_generator, task_number


def test_the_seeds_of_datasets_made_before_the_one_formula_are_kept():
    # what 'wbm-gen demos' recorded for these episodes at d218478 (meta/wbm_gen/episodes.jsonl, 'seed'), when
    # the formula lived in demos/produce.py: the synthetic demonstrations stay byte for byte what they were
    assert episode_seed(0, "tier1/task_001", 0) == 901243215
    assert episode_seed(5, "tier3/task_007", 2) == 2261470357
    assert episode_seed(0, "odd-name", 1) == 458260471


def test_an_episode_seed_depends_on_the_run_seed_the_task_key_and_the_episode_only():
    seeds = {episode_seed(s, f"tier{t}/task_{n:03d}", i) for s in (0, 1) for t in (1, 2) for n in (1, 2, 10)
             for i in range(4)}
    assert len(seeds) == 2 * 2 * 3 * 4  # every (seed, tier, task, episode) its own stream
    assert all(0 <= v < 2**32 for v in seeds)  # what gymnasium's reset(seed=...) takes
    assert episode_seed(None, "tier1/task_001", 0) == episode_seed(0, "tier1/task_001", 0)  # no seed: seed 0
    assert episode_seed(3, "tier1/task_001") == episode_seed(3, "tier1/task_001", 0)  # a run is episode 0
    assert task_number("tier3/task_007") == 7 and task_number("tier2/task_1000") == 1000
    assert task_number("odd-name") == task_number("odd-name") > 0  # a stable number, not hash()


def test_the_perception_and_the_layout_draw_apart_from_the_environment_and_reproducibly():
    seed = episode_seed(2, "tier1/task_001", 0)
    env = np.random.default_rng(seed).normal(size=4)  # what the env's reset(seed=...) and the random policy use
    for stream in (perception_generator, layout_generator):
        a, b = stream(seed).normal(size=4), stream(seed).normal(size=4)
        assert np.array_equal(a, b)
        assert not np.allclose(a, env)
        assert not np.allclose(a, stream(seed + 1).normal(size=4))
    assert not np.allclose(perception_generator(seed).normal(size=4), layout_generator(seed).normal(size=4))


def test_a_generated_task_draws_from_its_seed_tier_and_index():
    first = task_generator(1, 4, 7).integers(2**62, size=3)
    assert np.array_equal(first, task_generator(1, 4, 7).integers(2**62, size=3))
    others = [task_generator(*k).integers(2**62, size=3) for k in ((2, 4, 7), (1, 3, 7), (1, 4, 8))]
    assert not any(np.array_equal(first, o) for o in others)
