"""The scale of a plan judged from its doors and corridors."""

from __future__ import annotations

import pytest

from signnav.buildings.annotate import estimate_scale, read_plan
from signnav.buildings.annotate.drawn import draw_plan
from signnav.buildings.annotate.segment import ENTRANCE_M, clean_floor
from signnav.buildings.generalisation import suite_dir

REAL = suite_dir().parent / "real" / "plans"


@pytest.mark.parametrize("pixel_m", [0.03, 0.05, 0.08])
@pytest.mark.parametrize("door_m", [0.85, 0.95, 1.05])
def test_drawn_plans_read_their_door_width(pixel_m: float, door_m: float) -> None:
    plan = draw_plan(pixel_m=pixel_m, door_m=door_m, wing=True)
    floor = clean_floor(plan.image > 128, ENTRANCE_M / 6).floor
    est = estimate_scale(floor, door_m=door_m)
    assert est.door_px is not None and est.pixel_m is not None
    assert est.pixel_m == pytest.approx(pixel_m, rel=0.10)
    # the corridors' clear width is read too (1.9 m between the wall faces)
    assert est.corridor_px is not None
    assert est.corridor_px * pixel_m == pytest.approx(1.9, rel=0.12)


@pytest.mark.parametrize(("plan", "stated"), [
    (REAL / "willow-2010-02-18-0.10.yaml", 0.1),
    (REAL / "hospital-aws.yaml", 0.05),
])
def test_the_real_maps_scale_is_estimated_within_15_percent(plan: object, stated: float) -> None:
    from signnav.buildings.annotate.pipeline import _scale

    source = read_plan(plan)  # type: ignore[arg-type]
    _used, est, _notes = _scale(source, 0.95)
    assert est.pixel_m is not None
    assert est.pixel_m == pytest.approx(stated, rel=0.15)
