format: signnav-recipe/1
name: shape-l
title: L Shape
group: large
size: [100, 130]
seed: 5002
layout:
  kind: l
  params: {wing: 16, arms: [78], width: 4, connectors: []}
rooms: {depth: 13, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["wing", "arm1"], scheme: "odd-even", start: 101}
signs: {density: 0.9, style: "compound"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
