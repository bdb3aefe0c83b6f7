# Tier rules as the paper states them (section "The WorkBenchMark"): brick
# counts only. The release disagrees for tier 2 (20 tasks have 2 bricks).
name: paper
tiers:
  1: {bricks: [2, 2]}
  2: {bricks: [3, 5]}
  3: {bricks: [3, 12]}
  4: {bricks: [3, 12]}
