format: signnav-recipe/1
name: atrium-square
title: Atrium Square
group: large
size: [100, 100]
seed: 4001
layout:
  kind: courtyard
  params: {ring: [20, 76, 20, 76], width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
signs: {density: 1.0, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
