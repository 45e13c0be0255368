format: signnav-recipe/1
name: scan-comb
title: Scan Comb
group: noisy
size: [230, 140]
seed: 11004
layout:
  kind: t
  params: {main: 67, branches: [35, 85, 135, 185], width: 5}
rooms: {depth: 11, min_depth: 6, width: [7, 10]}
numbering:
  - {wings: ["main"], scheme: "odd-even", start: 101}
  - {wings: ["branch1-west", "branch1-east"], scheme: "odd-even", start: 201}
  - {wings: ["branch2-west", "branch2-east"], scheme: "odd-even", start: 301}
  - {wings: ["branch3-west", "branch3-east"], scheme: "odd-even", start: 401}
  - {wings: ["branch4-west", "branch4-east"], scheme: "odd-even", start: 501}
signs: {density: 0.7, style: "words"}
noise: {ragged: 0.08, speckle: 0.004, blobs: 60, blob_size: [2, 5], gaps: 12, narrow: 0.3}
defaults: {view: 31, horizon: 4000}
episodes: {count: 5, seed: 4, min_fraction: 0.25}
