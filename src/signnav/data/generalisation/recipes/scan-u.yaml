format: signnav-recipe/1
name: scan-u
title: Scan U
group: noisy
size: [140, 160]
seed: 11003
layout:
  kind: u
  params: {west: 20, east: 135, bar: 111, width: 5}
rooms: {depth: 14, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["west", "bar", "east"], scheme: "odd-even", start: 101}
signs: {density: 0.8, style: "compass"}
noise: {ragged: 0.08, speckle: 0.004, blobs: 50, blob_size: [2, 5], gaps: 12, narrow: 0.3}
defaults: {view: 31, horizon: 4000}
episodes: {count: 5, seed: 3, min_fraction: 0.25}
