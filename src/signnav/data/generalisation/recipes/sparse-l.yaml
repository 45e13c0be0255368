format: signnav-recipe/1
name: sparse-l
title: Sparse L
group: large
size: [100, 220]
seed: 9004
layout:
  kind: l
  params: {wing: 16, arms: [40, 80], width: 4, connectors: [120, 190]}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["wing", "arm1"], scheme: "odd-even", start: 101}
  - {wings: ["arm2", "link1", "link2"], scheme: "odd-even", start: 201}
signs: {density: 0.3, style: "unicode"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
