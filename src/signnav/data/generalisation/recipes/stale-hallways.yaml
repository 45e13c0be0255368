format: signnav-recipe/1
name: stale-hallways
title: Stale Hallways
group: large
size: [140, 180]
seed: 10004
layout:
  kind: ladder
  params: {rails: [16, 62, 108], rungs: [30, 90, 150], width: 4}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["rail1"], scheme: "odd-even", start: 101}
  - {wings: ["rail2"], scheme: "odd-even", start: 201}
  - {wings: ["rail3"], scheme: "odd-even", start: 301}
  - {wings: ["rung1", "rung2", "rung3"], scheme: "odd-even", start: 401}
signs: {density: 1.0, style: "short", misleading: 0.3}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
