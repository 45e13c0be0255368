format: signnav-recipe/1
name: suites-h
title: Suites H
group: large
size: [100, 140]
seed: 7001
layout:
  kind: h
  params: {west: 24, east: 112, bar: 48, width: 4}
rooms: {depth: 13, min_depth: 6, width: [8, 11]}
numbering:
  - {wings: ["west"], scheme: "suite", start: 100}
  - {wings: ["bar"], scheme: "odd-even", start: 111}
  - {wings: ["east"], scheme: "suite", start: 200}
signs: {density: 0.9, style: "words"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
