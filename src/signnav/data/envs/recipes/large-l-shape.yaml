format: signnav-recipe/1
name: large-l-shape
title: Large L-Shape
group: large
size: [93, 244]
seed: 9324
layout:
  kind: l
  params: {wing: 14, arms: [40, 76], width: 4, connectors: [88, 156, 224]}
rooms: {depth: 12, min_depth: 6, width: [6, 10]}
numbering:
  - {wings: [wing, arm1], scheme: odd-even, start: 101, prefix: "4-"}
  - {wings: [arm2], scheme: odd-even, start: 201, prefix: "4-"}
signs: {density: 0.6, style: arrows}
defaults: {view: 31, horizon: 2000}
episodes: {count: 10, seed: 22, min_fraction: 0.25}
