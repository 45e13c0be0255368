format: signnav-recipe/1
name: jumps-hallways
title: Jumps Hallways
group: large
size: [90, 200]
seed: 8003
layout:
  kind: ladder
  params: {rails: [20, 66], rungs: [40, 160], width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["rail1"], scheme: "odd-even", start: 101}
  - {wings: ["rail2"], scheme: "odd-even", start: 301}
  - {wings: ["rung1", "rung2"], scheme: "odd-even", start: 251}
signs: {density: 0.8, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
