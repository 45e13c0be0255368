format: signnav-multifloor/1
name: mf-dot-corridor
title: Long Corridor, four floors, stairs at both ends
size: [40, 150]
seed: 24010
floors: {count: 4}
layout:
  kind: corridor
  params: {row: 18, width: 4}
rooms: {depth: 12, min_depth: 6, width: [5, 8]}
numbering: {scheme: floor-dot}
cores: {stairs: {cost: 10, at: [0, 1]}}
signs: {density: 1.0, unsigned: 0.5, lobby_header: ""}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 10}
