format: signnav-multifloor/1
name: mf-ladder-stairs
title: Two Hallways, three floors, stairs only
size: [60, 110]
seed: 24002
floors: {count: 3}
layout:
  kind: ladder
  params: {rails: [14, 42], rungs: [25, 80], width: 4}
rooms: {depth: 10, min_depth: 5, width: [5, 8]}
numbering: {scheme: thousands}
cores: {stairs: {cost: 10, at: [0, 3]}}
signs: {density: 0.8, unsigned: 0.34, style: arrows, lobby_header: "Stairs."}
defaults: {view: 15, horizon: 5000}
episodes: {count: 6, seed: 2}
