# The multi-floor suite: buildings of 2-6 floors joined by lift and stair cores, their
# rooms numbered by the floor in three families of conventions. The split below was fixed
# once, before any tuning: tune on `tune`, report `test`.
format: signnav-suite/1
name: multifloor
buildings:
  - {name: mf-h-lift, family: first-digit, split: tune}
  - {name: mf-ladder-stairs, family: first-digit, split: test}
  - {name: mf-office-tower, family: first-digit, split: test}
  - {name: mf-u-both, family: first-digit, split: tune}
  - {name: mf-block-t, family: block, split: tune}
  - {name: mf-block-h, family: block, split: test}
  - {name: mf-block-l, family: block, split: test}
  - {name: mf-block-ladder, family: block, split: tune}
  - {name: mf-dot-courtyard, family: floor-prefix, split: tune}
  - {name: mf-dot-corridor, family: floor-prefix, split: test}
  - {name: mf-dot-office, family: floor-prefix, split: test}
  - {name: mf-dot-u, family: floor-prefix, split: tune}
