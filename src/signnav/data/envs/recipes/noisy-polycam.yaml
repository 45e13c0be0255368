format: signnav-recipe/1
name: noisy-polycam
title: Noisy Polycam
group: noisy
size: [251, 137]
seed: 25113
layout:
  kind: t
  params: {main: 66, branches: [60, 130, 200], width: 5, lobby_half: [3, 5]}
rooms: {depth: 14, min_depth: 6, width: [7, 11]}
numbering:
  - {wings: [main], scheme: odd-even, start: 601, prefix: "45-"}
  - {wings: [branch1-west, branch1-east], scheme: odd-even, start: 701, prefix: "45-"}
  - {wings: [branch2-west], scheme: suite, start: 800, prefix: "45-"}
  - {wings: [branch2-east], scheme: odd-even, start: 801, prefix: "45-"}
  - {wings: [branch3-west, branch3-east], scheme: odd-even, start: 901, prefix: "45-"}
signs: {density: 0.7, style: words}
noise: {ragged: 0.08, speckle: 0.004, blobs: 60, blob_size: [2, 5], gaps: 15, narrow: 0.3}
defaults: {view: 31, horizon: 4000}
episodes: {count: 10, seed: 24, min_fraction: 0.25}
