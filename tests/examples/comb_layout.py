"""An example building family, ``comb``: an east-west spine with north-south teeth
hanging off it. A layout is a function from the grid's shape and its parameters to a
:class:`~signnav.buildings.layouts.Plan`; a recipe names it (docs/extending.md)."""

from __future__ import annotations

from signnav.buildings.layouts import LAYOUTS, Plan, Rect, Segment


@LAYOUTS.register("comb")
def comb(shape: tuple[int, int], *, spine: int, teeth: list[int], width: int = 1,
         margin: int = 1) -> Plan:
    """A spine along row ``spine``, a tooth down from it at each column of ``teeth``;
    rooms line both sides of every corridor, the lobby is mid-spine, a sign at each
    tooth's foot."""
    rows, cols = shape
    segments = [Segment("spine", "E", Rect(spine, spine + width, margin, cols - margin))]
    for i, c in enumerate(teeth):
        segments.append(Segment(f"tooth{i + 1}", "S",
                                Rect(spine + width, rows - margin, c, c + width)))
    row = spine + (width - 1) // 2
    sites = tuple((row, c + (width - 1) // 2) for c in teeth)
    lobby = (row, cols // 2)
    return Plan(shape, tuple(segments), (), lobby, sites, (lobby, *sites))


#: A recipe of the family (what a file under data/ would hold).
RECIPE = """\
format: signnav-recipe/1
name: comb-small
title: Small Comb
group: small
size: [16, 23]
seed: 7
layout:
  kind: comb
  params: {spine: 2, teeth: [4, 11, 18], width: 1}
rooms: {depth: 0, min_depth: 0, width: [1, 2]}
numbering:
  - {wings: [spine, tooth1, tooth2, tooth3], scheme: odd-even, start: 101}
signs: {density: 1.0, style: words, lobby_header: ""}
defaults: {view: 5, horizon: 400}
episodes: {count: 4, seed: 3, min_fraction: 0.3}
"""
