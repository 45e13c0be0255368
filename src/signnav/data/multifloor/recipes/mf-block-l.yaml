format: signnav-multifloor/1
name: mf-block-l
title: L-Shape in blocks, two floors, stairs only
size: [80, 90]
seed: 24007
floors: {count: 2}
layout:
  kind: l
  params: {wing: 12, arms: [60], width: 4, connectors: []}
rooms: {depth: 10, min_depth: 5, width: [5, 8]}
numbering: {scheme: block-hundreds, building: "2"}
cores: {stairs: {cost: 10, at: [1, 2]}}
signs: {density: 0.8, unsigned: 0.5, lobby_header: "Stairs."}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 7}
