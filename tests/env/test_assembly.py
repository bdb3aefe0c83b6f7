"""The environment: Gymnasium's own checker, determinism, the observation spec, budgets, never rendering in state mode."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

import gymnasium as gym
import wbm_gen.env
from wbm_gen.env.assembly import CAMERAS, PROPRIO, AssemblyEnv, step_budget
from wbm_gen.model.errors import UsageError


@pytest.mark.parametrize("mode", ["state", "rgb"])
def test_gymnasium_check_env_passes(tier1, mode):
    # the checker resets with seeds, compares the observations of equal seeds, samples actions from the
    # space and checks every observation against the space: it raises on any mismatch
    env = AssemblyEnv(task=tier1, obs_mode=mode, image_size=32)
    check_env(env, skip_render_check=False)
    obs, _ = env.reset(seed=0)
    if mode == "rgb":
        # the agent view sees a scene (table, plates, bricks, arm), not one flat colour
        assert obs["agentview_image"].std() > 5 and obs["eye_in_hand_image"].std() > 5
    env.close()


def test_registered_on_import(tier1):
    assert wbm_gen.env.ENV_ID == "wbm_gen/Assembly-v0"
    env = gym.make("wbm_gen/Assembly-v0", task=str(tier1), obs_mode="state")
    assert isinstance(env.unwrapped, AssemblyEnv)
    env.close()


def _rollout(path, seed, actions):
    env = AssemblyEnv(task=path, obs_mode="state", perception="noisy")
    obs, _ = env.reset(seed=seed)
    out, rewards = [obs], []
    for a in actions:
        obs, r, *_ = env.step(a)
        out.append(obs)
        rewards.append(r)
    return out, rewards


def test_same_seed_and_actions_give_identical_observations_and_rewards(tier1):
    actions = np.random.default_rng(5).uniform(-1, 1, (25, 7))
    a, ra = _rollout(tier1, 3, actions)
    b, rb = _rollout(tier1, 3, actions)
    assert ra == rb
    for oa, ob in zip(a, b):
        assert oa.keys() == ob.keys()
        for k in oa:
            assert np.array_equal(oa[k], ob[k]), k
    # the seed matters (the noisy perception draws from it): another seed perceives the bricks elsewhere,
    # so the equality above is not a test that cannot fail
    c, _ = _rollout(tier1, 4, actions[:1])
    assert not np.array_equal(a[0]["bricks_pos"], c[0]["bricks_pos"])


def test_state_mode_never_renders(tier1, monkeypatch):
    from wbm_gen.env.episode import PolicyEpisode

    def boom(*args, **kwargs):
        raise AssertionError("state mode rendered")

    monkeypatch.setattr(PolicyEpisode, "images", boom)
    env = AssemblyEnv(task=tier1, obs_mode="state")
    obs, info = env.reset(seed=0)
    for _ in range(3):
        obs, *_ = env.step(np.zeros(7))
    assert not any(k.endswith("_image") for k in obs)


def _fresh_pictures(episode, depth=True, segmentation=True):
    """The episode's pictures now from a renderer made for its own model, as mujoco.Renderer draws them."""
    import mujoco

    r = mujoco.Renderer(episode.scene.model, height=episode.height, width=episode.width)
    out = {}
    for cam in CAMERAS:
        r.update_scene(episode.scene.data, camera=cam)
        out[f"{cam}_image"] = r.render()
        r.enable_depth_rendering()
        out[f"{cam}_depth"] = r.render()[..., None]
        r.disable_depth_rendering()
        r.enable_segmentation_rendering()
        out[f"{cam}_segmentation"] = r.render()[..., :1]
        r.disable_segmentation_rendering()
    r.close()
    return out


def test_the_renderer_kept_across_resets_draws_what_a_new_one_draws(dataset, tier1):
    """The env keeps its cameras' renderer from one episode to the next while the scene renders alike (the same
    task, jittered); its pictures are a fresh renderer's pixel for pixel, and another task gets a new renderer."""
    other = dataset / "ground_truth" / "tier1" / "task_002.yaml"
    env = AssemblyEnv(tasks=[tier1, other], obs_mode="rgb", image_size=(40, 48), depth=True, segmentation=True,
                      jitter=True)
    env.reset(seed=0, options={"task": "tier1/task_001"})
    first = env._cameras._renderer
    for seed, task in ((1, "tier1/task_001"), (2, "tier1/task_001"), (3, "tier1/task_002")):
        obs, _ = env.reset(seed=seed, options={"task": task})
        for _ in range(3):
            obs, *_ = env.step(np.random.default_rng(seed).uniform(-1, 1, 7))
        assert (env._cameras._renderer is first) is (task == "tier1/task_001"), seed
        for k, picture in _fresh_pictures(env.episode).items():
            assert np.array_equal(obs[k], picture), (seed, k)
    env.close()


