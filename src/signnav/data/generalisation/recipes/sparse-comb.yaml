format: signnav-recipe/1
name: sparse-comb
title: Sparse Comb
group: large
size: [200, 120]
seed: 9001
layout:
  kind: t
  params: {main: 58, branches: [40, 100, 160], width: 4}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 101}
  - {wings: ["branch1-west", "branch1-east"], scheme: "odd-even", start: 201}
  - {wings: ["branch2-west", "branch2-east"], scheme: "odd-even", start: 301}
  - {wings: ["branch3-west", "branch3-east"], scheme: "odd-even", start: 401}
signs: {density: 0.3, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
