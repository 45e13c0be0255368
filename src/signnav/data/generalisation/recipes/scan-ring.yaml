format: signnav-recipe/1
name: scan-ring
title: Scan Ring
group: noisy
size: [110, 200]
seed: 11002
layout:
  kind: office
  params: {ring: [14, 91, 14, 181], width: 5, cross: false}
rooms: {depth: 12, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["ring"], scheme: "odd-even", start: 601, prefix: "45-"}
signs: {density: 0.8, style: "compound"}
noise: {ragged: 0.08, speckle: 0.004, blobs: 40, blob_size: [2, 5], gaps: 12, narrow: 0.3}
defaults: {view: 31, horizon: 4000}
episodes: {count: 5, seed: 2, min_fraction: 0.25}
