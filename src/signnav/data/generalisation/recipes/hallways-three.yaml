format: signnav-recipe/1
name: hallways-three
title: Three Hallways
group: large
size: [140, 180]
seed: 2004
layout:
  kind: ladder
  params: {rails: [16, 62, 108], rungs: [30, 150], width: 4}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["rail1"], scheme: "odd-even", start: 101}
  - {wings: ["rail2"], scheme: "odd-even", start: 201}
  - {wings: ["rail3"], scheme: "odd-even", start: 301}
  - {wings: ["rung1", "rung2"], scheme: "odd-even", start: 401}
signs: {density: 0.8, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
