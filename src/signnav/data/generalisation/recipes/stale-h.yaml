format: signnav-recipe/1
name: stale-h
title: Stale H
group: large
size: [120, 140]
seed: 10003
layout:
  kind: h
  params: {west: 24, east: 112, bar: 58, width: 4}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west"], scheme: "odd-even", start: 101}
  - {wings: ["bar"], scheme: "odd-even", start: 201}
  - {wings: ["east"], scheme: "odd-even", start: 301}
signs: {density: 1.0, style: "compass", misleading: 0.5}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
