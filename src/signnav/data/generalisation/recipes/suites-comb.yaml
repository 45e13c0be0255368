format: signnav-recipe/1
name: suites-comb
title: Suites Comb
group: large
size: [200, 120]
seed: 7002
layout:
  kind: t
  params: {main: 58, branches: [50, 120], width: 4}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 301}
  - {wings: ["branch1-west"], scheme: "suite", start: 410}
  - {wings: ["branch1-east"], scheme: "suite", start: 420}
  - {wings: ["branch2-west"], scheme: "suite", start: 430}
  - {wings: ["branch2-east"], scheme: "suite", start: 440}
signs: {density: 0.8, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
