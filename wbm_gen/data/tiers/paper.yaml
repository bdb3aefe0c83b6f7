# Tier rules as the paper states them (section "The WorkBenchMark"): brick
# counts only. The release disagrees for tier 2 (20 tasks have 2 bricks).
# env.max_steps: the environment's step budgets, the released profile's (measured there).
name: paper
tiers:
  1: {bricks: [2, 2], env: {max_steps: 2000}}
  2: {bricks: [3, 5], env: {max_steps: 4500}}
  3: {bricks: [3, 12], env: {max_steps: 9000}}
  4: {bricks: [3, 12], env: {max_steps: 11500}}
