"""``signnav predict``: ask a reasoning backend where the goal is from a partial view."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from signnav.cli.app import app
from signnav.cli.common import emit_json, note_view, parse_cell, reasoner_options, resolve_map
from signnav.errors import ConfigError
from signnav.safe_text import safe_text
from signnav.world.files import read_text

_BACKEND_HELP = "Reasoning backend: rules (offline default), openai or llamacpp."


@app.command()
def predict(
    at: Annotated[str, typer.Option("--at", help="The agent's cell, ROW,COL.")],
    goal: Annotated[str, typer.Option("--goal", help="Goal room id or command ('621').")],
    map_path: Annotated[str | None, typer.Option("--map", help="A signnav-map/1 file.")] = None,
    env: Annotated[str | None, typer.Option("--env", help="A built-in environment.")] = None,
    view: Annotated[int | None, typer.Option("--view", help="Window size k (odd).")] = None,
    seen: Annotated[Path | None, typer.Option(
        "--seen", help="Text mask of cells already seen: one line a row, '?' unseen.")] = None,
    llm: Annotated[str, typer.Option("--llm", help=_BACKEND_HELP)] = "rules",
    base_url: Annotated[str | None, typer.Option("--base-url", help="openai: server URL.")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Model name.")] = None,
    api_key: Annotated[str | None, typer.Option(
        "--api-key", help="openai: API key (prefer the OPENAI_API_KEY variable).")] = None,
    no_cache: Annotated[bool, typer.Option("--no-cache", help="Do not use the response cache.")]
    = False,
    llm_option: Annotated[list[str] | None, typer.Option(
        "--llm-option", help="KEY=VALUE for the backend; repeatable.")] = None,
    show_prompt: Annotated[bool, typer.Option(
        "--show-prompt", help="Print the prompt a model backend would get.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON object.")] = False,
) -> None:
    """Reveal the map as the agent would see it from --at, and ask where --goal is."""
    from signnav.reasoning import make_reasoner
    from signnav.reasoning.prompts import region_messages
    from signnav.reasoning.views import parse_seen_mask, reveal
    from signnav.text.goals import extract_goal

    name, grid_map = resolve_map(map_path, env)
    cell = parse_cell(at, "--at")
    k = view if view is not None else grid_map.defaults.view or 5
    note_view(view, grid_map)
    mask = None
    if seen is not None:
        text = read_text(seen, "the seen file", ConfigError)
        mask = parse_seen_mask(text, grid_map.shape, source=str(seen))
    snapshot = reveal(grid_map, cell, view=k, seen=mask)
    room = extract_goal(goal)
    reasoner = make_reasoner(llm, **reasoner_options(base_url, model, api_key, no_cache,
                                                     llm_option))
    if show_prompt:
        for message in region_messages(snapshot, room):
            typer.echo(safe_text(f"--- {message['role']} ---\n{message['content']}",
                                 lines=True), err=as_json)
    pred = reasoner.predict_region(snapshot, room)
    signs: list[dict[str, Any]] = [
        {"cell": list(sg.cell), "sign": sg.rooms, "sure": sg.sure,
         "readings": [{"direction": w.heading, "then": w.then, "weight": w.weight}
                      for w in sg.readings]} for sg in pred.signs]
    if as_json:
        emit_json({"map": name, "at": list(cell), "goal": room, "view": k,
                   "backend": reasoner.name, "region": pred.region,
                   "reasoning": pred.reasoning, "pattern": pred.pattern,
                   "target": list(pred.target) if pred.target is not None else None,
                   "evidence": pred.evidence, "signs": signs})
        return
    lines = [f"room {room} is probably {pred.region} of {list(cell)} ({reasoner.name})",
             f"  reasoning: {pred.reasoning}"]
    if pred.pattern:
        lines.append(f"  pattern:   {pred.pattern}")
    if pred.target is not None:
        lines.append(f"  estimate:  {list(pred.target)} (from {pred.evidence})")
    for sg in signs:
        ways = ", ".join(f"{r['direction']} {r['weight']:.2f}" for r in sg["readings"])
        lines.append(f"  sign at {sg['cell']}: {ways} ({sg['sign']!r})")
    for line in lines:  # a model's answer is shown, never obeyed by the terminal
        typer.echo(safe_text(line))
