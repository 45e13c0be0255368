format: signnav-annotate/1
name: plan-wings
title: Drawn wings plan
plan: plans/wings-plan.png
seed: 12004
numbering: "sequential"
start: 1
signs: {density: 1.0, style: "prefix"}
