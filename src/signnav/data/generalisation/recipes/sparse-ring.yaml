format: signnav-recipe/1
name: sparse-ring
title: Sparse Ring
group: large
size: [110, 200]
seed: 9002
layout:
  kind: office
  params: {ring: [14, 92, 14, 182], width: 4, cross: false}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
signs: {density: 0.25, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
