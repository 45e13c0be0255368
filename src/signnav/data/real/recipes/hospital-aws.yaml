format: signnav-annotate/1
name: hospital-aws
title: AWS hospital (SLAM map)
plan: plans/hospital-aws.yaml
seed: 22002
episodes: 10
