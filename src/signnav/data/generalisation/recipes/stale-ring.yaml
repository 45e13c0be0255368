format: signnav-recipe/1
name: stale-ring
title: Stale Ring
group: large
size: [110, 200]
seed: 10002
layout:
  kind: office
  params: {ring: [14, 92, 14, 182], width: 4, cross: false}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
signs: {density: 1.0, style: "compound", misleading: 0.5}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
