format: signnav-recipe/1
name: scan-atrium
title: Scan Atrium
group: noisy
size: [150, 150]
seed: 11001
layout:
  kind: courtyard
  params: {ring: [40, 106, 40, 106], width: 5, spurs: ["N", "S"]}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 101}
  - {wings: ["spur-n", "spur-s"], scheme: "odd-even", start: 201}
signs: {density: 0.8, style: "words"}
noise: {ragged: 0.08, speckle: 0.004, blobs: 40, blob_size: [2, 5], gaps: 12, narrow: 0.3}
defaults: {view: 31, horizon: 4000}
episodes: {count: 5, seed: 1, min_fraction: 0.25}
