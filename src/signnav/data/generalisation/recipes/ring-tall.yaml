format: signnav-recipe/1
name: ring-tall
title: Ring Tall
group: large
size: [200, 120]
seed: 1004
layout:
  kind: office
  params: {ring: [14, 182, 14, 102], width: 4, cross: false}
rooms: {depth: 12, min_depth: 6, width: [7, 11]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 301}
signs: {density: 0.8, style: "arrows"}
defaults: {view: 31, horizon: 2000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
