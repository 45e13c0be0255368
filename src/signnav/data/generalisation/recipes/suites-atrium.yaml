format: signnav-recipe/1
name: suites-atrium
title: Suites Atrium
group: large
size: [130, 130]
seed: 7004
layout:
  kind: courtyard
  params: {ring: [30, 96, 30, 96], width: 4, spurs: ["N", "S"]}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 401}
  - {wings: ["spur-n"], scheme: "suite", start: 450}
  - {wings: ["spur-s"], scheme: "suite", start: 460}
signs: {density: 0.9, style: "compass"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
