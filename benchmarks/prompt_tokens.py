"""Tokens a query of each prompt costs on each built-in environment.

For every environment it renders the three method prompts (region = the paper's
method, action = LLM-only, navgpt = NavGPT) for two states of the agent's knowledge:
``start`` (only the first view at the environment's start cell) and ``all-seen`` (the
whole map explored: the most a prompt can hold), and counts tokens with SmolLM2's
tokenizer through llama-cpp-python (``vocab_only``, no weights run) when it is
installed, else estimates 1 token per 4 characters (said in the output). It also shows
what the full seen grid as JSON would cost, the naive rendering the compact one avoids.

Usage: python benchmarks/prompt_tokens.py [--max-side N] [--max-labels N] [--json]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable

import numpy as np

from signnav.agent.memory import Snapshot
from signnav.buildings.catalog import ENV_NAMES, load_env
from signnav.reasoning.base import HistoryItem
from signnav.reasoning.llamacpp import smollm2_path
from signnav.reasoning.prompts import action_messages, navgpt_messages, region_messages
from signnav.reasoning.views import reveal
from signnav.world.cells import Action
from signnav.world.grid import GridMap


def tokenizer() -> tuple[str, Callable[[str], int]]:
    path = smollm2_path()
    try:
        from llama_cpp import Llama
    except ImportError:
        path = None
    if path is not None:
        llm = Llama(model_path=str(path), vocab_only=True, verbose=False)
        return "SmolLM2 tokenizer", lambda text: len(llm.tokenize(text.encode(), add_bos=False))
    return "estimate (characters / 4)", lambda text: (len(text) + 3) // 4


def start_cell(grid_map: GridMap) -> tuple[int, int]:
    if grid_map.defaults.start is not None:
        return grid_map.defaults.start
    r, c = np.argwhere(grid_map.free)[0]
    return (int(r), int(c))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-side", type=int, default=48)
    parser.add_argument("--max-labels", type=int, default=60)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    how, count = tokenizer()
    limits = {"max_side": args.max_side, "max_labels": args.max_labels}
    history = [HistoryItem((0, 0), Action.UP, "exploring toward the corridor")] * 40
    rows = []
    for name in ENV_NAMES:
        grid_map = load_env(name)
        view = grid_map.defaults.view or 3
        at = start_cell(grid_map)
        states: dict[str, Snapshot] = {
            "start": reveal(grid_map, at, view=view),
            "all-seen": reveal(grid_map, at, view=view,
                               seen=np.ones(grid_map.shape, dtype=bool)),
        }
        goal = sorted(grid_map.rooms)[-1]
        for state, snap in states.items():
            def tokens(messages: list[dict[str, str]]) -> int:
                return sum(count(m["content"]) for m in messages)

            rows.append({
                "env": name, "shape": list(grid_map.shape), "state": state,
                "labels_seen": len(snap.labels),
                "region": tokens(region_messages(snap, goal, **limits)),
                "action": tokens(action_messages(snap, goal, **limits)),
                "navgpt": tokens(navgpt_messages(snap, goal, history, view=view)),
            })
        full = {"occupancy": grid_map.occupied.astype(int).tolist(),
                "labels": [{"cell": list(c), "room": lab.room, "sign": lab.sign}
                           for c, lab in grid_map.labels.items()]}
        rows[-1]["naive_json_grid"] = count(json.dumps(full))
    if args.json:
        print(json.dumps({"tokenizer": how, "limits": limits, "rows": rows}, indent=2))
        return 0
    print(f"tokens per query ({how}; grid crop <= {args.max_side} cells a side, "
          f"<= {args.max_labels} labels)")
    print(f"{'env':<15} {'size':>9} {'state':<9} {'labels':>6} {'region':>7} {'action':>7} "
          f"{'navgpt':>7} {'naive JSON':>10}")
    for r in rows:
        naive = r.get("naive_json_grid")
        print(f"{r['env']:<15} {r['shape'][0]:>4}x{r['shape'][1]:<4} {r['state']:<9} "
              f"{r['labels_seen']:>6} {r['region']:>7} {r['action']:>7} {r['navgpt']:>7} "
              f"{naive if naive is not None else '':>10}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
