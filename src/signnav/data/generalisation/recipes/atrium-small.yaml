format: signnav-recipe/1
name: atrium-small
title: Atrium Small
group: large
size: [60, 70]
seed: 4004
layout:
  kind: courtyard
  params: {ring: [12, 44, 12, 54], width: 3, spurs: ["S"]}
rooms: {depth: 8, min_depth: 4, width: [4, 6]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 1}
  - {wings: ["spur-s"], scheme: "odd-even", start: 51}
signs: {density: 1.0, style: "unicode"}
defaults: {view: 15, horizon: 1000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
