"""What importing each part of signnav loads, in a fresh interpreter: only parts of its own
layer or below (:mod:`tests.test_layers`), and none of the heavy dependencies it does not
use. ``import signnav`` and the text layer load no third-party module at all."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.test_layers import FACADE, RANK

#: Third-party modules that no part may load just by being imported: each is used by a
#: few functions, which import it when called.
NEVER = {"matplotlib", "scipy", "openai", "ray", "llama_cpp", "bosdyn", "roslibpy", "imageio",
         "websockets", "PIL", "rich"}
#: The heavy modules each part may load on import (every other part: none).
ALLOWED: dict[str, set[str]] = {
    "planning": {"numpy", "pyastar2d"},
    "reasoning": {"numpy", "pyastar2d", "pydantic"},
    "perception": {"numpy"},
    "policies": {"numpy", "pyastar2d", "pydantic", "gymnasium"},
    "buildings": {"numpy", "pydantic", "yaml", "gymnasium"},
    "robot": {"numpy", "pyastar2d", "pydantic", "gymnasium"},
    "cli": {"typer"},
}
HEAVY = NEVER | {"numpy", "pyastar2d", "pydantic", "gymnasium", "yaml", "typer"}

_PROBE = """
import json, sys, importlib
importlib.import_module(sys.argv[1])
print(json.dumps(sorted(sys.modules)))
"""


def loaded_by(module: str) -> set[str]:
    """The modules a fresh interpreter holds after ``import module``."""
    out = subprocess.run([sys.executable, "-c", _PROBE, module], capture_output=True,
                         text=True, check=False)
    assert out.returncode == 0, out.stderr
    return set(json.loads(out.stdout))


#: What ``import signnav`` itself loads: its errors.
FACADE_LOADS = {"errors"}


@pytest.mark.parametrize("part", sorted(RANK))
def test_a_part_loads_only_what_is_below_it(part: str) -> None:
    loaded = loaded_by(f"signnav.{part}")
    parts = {m.split(".")[1] for m in loaded if m.startswith("signnav.")}
    assert part in parts
    parts -= FACADE_LOADS  # ``import signnav.X`` runs signnav/__init__ first
    above = sorted(p for p in parts if RANK[p] > RANK[part] or
                   (RANK[p] == RANK[part] and p != part))
    assert not above, f"importing signnav.{part} loads signnav.{', signnav.'.join(above)}"
    heavy = {m.split(".")[0] for m in loaded} & HEAVY
    assert heavy <= ALLOWED.get(part, set()), sorted(heavy - ALLOWED.get(part, set()))


@pytest.mark.parametrize("module", [FACADE, "signnav.text", "signnav.text.signs",
                                    "signnav.vocabulary"])
def test_signnav_and_the_text_layer_load_no_third_party_module(module: str) -> None:
    loaded = loaded_by(module)
    assert not {m.split(".")[0] for m in loaded} & HEAVY
    assert not {m for m in loaded if m.startswith("signnav.buildings")}
    if module == FACADE:
        assert {m.split(".")[1] for m in loaded if m.startswith("signnav.")} == FACADE_LOADS


@pytest.mark.parametrize("module", ["signnav.world.env", "signnav.world.mapfile"])
def test_the_world_loads_nothing_above_it(module: str) -> None:
    parts = {m.split(".")[1] for m in loaded_by(module) if m.startswith("signnav.")}
    assert parts <= {"errors", "vocabulary", "registry", "options", "secrets", "text", "world"}


def test_importing_buildings_registers_the_gymnasium_ids_and_loads_no_generator() -> None:
    probe = ("import gymnasium, signnav.buildings, sys; "
             "print(int('signnav/SmallHShape-v0' in gymnasium.registry), "
             "int('signnav.buildings.generate' in sys.modules))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True)
    assert out.stdout.split() == ["1", "0"]
