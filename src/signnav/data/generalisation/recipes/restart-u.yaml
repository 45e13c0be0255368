format: signnav-recipe/1
name: restart-u
title: Restart U
group: large
size: [140, 160]
seed: 8004
layout:
  kind: u
  params: {west: 20, east: 136, bar: 112, width: 4}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west"], scheme: "odd-even", start: 11}
  - {wings: ["bar"], scheme: "odd-even", start: 201}
  - {wings: ["east"], scheme: "odd-even", start: 61}
signs: {density: 0.9, style: "short"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
