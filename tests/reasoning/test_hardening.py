"""Backend options are checked; garbage from a server is described in one line."""

from __future__ import annotations

from pathlib import Path

import pytest

from signnav.errors import ConfigError, ReasonerError
from signnav.reasoning import make_reasoner
from signnav.world.mapfile import load_map
from tests.helpers import CORRIDOR as MAP


@pytest.mark.parametrize(("options", "needle"), [
    ({"max_retries": "lots"}, "option 'max_retries' of the openai backend must be a whole"),
    ({"timeout_s": -1}, "option 'timeout_s' of the openai backend must be > 0"),
    ({"temperature": "hot"}, "option 'temperature' of the openai backend must be a number"),
    ({"cache": "maybe"}, "option 'cache' of the openai backend must be true or false"),
    ({"response_format": "yaml"}, "option 'response_format' of the openai backend must be one"),
])
def test_backend_options_are_checked(options: dict[str, object], needle: str) -> None:
    with pytest.raises(ConfigError, match=needle):
        make_reasoner("openai", base_url="http://127.0.0.1:9/v1", **options)


def test_garbage_from_a_server_is_described(tmp_path: Path) -> None:
    from signnav.reasoning.chat import ChatConfig, ChatReasoner, Completion
    from signnav.reasoning.views import reveal

    class Scripted(ChatReasoner):
        backend = "scripted"

        def __init__(self, *completions: Completion) -> None:
            super().__init__(ChatConfig(model="m", cache=False, max_invalid=0))
            self.completions = list(completions)

        def _complete(self, messages: object, schema: object, name: str) -> Completion:
            return self.completions.pop(0)

    view = reveal(load_map(MAP), (1, 1), view=3)
    with pytest.raises(ReasonerError, match="the model's answer is empty"):
        Scripted(Completion(text="  ")).predict_region(view, "103")
    with pytest.raises(ReasonerError, match="the server's reply is not a chat completion"):
        Scripted(Completion(text="", problem="the server's reply is not a chat completion"))\
            .predict_region(view, "103")