def test_observation_keys_are_the_documented_spec(tier1):
    # the module docstring's table (and the README's) lists exactly these keys
    state = AssemblyEnv(task=tier1, obs_mode="state").observation_space
    rgb = AssemblyEnv(task=tier1, obs_mode="rgb", image_size=(24, 40), depth=True, segmentation=True).observation_space
    bricks = {"bricks_pos", "bricks_yaw", "bricks_tilt", "bricks_present", "bricks_age"}
    assert set(state) == set(PROPRIO) | bricks
    cams = {f"{c}_{k}" for c in CAMERAS for k in ("image", "depth", "segmentation")}
    assert set(rgb) == set(PROPRIO) | cams
    assert rgb["agentview_image"].shape == (24, 40, 3) and rgb["eye_in_hand_depth"].shape == (24, 40, 1)
    # tier1/task_001 has two bricks: two rows
    assert state["bricks_pos"].shape == (2, 3)


def test_reset_info_and_first_metrics(tier1):
    env = AssemblyEnv(task=tier1, obs_mode="state", reward_type="dense")
    obs, info = env.reset(seed=0)
    assert info["task"]["key"] == "tier1/task_001" and info["task"]["tier"] == 1
    assert [b["name"] for b in info["bricks"]] == ["4x2_brick_1", "4x2_brick_2"]
    assert info["instruction"].startswith("Build this structure of 2 Duplo bricks")
    # the bricks start on the pick plates: none placed, no connection realised
    assert info["bricks_placed"] == 0 and info["accuracy"] == 0.0 and not info["success"]
    # perceived (oracle) = the file's initial_blocks: 4x2_brick_1 at (0.3776, -0.114, 0.0495)
    assert np.allclose(obs["bricks_pos"][0], [0.3776, -0.114, 0.0495], atol=2e-4)
    assert list(obs["bricks_present"]) == [1, 1]
    _, r, term, trunc, step_info = env.step(np.zeros(7))
    assert (r, term, trunc) == (0.0, False, False) and step_info["step"] == 1


def test_truncated_exactly_at_the_budget(tier1):
    env = AssemblyEnv(task=tier1, obs_mode="state", max_steps=3)
    env.reset(seed=0)
    ends = [env.step(np.zeros(7))[3] for _ in range(3)]
    assert ends == [False, False, True]


#: The step budgets the README documents for tiers 1-4 (100 / 225 / 450 / 575 s at 20 Hz).
BUDGETS = {1: 2000, 2: 4500, 3: 9000, 4: 11500}


def test_tier_budgets_are_the_documented_ones():
    assert {t: step_budget(t) for t in BUDGETS} == BUDGETS
    assert step_budget(None) == 11500  # an untiered task gets the largest
    # the paper's profile carries the same budgets (it states brick counts only)
    assert {t: step_budget(t, "paper") for t in BUDGETS} == BUDGETS


def test_bad_arguments_are_usage_errors(tier1):
    with pytest.raises(UsageError, match="obs_mode"):
        AssemblyEnv(task=tier1, obs_mode="pixels")
    with pytest.raises(UsageError, match="exactly one"):
        AssemblyEnv()
    with pytest.raises(UsageError, match="max_bricks"):
        AssemblyEnv(task=tier1, max_bricks=1)
    with pytest.raises(UsageError, match="image_size"):
        AssemblyEnv(task=tier1, image_size=(0, 10))


def test_a_task_set_is_drawn_from_the_seed(dataset):
    gt = dataset / "ground_truth"
    env = AssemblyEnv(tasks=[gt / "tier1" / "task_001.yaml", gt / "tier2" / "task_001.yaml"], obs_mode="state")
    # the brick arrays have a row for each brick of the largest task: tier2/task_001 has three (a 4x2 and two
    # 2x2 bricks), tier1/task_001 two, as the files themselves list them
    assert [len(yaml.safe_load((gt / t / "task_001.yaml").read_text())["initial_blocks"])
            for t in ("tier1", "tier2")] == [2, 3]
    assert env.max_bricks == 3 and env.observation_space["bricks_pos"].shape == (3, 3)
    picks = []
    for seed in range(6):
        _, info = env.reset(seed=seed)
        picks.append(info["task"]["key"])
        _, again = env.reset(seed=seed)
        assert again["task"]["key"] == picks[-1]  # the same seed lays out the same task
    assert set(picks) == {"tier1/task_001", "tier2/task_001"}
    obs, info = env.reset(seed=0, options={"task": "tier2/task_001"})
    assert info["task"]["key"] == "tier2/task_001" and list(obs["bricks_present"]) == [1, 1, 1]
    assert env.max_steps == info["max_steps"] == BUDGETS[2]  # each episode has its own task's tier budget
    obs, info = env.reset(seed=0, options={"task": "tier1/task_001"})
    assert list(obs["bricks_present"]) == [1, 1, 0] and env.max_steps == BUDGETS[1]  # a padding row
    with pytest.raises(UsageError, match="no task"):
        env.reset(options={"task": "tier9/task_001"})
