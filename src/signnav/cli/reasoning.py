"""``signnav reasoning score``: score a backend on a reasoning test set."""

from __future__ import annotations

import dataclasses
from typing import Annotated

import typer

from signnav.cli.app import app
from signnav.cli.common import emit_json, reasoner_options

reasoning_app = typer.Typer(help="Evaluate the reasoning backends.", no_args_is_help=True)
app.add_typer(reasoning_app, name="reasoning")


@reasoning_app.command("score")
def score_cmd(
    folder: Annotated[str, typer.Argument(help="Folder of reasoning cases (*.yaml).")],
    llm: Annotated[str, typer.Option("--llm", help="Reasoning backend.")] = "rules",
    base_url: Annotated[str | None, typer.Option("--base-url", help="openai: server URL.")] = None,
    model: Annotated[str | None, typer.Option("--model", help="Model name.")] = None,
    no_cache: Annotated[bool, typer.Option("--no-cache", help="Do not use the response cache.")]
    = False,
    llm_option: Annotated[list[str] | None, typer.Option(
        "--llm-option", help="KEY=VALUE for the backend; repeatable.")] = None,
    verbose: Annotated[bool, typer.Option("-v", "--verbose", help="List every case.")] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON object.")] = False,
) -> None:
    """Ask the backend every case; print misses and accuracy per category."""
    from signnav.reasoning import make_reasoner
    from signnav.reasoning.score import format_report, load_cases, score

    cases = load_cases(folder)
    reasoner = make_reasoner(llm, **reasoner_options(base_url, model, None, no_cache,
                                                     llm_option))
    report = score(reasoner, cases)
    if as_json:
        emit_json({"backend": reasoner.name, "summary": report.summary(),
                   "results": [dataclasses.asdict(r) for r in report.results]})
        return
    typer.echo(format_report(report, verbose=verbose))
