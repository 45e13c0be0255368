format: signnav-recipe/1
name: jumps-h
title: Jumps H
group: large
size: [120, 140]
seed: 8001
layout:
  kind: h
  params: {west: 24, east: 112, bar: 58, width: 4}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west"], scheme: "odd-even", start: 101}
  - {wings: ["bar"], scheme: "odd-even", start: 151}
  - {wings: ["east"], scheme: "odd-even", start: 171}
signs: {density: 0.9, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
