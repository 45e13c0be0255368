format: signnav-annotate/1
name: plan-office
title: Drawn office plan
plan: plans/office-plan.png
seed: 12003
numbering: "odd-even"
start: 201
signs: {density: 1.0, style: "compass"}
