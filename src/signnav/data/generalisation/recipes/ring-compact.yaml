format: signnav-recipe/1
name: ring-compact
title: Ring Compact
group: large
size: [60, 80]
seed: 1001
layout:
  kind: office
  params: {ring: [10, 46, 10, 66], width: 3, cross: false}
rooms: {depth: 6, min_depth: 3, width: [4, 6]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
signs: {density: 0.8, style: "words"}
defaults: {view: 15, horizon: 1000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
